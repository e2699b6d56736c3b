#pragma once
// The inputs the fuzz regression tests replay: every past find in
// tests/data/fuzz-regressions/<harness>/ and every seed in fuzz/corpus/<harness>/, as QTest
// data rows ("find/<file>", "seed/<file>") with the column "path".

#include <QDir>
#include <QFile>
#include <QString>
#include <QTest>

namespace sare::fuzzreg {

inline void addInputs(const char *harness)
{
    QTest::addColumn<QString>("path");
    const struct {
        const char *label;
        QString dir;
    } sources[] = {
        {"find", QStringLiteral(SARE_TEST_DATA_DIR "/fuzz-regressions/%1").arg(QLatin1String(harness))},
        {"seed", QStringLiteral(SARE_FUZZ_CORPUS_DIR "/%1").arg(QLatin1String(harness))}};
    int rows = 0;
    for (const auto &source : sources) {
        const QDir dir(source.dir);
        for (const QString &name : dir.entryList(QDir::Files | QDir::Hidden, QDir::Name)) {
            QTest::addRow("%s/%s", source.label, qPrintable(name)) << dir.filePath(name);
            ++rows;
        }
    }
    if (rows == 0)
        qFatal("no fuzz inputs for %s (looked in %s and %s)", harness, qPrintable(sources[0].dir),
               qPrintable(sources[1].dir));
}

inline QByteArray readInput(const QString &path)
{
    QFile f(path);
    if (!f.open(QIODevice::ReadOnly))
        qFatal("cannot read %s", qPrintable(path));
    return f.readAll();
}

} // namespace sare::fuzzreg
