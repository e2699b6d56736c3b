#include "core/storage/ImportOptions.h"

namespace sare::storage {

std::optional<ImportFormat> importFormatFromName(const QString &name)
{
    const QString n = name.trimmed().toLower();
    if (n == QLatin1String("auto"))
        return ImportFormat::Auto;
    if (n == QLatin1String("csv"))
        return ImportFormat::Csv;
    if (n == QLatin1String("labchart"))
        return ImportFormat::LabChart;
    if (n == QLatin1String("edf") || n == QLatin1String("edf+"))
        return ImportFormat::Edf;
    return std::nullopt;
}

QString importFormatName(ImportFormat format)
{
    switch (format) {
    case ImportFormat::Auto: return QStringLiteral("auto");
    case ImportFormat::Csv: return QStringLiteral("csv");
    case ImportFormat::LabChart: return QStringLiteral("labchart");
    case ImportFormat::Edf: return QStringLiteral("edf");
    }
    return QStringLiteral("auto");
}

} // namespace sare::storage
