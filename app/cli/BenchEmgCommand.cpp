// sare bench emg: the EMG engine's speed on synthetic recordings in memory, checked against the
// plain pipeline (core/emg/EmgBenchmark); refused before it starts when this machine cannot hold it.

#include "app/cli/CommandLine.h"
#include "app/cli/Commands.h"
#include "app/cli/Output.h"
#include "core/emg/EmgBenchmark.h"

#include <QJsonObject>
#include <new>
#include <stdexcept>
#include <sys/resource.h>
#include <unistd.h>

namespace sare::cli {

namespace {

const char *const kBenchUsage =
    R"(usage: sare bench emg [--minutes M] [--channels C] [--fs HZ] [--repeat R] [--json]

Times the EMG engine every command runs (FastEmgPipeline: band-pass
zero-phase, rectification, envelope zero-phase, iEMG, peak; then again with
the moving RMS) on synthetic recordings held in memory, best of R runs
(default 3; repetitions reuse the output buffers), and the whole analysis of
`sare emg summary` after the import (EmgLiftAnalysis: the same engine, lifts,
statistics; summary_ns_per_sample; and with MDF/MNF per channel and lift,
summary_with_spectra_ns_per_sample). Checks both against the plain
implementation on the same data (exit 1 if they differ by more than
1e-11 x RMS) and prints ns per sample per channel for each. ns_per_sample
is CPU time of the (single) thread; wall_ns_per_sample is elapsed time, which
on a busy machine includes waiting.
Defaults: 10 minutes, 2 channels, 10000 Hz; ranges --minutes 0.0001-600, --channels 1-64,
--fs 1000-100000, --repeat 1-100. A run that would need more memory than this machine has
(about 80 bytes per sample per channel) is refused (exit 1) before it starts.)";

// "About 1e-12 x RMS": the engine runs direct form I, the plain pipeline
// SciPy's transposed form II; the 10 Hz envelope's poles near z = 1 amplify
// their rounding differences to 3e-12 x RMS on 2 x 2 min at 10 kHz.
constexpr double kTolerance = 1e-11;

// RAM, or the address-space limit when one is set (ulimit -v), whichever is smaller; 0 if unknown.
double physicalMemoryBytes()
{
    const long pages = ::sysconf(_SC_PHYS_PAGES), pageSize = ::sysconf(_SC_PAGE_SIZE);
    double bytes = pages > 0 && pageSize > 0 ? double(pages) * double(pageSize) : 0.0;
    struct rlimit limit {};
    if (::getrlimit(RLIMIT_AS, &limit) == 0 && limit.rlim_cur != RLIM_INFINITY &&
        (bytes == 0.0 || double(limit.rlim_cur) < bytes))
        bytes = double(limit.rlim_cur);
    return bytes;
}

QString gigabytes(double bytes)
{
    return bytes >= 1e12 ? QStringLiteral("%1 TB").arg(bytes / 1e12, 0, 'f', 1)
                         : QStringLiteral("%1 GB").arg(bytes / 1e9, 0, 'f', 1);
}

} // namespace

