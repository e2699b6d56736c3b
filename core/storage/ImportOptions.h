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

// Limits that turn "runs until memory is gone" into a message naming the file.
// 512 Mi samples are 4 GiB of decoded doubles (e.g. 8 channels at 10 kHz for
// 1.8 hours); pipes, stdin and devices are held in memory while parsed, so
// their bytes are limited too (a larger input must be given as a file, which
// is memory-mapped instead).
constexpr qint64 kDefaultMaxSamples = qint64(512) << 20;
constexpr qint64 kDefaultMaxStreamBytes = qint64(4) << 30;
// A FIFO that no process has opened for writing yet is waited for this long,
// then refused (opening it blindly would block forever). A writer that opened
// it and then stalls is not detected.
constexpr int kDefaultFifoWriterWaitMs = 10000;

struct ImportOptions {
    ImportFormat format = ImportFormat::Auto;
    double fsHz = 0.0; // CSV without a time column (or without a header row): sample rate; 0 = not given
    ImportProgress progress;
    qint64 maxSamples = kDefaultMaxSamples;         // over all channels
    qint64 maxStreamBytes = kDefaultMaxStreamBytes; // pipes, stdin ("-"), devices
    int fifoWriterWaitMs = kDefaultFifoWriterWaitMs;
};

} // namespace sare::storage
