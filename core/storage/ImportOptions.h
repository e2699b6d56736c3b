#pragma once
// What a caller can tell an importer: which format to expect, the sample rate
// of a CSV without a time column, and a progress callback for long files.

#include <QString>
#include <QtGlobal>
#include <functional>
#include <optional>

namespace sare::storage {

enum class ImportFormat { Auto, Csv, LabChart, Edf };

// "auto", "csv", "labchart", "edf" (case-insensitive); nullopt for anything else.
std::optional<ImportFormat> importFormatFromName(const QString &name);
QString importFormatName(ImportFormat format);

// Called every few megabytes with the work done and the total (bytes for text
// files, samples for EDF).
// Returning false cancels the import: the reader throws ImportError with
// isCancellation() set and no partial Recording is returned.
using ImportProgress = std::function<bool(qint64 done, qint64 total)>;

struct ImportOptions {
    ImportFormat format = ImportFormat::Auto;
    double fsHz = 0.0; // CSV without a time column: sample rate; 0 = not given
    ImportProgress progress;
};

} // namespace sare::storage
