#include "core/storage/ImportBenchmark.h"

#include "core/storage/RecordingReader.h"

#include <QElapsedTimer>
#include <QFile>
#include <QFileInfo>
#include <charconv>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <time.h>

namespace sare::storage {

namespace {

constexpr int kChannels = 8;
constexpr double kRateHz = 10000.0;
constexpr std::size_t kFlushBytes = 4 << 20;
constexpr int kRuns = 3;

// Values shaped like an EMG export: a few mV of noise-like signal printed with
// LabChart's usual 7 significant digits.
class RowWriter {
public:
    RowWriter(const QString &path, char delimiter) : m_file(path), m_delimiter(delimiter)
    {
        if (!m_file.open(QIODevice::WriteOnly | QIODevice::Truncate))
            throw std::runtime_error(
                QStringLiteral("%1: cannot write: %2").arg(path, m_file.errorString()).toStdString());
        m_buffer.reserve(kFlushBytes + 4096);
    }
    ~RowWriter() = default;

    void text(std::string_view s) { m_buffer.append(s.data(), qsizetype(s.size())); }
    void number(double v, int digits = 7)
    {
        char tmp[32];
        const auto r = std::to_chars(tmp, tmp + sizeof tmp, v, std::chars_format::general, digits);
        m_buffer.append(tmp, qsizetype(r.ptr - tmp));
    }
    void row(qint64 index, std::string_view lineEnd)
    {
        number(double(index) / kRateHz, 10);
        for (int c = 0; c < kChannels; ++c) {
            m_buffer.append(m_delimiter);
            // Deterministic pseudo-signal: sums of incommensurate sines, per channel.
            const double t = double(index) / kRateHz;
            number(0.8 * std::sin(2 * std::numbers::pi * (83.0 + 11 * c) * t) +
                   0.3 * std::sin(2 * std::numbers::pi * 241.7 * t + c));
        }
        text(lineEnd);
        if (m_buffer.size() >= qsizetype(kFlushBytes))
            flush();
    }
    qint64 written() const { return m_written + m_buffer.size(); }
    void flush()
    {
        if (m_file.write(m_buffer) != m_buffer.size())
            throw std::runtime_error(QStringLiteral("%1: write failed: %2")
                                         .arg(m_file.fileName(), m_file.errorString())
                                         .toStdString());
        m_written += m_buffer.size();
        m_buffer.clear();
    }

private:
    QFile m_file;
    char m_delimiter;
    QByteArray m_buffer;
    qint64 m_written = 0;
};

double threadCpuSeconds()
{
    timespec ts{};
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
    return double(ts.tv_sec) + double(ts.tv_nsec) * 1e-9;
}

// The reader users run: RecordingReader with format detection, as every
// `sare emg` command opens its input. Best of kRuns reads (each maps the file
// anew), so a burst of load from other processes does not set the figure.
ImportBenchmarkResult measure(const QString &format, const QString &path)
{
    ImportBenchmarkResult r;
    r.format = format;
    r.megabytes = double(QFileInfo(path).size()) / 1e6;
    for (int run = 0; run < kRuns; ++run) {
        QElapsedTimer timer;
        timer.start();
        const double cpuStart = threadCpuSeconds();
        const Recording rec = RecordingReader().read(path);
        const double cpuSeconds = threadCpuSeconds() - cpuStart;
        const double seconds = double(timer.nsecsElapsed()) * 1e-9;
        if (rec.format != format)
            throw std::runtime_error(QStringLiteral("%1: detected as %2, written as %3")
                                         .arg(path, rec.format, format)
                                         .toStdString());
        if (run == 0 || seconds < r.seconds)
            r.seconds = seconds;
        if (run == 0 || cpuSeconds < r.cpuSeconds)
            r.cpuSeconds = cpuSeconds;
        r.samples = 0;
        for (const Channel &c : rec.channels)
            r.samples += qint64(c.samples.size());
    }
    r.mbPerS = r.seconds > 0 ? r.megabytes / r.seconds : 0.0;
    r.mbPerCpuS = r.cpuSeconds > 0 ? r.megabytes / r.cpuSeconds : 0.0;
    return r;
}

} // namespace

void ImportBenchmark::writeLabChartText(const QString &path, double megabytes)
{
    RowWriter out(path, '\t');
    const auto target = qint64(megabytes * 1e6);
    const qint64 blockRows = qint64(60 * kRateHz); // one-minute blocks, as LabChart writes them
    qint64 row = 0;
    for (int block = 0; out.written() < target; ++block) {
        out.text("Interval=\t0.0001 s\r\nExcelDateTime=\t4.5855649139942347e+04\t07/17/25 15:34:45.691019\r\n"
                 "TimeFormat=\tStartOfBlock\r\nDateFormat=\t\r\nChannelTitle=");
        for (int c = 0; c < kChannels; ++c)
            out.text(QStringLiteral("\tEMG %1").arg(c + 1).toStdString());
        out.text("\r\nRange=");
        for (int c = 0; c < kChannels; ++c)
            out.text("\t2.000 mV");
        out.text("\r\nUnitName=");
        for (int c = 0; c < kChannels; ++c)
            out.text("\t*");
        out.text("\r\nTopValue=");
        for (int c = 0; c < kChannels; ++c)
            out.text("\t*");
        out.text("\r\nBottomValue=");
        for (int c = 0; c < kChannels; ++c)
            out.text("\t*");
        out.text("\r\n");
        for (qint64 i = 0; i < blockRows && out.written() < target; ++i, ++row) {
            out.row(i, i % 5000 == 4999 ? std::string_view("\t#* lift \r\n") : std::string_view("\r\n"));
        }
    }
    out.flush();
}

void ImportBenchmark::writeCsv(const QString &path, double megabytes)
{
    RowWriter out(path, ',');
    out.text("time_s");
    for (int c = 0; c < kChannels; ++c)
        out.text(QStringLiteral(",EMG %1 (mV)").arg(c + 1).toStdString());
    out.text("\n");
    const auto target = qint64(megabytes * 1e6);
    for (qint64 i = 0; out.written() < target; ++i)
        out.row(i, "\n");
    out.flush();
}

std::vector<ImportBenchmarkResult> ImportBenchmark::run(const QString &directory, double megabytes) const
{
    const QString labchart = directory + QStringLiteral("/bench-labchart.txt");
    const QString csv = directory + QStringLiteral("/bench.csv");
    writeLabChartText(labchart, megabytes);
    writeCsv(csv, megabytes);
    std::vector<ImportBenchmarkResult> results;
    results.push_back(measure(QStringLiteral("labchart"), labchart));
    results.push_back(measure(QStringLiteral("csv"), csv));
    return results;
}

} // namespace sare::storage
