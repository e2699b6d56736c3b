#pragma once
// `sare bench import`: writes a large LabChart-style text export and a CSV of
// about the requested size into a directory, reads each back through
// RecordingReader (format detection included: the code every command runs)
// and measures the throughput, best of three reads. Lives in core so the CLI
// only formats.

#include <QString>
#include <vector>

namespace sare::storage {

struct ImportBenchmarkResult {
    QString format;       // "labchart" or "csv"
    double megabytes = 0; // file size in 10^6 bytes
    double seconds = 0;   // wall time of the fastest read (file already written)
    double mbPerS = 0;
    double cpuSeconds = 0; // least CPU time of the reading thread: the one-core figure on a busy machine
    double mbPerCpuS = 0;
    qint64 samples = 0; // values read over all channels
};

class ImportBenchmark {
public:
    // Throws std::runtime_error when the files cannot be written.
    std::vector<ImportBenchmarkResult> run(const QString &directory, double megabytes) const;

    // The generators, public so tests can read back small versions.
    static void writeLabChartText(const QString &path, double megabytes);
    static void writeCsv(const QString &path, double megabytes);
};

} // namespace sare::storage
