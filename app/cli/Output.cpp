#include "app/cli/Output.h"

#include "app/cli/CommandLine.h"

#include <QJsonDocument>
#include <QLoggingCategory>
#include <cstdio>

namespace sare::cli {

void printJson(const QJsonObject &object)
{
    const QByteArray bytes = QJsonDocument(object).toJson(QJsonDocument::Indented);
    std::fwrite(bytes.constData(), 1, std::size_t(bytes.size()), stdout);
    std::fflush(stdout);
}

void printText(const QString &text)
{
    QByteArray bytes = text.toUtf8();
    if (!bytes.endsWith('\n'))
        bytes.append('\n');
    std::fwrite(bytes.constData(), 1, std::size_t(bytes.size()), stdout);
    std::fflush(stdout);
}

int usageFailure(const QString &message, const QString &usage)
{
    std::fprintf(stderr, "sare: %s\n\n%s\n", qPrintable(message), qPrintable(usage.trimmed()));
    return ExitUsage;
}

int runtimeFailure(const QString &message)
{
    std::fprintf(stderr, "sare: %s\n", qPrintable(message));
    return ExitFailure;
}

void quietVirtualCan()
{
    QLoggingCategory::setFilterRules(QStringLiteral("qt.canbus.plugins.virtualcan.info=false"));
}

} // namespace sare::cli
