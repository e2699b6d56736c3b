#pragma once
// The paper's protocol (resources/protocols/paper.json, compiled in), shortened
// for the trial tests: fewer lifts, no relaxation, short rests and baseline.

#include <QFile>
#include <QJsonDocument>
#include <QJsonObject>
#include <QString>
#include <QTemporaryDir>

namespace sare::test {

struct ShortProtocol {
    int liftsPerScenario = 3;
    double relaxationS = 0.0;
    double restS = 5.0;
    double baselineS = 2.0;
    QString order; // empty: the paper's
    QString fileName = QStringLiteral("short.json");
};

// Writes it into `dir` and returns its path.
inline QString writeShortProtocol(const QTemporaryDir &dir, const ShortProtocol &p = {})
{
    QFile in(QStringLiteral(":/protocols/paper.json"));
    if (!in.open(QIODevice::ReadOnly))
        qFatal("the compiled-in paper protocol is missing");
    QJsonObject o = QJsonDocument::fromJson(in.readAll()).object();
    o[QStringLiteral("lifts_per_scenario")] = p.liftsPerScenario;
    o[QStringLiteral("relaxation_s")] = p.relaxationS;
    o[QStringLiteral("rest_s")] = p.restS;
    o[QStringLiteral("baseline_s")] = p.baselineS;
    if (!p.order.isEmpty())
        o[QStringLiteral("order")] = p.order;
    const QString path = dir.filePath(p.fileName);
    QFile out(path);
    if (!out.open(QIODevice::WriteOnly) || out.write(QJsonDocument(o).toJson()) <= 0)
        qFatal("cannot write %s", qPrintable(path));
    return path;
}

} // namespace sare::test