int runBenchEmg(const QStringList &args)
{
    const QString usage = QString::fromUtf8(kBenchUsage);
    if (args.contains(QStringLiteral("--help"))) {
        printText(usage);
        return ExitOk;
    }
    double minutes = 10.0, fs = 10000.0;
    int channels = 2, repeat = 3;
    bool json = false;
    try {
        const CommandLine cl(args,
                             {QStringLiteral("minutes"), QStringLiteral("channels"), QStringLiteral("fs"),
                              QStringLiteral("repeat")},
                             {QStringLiteral("json")});
        if (!cl.positional().isEmpty())
            throw UsageError(QStringLiteral("unexpected argument '%1'").arg(cl.positional().first()));
        minutes = cl.number(QStringLiteral("minutes"), minutes, 1e-4, 600.0);
        channels = cl.integer(QStringLiteral("channels"), channels, 1, 64);
        fs = cl.number(QStringLiteral("fs"), fs, 1000.0, 100000.0);
        repeat = cl.integer(QStringLiteral("repeat"), repeat, 1, 100);
        json = cl.flag(QStringLiteral("json"));
    } catch (const UsageError &e) {
        return usageFailure(e.message(), usage);
    }

    // Every option may be inside its range while their product is not: 600 min of 64 channels at
    // 100 kHz would need terabytes. Refuse what this machine cannot hold, before allocating it.
    const emg::EmgBenchmarkSettings settings{minutes, channels, fs, repeat};
    const double needed = emg::EmgBenchmark::peakBytes(settings), memory = physicalMemoryBytes();
    if (memory > 0 && needed > memory)
        return runtimeFailure(QStringLiteral("bench emg: %1 min of %2 channel(s) at %3 Hz needs about %4 of "
                                             "memory, more than this machine's %5; use fewer --minutes or "
                                             "--channels, or a lower --fs")
                                  .arg(minutes)
                                  .arg(channels)
                                  .arg(fs)
                                  .arg(gigabytes(needed), gigabytes(memory)));
    try {
        const emg::EmgBenchmarkResult b = emg::EmgBenchmark::run(settings);
        const bool agrees = b.maxDifferenceRms <= kTolerance;
        const double worst = b.maxDifferenceRms;
        auto ns = [&](double seconds) { return b.nsPerSample(seconds, channels); };
        if (json) {
            printJson(QJsonObject{
                {QStringLiteral("samples"), double(b.samples)},
                {QStringLiteral("channels"), channels},
                {QStringLiteral("fs_hz"), fs},
                {QStringLiteral("seconds"), b.seconds},
                {QStringLiteral("ns_per_sample"), ns(b.seconds)},
                {QStringLiteral("wall_seconds"), b.wallSeconds},
                {QStringLiteral("wall_ns_per_sample"), ns(b.wallSeconds)},
                {QStringLiteral("repeat"), repeat},
                {QStringLiteral("cold_ns_per_sample"), ns(b.coldSeconds)},
                {QStringLiteral("with_moving_rms_ns_per_sample"), ns(b.withMovingRmsSeconds)},
                {QStringLiteral("summary_seconds"), b.summarySeconds},
                {QStringLiteral("summary_ns_per_sample"), ns(b.summarySeconds)},
                {QStringLiteral("summary_with_spectra_seconds"), b.summaryWithSpectraSeconds},
                {QStringLiteral("summary_with_spectra_ns_per_sample"), ns(b.summaryWithSpectraSeconds)},
                {QStringLiteral("plain_seconds"), b.plainSeconds},
                {QStringLiteral("plain_ns_per_sample"), ns(b.plainSeconds)},
                {QStringLiteral("max_difference_rms"), worst},
                {QStringLiteral("tolerance_rms"), kTolerance},
                {QStringLiteral("agrees"), agrees},
                {QStringLiteral("settings"), b.pipeline.toJson()}});
        } else {
            printText(QStringLiteral("EMG engine, %1 channel(s) x %2 samples at %3 Hz (%4 min)\n"
                                     "fast:  %5 s CPU, %6 ns per sample per channel (best of %7; wall %8 ns; "
                                     "first run %9 ns)\n"
                                     "fast with moving RMS: %10 ns per sample per channel\n"
                                     "emg summary analysis (engine + lifts + statistics): %11 ns per sample "
                                     "per channel\n"
                                     "  with MDF/MNF per channel and lift: %12 ns per sample per channel "
                                     "(+%13 %)\n"
                                     "plain: %14 s CPU, %15 ns per sample per channel (with moving RMS)\n"
                                     "max difference fast vs plain: %16 x RMS (tolerance %17)")
                          .arg(channels)
                          .arg(b.samples)
                          .arg(fs)
                          .arg(minutes)
                          .arg(b.seconds, 0, 'f', 4)
                          .arg(ns(b.seconds), 0, 'f', 3)
                          .arg(repeat)
                          .arg(ns(b.wallSeconds), 0, 'f', 3)
                          .arg(ns(b.coldSeconds), 0, 'f', 3)
                          .arg(ns(b.withMovingRmsSeconds), 0, 'f', 3)
                          .arg(ns(b.summarySeconds), 0, 'f', 3)
                          .arg(ns(b.summaryWithSpectraSeconds), 0, 'f', 3)
                          .arg(100.0 * (b.summaryWithSpectraSeconds - b.summarySeconds) / b.summarySeconds, 0,
                               'f', 0)
                          .arg(b.plainSeconds, 0, 'f', 4)
                          .arg(ns(b.plainSeconds), 0, 'f', 3)
                          .arg(worst, 0, 'g', 3)
                          .arg(kTolerance, 0, 'g', 3));
        }
        if (!agrees)
            return runtimeFailure(QStringLiteral("fast and plain EMG pipelines differ by %1 x RMS (> %2)")
                                      .arg(worst, 0, 'g', 3)
                                      .arg(kTolerance, 0, 'g', 3));
        return ExitOk;
    } catch (const std::invalid_argument &e) {
        return usageFailure(QStringLiteral("--minutes: %1").arg(QString::fromUtf8(e.what())), usage);
    } catch (const std::bad_alloc &) {
        return runtimeFailure(QStringLiteral("bench emg: out of memory for %1 min of %2 channel(s) at %3 Hz "
                                             "(about %4); use fewer --minutes or --channels, or a lower --fs")
                                  .arg(minutes)
                                  .arg(channels)
                                  .arg(fs)
                                  .arg(gigabytes(needed)));
    } catch (const std::exception &e) {
        return runtimeFailure(QString::fromUtf8(e.what()));
    }
}

} // namespace sare::cli
