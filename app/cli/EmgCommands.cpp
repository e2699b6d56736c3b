// sare emg filter|summary|channels (dispatch) and sare bench emg.
// Parsing and formatting only: the filtering is core/emg, the reading core/storage.

#include "app/cli/CommandLine.h"
#include "app/cli/Commands.h"
#include "app/cli/Output.h"
#include "core/emg/EmgPipeline.h"
#include "core/emg/EmgResultComparison.h"
#include "core/emg/FastEmgPipeline.h"
#include "core/emg/EmgTestSignal.h"
#include "core/storage/ImportError.h"
#include "core/storage/RecordingReader.h"

#include <QElapsedTimer>
#include <QFile>
#include <QJsonArray>
#include <QJsonObject>
#include <charconv>
#include <cmath>
#include <ctime>
#include <stdexcept>

namespace sare::cli {

namespace {

const char *const kEmgUsage = R"(usage: sare emg filter|summary|channels [OPTIONS]

  filter    run the EMG pipeline on one channel and write every stage to CSV
  summary   per-channel peak, iEMG and lifts (sare emg summary --help)
  channels  list the channels of a recording (sare emg channels --help))";

const char *const kFilterUsage = R"(usage: sare emg filter --input FILE --output OUT.csv [OPTIONS]

Runs the EMG pipeline (DESIGN §8) on one channel and writes
time_s,raw,bandpassed,rectified,envelope with all 17 significant digits.

  --input FILE            recording (LabChart text, EDF/EDF+ or CSV)
  --format F              auto|csv|labchart|edf (default auto)
  --channel NAME|N        channel name or 1-based index (default 1)
  --fs HZ                 sample rate of a CSV without a time column
  --output OUT.csv        where to write the stages
  --bandpass-low HZ       band-pass lower edge (default 50)
  --bandpass-high HZ      band-pass upper edge (default 400)
  --bandpass-order N      band-pass Butterworth order 1..10 (default 4)
  --envelope-lowpass HZ   envelope low-pass cut-off (default 10)
  --envelope-order N      envelope Butterworth order 1..10 (default 4)
  --notch HZ              add a zero-phase notch at HZ (e.g. 50 or 60); off by default
  --notch-q Q             notch quality factor (default 30)
  --rms-window-ms MS      moving RMS window, centred (default 100; 0 = off)
  --rectification full-wave
  --json                  print a summary of the run as one JSON object)";

const char *const kBenchUsage =
    R"(usage: sare bench emg [--minutes M] [--channels C] [--fs HZ] [--repeat R] [--json]

Times the fast EMG pipeline (band-pass zero-phase, rectification, envelope
zero-phase, iEMG, peak; then again with the moving RMS) on synthetic
recordings held in memory,
best of R runs (default 3; repetitions reuse the output buffers), checks it against the plain implementation on the
same data (exit 1 if they differ by more than 1e-9 x RMS) and prints ns per
sample per channel for both. ns_per_sample is CPU time of the (single) thread;
wall_ns_per_sample is elapsed time, which on a busy machine includes waiting.
Defaults: 10 minutes, 2 channels, 10000 Hz.)";

constexpr double kTolerance = 1e-9;

emg::EmgPipelineSettings settingsFrom(const CommandLine &cl)
{
    emg::EmgPipelineSettings s;
    s.bandPassLowHz = cl.number(QStringLiteral("bandpass-low"), s.bandPassLowHz, 1e-6, 1e9);
    s.bandPassHighHz = cl.number(QStringLiteral("bandpass-high"), s.bandPassHighHz, 1e-6, 1e9);
    s.bandPassOrder = cl.integer(QStringLiteral("bandpass-order"), s.bandPassOrder, 1, 10);
    s.envelopeLowPassHz = cl.number(QStringLiteral("envelope-lowpass"), s.envelopeLowPassHz, 1e-6, 1e9);
    s.envelopeOrder = cl.integer(QStringLiteral("envelope-order"), s.envelopeOrder, 1, 10);
    s.notchEnabled = cl.has(QStringLiteral("notch"));
    s.notchHz = cl.number(QStringLiteral("notch"), s.notchHz, 1e-6, 1e9);
    s.notchQ = cl.number(QStringLiteral("notch-q"), s.notchQ, 1e-6, 1e6);
    s.movingRmsWindowMs = cl.number(QStringLiteral("rms-window-ms"), s.movingRmsWindowMs, 0.0, 1e7);
    const QString rect = cl.text(QStringLiteral("rectification"), QStringLiteral("full-wave"));
    if (rect != QLatin1String("full-wave"))
        throw UsageError(QStringLiteral("--rectification: '%1' is not supported (full-wave)").arg(rect));
    return s;
}

void appendNumber(QByteArray &out, double v)
{
    char buffer[32];
    const auto r = std::to_chars(buffer, buffer + sizeof buffer, v, std::chars_format::general, 17);
    out.append(buffer, qsizetype(r.ptr - buffer));
}

// Writes the stages as CSV; throws std::runtime_error naming the file.
void writeStages(const QString &path, const storage::Channel &channel, const emg::EmgChannelResult &r)
{
    QFile file(path);
    if (!file.open(QIODevice::WriteOnly | QIODevice::Truncate))
        throw std::runtime_error(
            QStringLiteral("%1: cannot write: %2").arg(path, file.errorString()).toStdString());
    QByteArray chunk("time_s,raw,bandpassed,rectified,envelope\n");
    for (std::size_t i = 0; i < channel.samples.size(); ++i) {
        appendNumber(chunk, channel.startOffsetS + double(i) / channel.sampleRateHz);
        for (double v : {channel.samples[i], r.bandpassed[i], r.rectified[i], r.envelope[i]}) {
            chunk.append(',');
            appendNumber(chunk, v);
        }
        chunk.append('\n');
        if (chunk.size() > (1 << 20) || i + 1 == channel.samples.size()) {
            if (file.write(chunk) != chunk.size())
                throw std::runtime_error(
                    QStringLiteral("%1: write failed: %2").arg(path, file.errorString()).toStdString());
            chunk.clear();
        }
    }
    if (!file.flush())
        throw std::runtime_error(
            QStringLiteral("%1: write failed: %2").arg(path, file.errorString()).toStdString());
}

int runEmgFilter(const QStringList &args)
{
    const QString usage = QString::fromUtf8(kFilterUsage);
    if (args.contains(QStringLiteral("--help"))) {
        printText(usage);
        return ExitOk;
    }
    QString input, output, channelName;
    storage::ImportOptions options;
    emg::EmgPipelineSettings settings;
    bool json = false;
    try {
        const CommandLine cl(args,
                             {QStringLiteral("input"), QStringLiteral("format"), QStringLiteral("channel"),
                              QStringLiteral("fs"), QStringLiteral("output"), QStringLiteral("bandpass-low"),
                              QStringLiteral("bandpass-high"), QStringLiteral("bandpass-order"),
                              QStringLiteral("envelope-lowpass"), QStringLiteral("envelope-order"),
                              QStringLiteral("notch"), QStringLiteral("notch-q"),
                              QStringLiteral("rms-window-ms"), QStringLiteral("rectification")},
                             {QStringLiteral("json")});
        if (!cl.positional().isEmpty())
            throw UsageError(QStringLiteral("unexpected argument '%1'").arg(cl.positional().first()));
        input = cl.requiredText(QStringLiteral("input"));
        output = cl.requiredText(QStringLiteral("output"));
        channelName = cl.text(QStringLiteral("channel"), QStringLiteral("1"));
        const QString format = cl.text(QStringLiteral("format"), QStringLiteral("auto"));
        const auto parsedFormat = storage::importFormatFromName(format);
        if (!parsedFormat)
            throw UsageError(
                QStringLiteral("--format: '%1' is not one of auto, csv, labchart, edf").arg(format));
        options.format = *parsedFormat;
        options.fsHz = cl.number(QStringLiteral("fs"), 0.0, 0.0, 1e9);
        settings = settingsFrom(cl);
        json = cl.flag(QStringLiteral("json"));
    } catch (const UsageError &e) {
        return usageFailure(e.message(), usage);
    }

    try {
        const storage::Recording recording = storage::RecordingReader(options).read(input);
        const storage::Channel &channel = storage::RecordingReader::requireChannel(recording, channelName);
        std::unique_ptr<emg::EmgPipeline> pipeline;
        try {
            pipeline = std::make_unique<emg::EmgPipeline>(settings, channel.sampleRateHz);
        } catch (const std::invalid_argument &e) {
            // A cut-off that does not fit this file's rate is a bad option.
            return usageFailure(QStringLiteral("%1 (channel '%2' is sampled at %3 Hz)")
                                    .arg(QString::fromUtf8(e.what()), channel.name)
                                    .arg(channel.sampleRateHz),
                                usage);
        }
        if (channel.samples.size() < pipeline->minimumSamples())
            return runtimeFailure(
                QStringLiteral("%1: channel '%2' has %3 samples; the filters need at least %4")
                    .arg(input, channel.name)
                    .arg(channel.samples.size())
                    .arg(pipeline->minimumSamples()));
        for (std::size_t i = 0; i < channel.samples.size(); ++i) {
            if (!std::isfinite(channel.samples[i]))
                return runtimeFailure(
                    QStringLiteral("%1: channel '%2' sample %3 (t = %4 s) is a gap or not finite; "
                                   "the filters need a complete signal")
                        .arg(input, channel.name)
                        .arg(i + 1)
                        .arg(channel.startOffsetS + double(i) / channel.sampleRateHz));
        }
        // The plain pipeline: SciPy's operation order, for comparison with SciPy/MATLAB.
        const emg::EmgChannelResult result = pipeline->process(channel.samples);
        writeStages(output, channel, result);
        if (json) {
            printJson(QJsonObject{{QStringLiteral("input"), input},
                                  {QStringLiteral("output"), output},
                                  {QStringLiteral("channel"), channel.name},
                                  {QStringLiteral("unit"), channel.unit},
                                  {QStringLiteral("fs_hz"), channel.sampleRateHz},
                                  {QStringLiteral("samples"), double(channel.samples.size())},
                                  {QStringLiteral("iemg"), result.iemg},
                                  {QStringLiteral("peak"), result.peak.value},
                                  {QStringLiteral("peak_time_s"), channel.startOffsetS + result.peak.timeS},
                                  {QStringLiteral("settings"), settings.toJson()},
                                  {QStringLiteral("methods"), settings.describe()}});
        } else {
            printText(QStringLiteral(
                          "%1: channel '%2', %3 samples at %4 Hz -> %5\niEMG %6 %7·s, peak %8 %7 at %9 s")
                          .arg(input, channel.name)
                          .arg(channel.samples.size())
                          .arg(channel.sampleRateHz)
                          .arg(output)
                          .arg(result.iemg, 0, 'g', 10)
                          .arg(channel.unit.isEmpty() ? QStringLiteral("(unit)") : channel.unit)
                          .arg(result.peak.value, 0, 'g', 10)
                          .arg(channel.startOffsetS + result.peak.timeS, 0, 'f', 4));
        }
        return ExitOk;
    } catch (const storage::ImportError &e) {
        return runtimeFailure(e.text());
    } catch (const std::exception &e) {
        return runtimeFailure(QString::fromUtf8(e.what()));
    }
}

// CPU time of this thread: on a shared machine wall time also counts other
// processes' turns on the core; the pipeline itself runs on this one thread.
double threadCpuSeconds()
{
#if defined(CLOCK_THREAD_CPUTIME_ID)
    timespec ts{};
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
    return double(ts.tv_sec) + double(ts.tv_nsec) * 1e-9;
#else
    return double(std::clock()) / CLOCKS_PER_SEC;
#endif
}

double nsPerSample(double seconds, std::size_t samples, int channels)
{
    return seconds * 1e9 / (double(samples) * double(channels));
}

} // namespace

int runEmg(const QStringList &args)
{
    const QString what = args.value(0);
    if (what == QLatin1String("filter"))
        return runEmgFilter(args.mid(1));
    if (what == QLatin1String("summary"))
        return runEmgSummary(args.mid(1));
    if (what == QLatin1String("channels"))
        return runEmgChannels(args.mid(1));
    const QString usage = QString::fromUtf8(kEmgUsage);
    if (what == QLatin1String("--help")) {
        printText(usage);
        return ExitOk;
    }
    return usageFailure(what.isEmpty() ? QStringLiteral("emg needs a subcommand")
                                       : QStringLiteral("unknown emg subcommand '%1'").arg(what),
                        usage);
}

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

    try {
        const emg::EmgPipelineSettings settings;
        const auto samples = std::size_t(std::llround(minutes * 60.0 * fs));
        std::vector<std::vector<double>> data;
        std::vector<std::span<const double>> spans;
        for (int c = 0; c < channels; ++c)
            data.push_back(emg::EmgTestSignal::generate(emg::EmgTestSignal::liftingEmg(fs, 1000 + c), samples));
        for (const auto &d : data)
            spans.emplace_back(d);

        // Timed twice: the pipeline of the speed target (band-pass, rectification,
        // envelope, iEMG, peak; moving RMS off) and the same with the moving RMS.
        emg::EmgPipelineSettings withoutRms = settings;
        withoutRms.movingRmsWindowMs = 0.0;
        emg::FastEmgPipeline fast(withoutRms, fs);
        emg::FastEmgPipeline fastWithRms(settings, fs);
        if (samples < fast.minimumSamples())
            return usageFailure(
                QStringLiteral("--minutes: %1 samples are too few for the filters").arg(samples), usage);
        // Repetitions reuse the result buffers, so the best run measures the
        // pipeline rather than the kernel handing out fresh pages; the first
        // (cold) run is reported too.
        std::vector<emg::EmgChannelResult> fastResults;
        double best = INFINITY, bestWall = INFINITY, cold = 0.0, bestWithRms = INFINITY;
        for (int r = 0; r < repeat; ++r) {
            QElapsedTimer timer;
            const double cpuStart = threadCpuSeconds();
            timer.start();
            fast.process(spans, fastResults);
            bestWall = std::min(bestWall, double(timer.nsecsElapsed()) * 1e-9);
            const double cpu = threadCpuSeconds() - cpuStart;
            best = std::min(best, cpu);
            if (r == 0)
                cold = cpu;
        }
        for (int r = 0; r < repeat; ++r) {
            const double cpuStart = threadCpuSeconds();
            fastWithRms.process(spans, fastResults);
            bestWithRms = std::min(bestWithRms, threadCpuSeconds() - cpuStart);
        }

        const emg::EmgPipeline plain(settings, fs);
        double plainSeconds = 0.0, worst = 0.0;
        for (int c = 0; c < channels; ++c) {
            const double cpuStart = threadCpuSeconds();
            const emg::EmgChannelResult reference = plain.process(spans[std::size_t(c)]);
            plainSeconds += threadCpuSeconds() - cpuStart;
            worst = std::max(worst, emg::compareResults(fastResults[std::size_t(c)], reference).worst());
        }
        const bool agrees = worst <= kTolerance;
        const double fastNs = nsPerSample(best, samples, channels);
        const double plainNs = nsPerSample(plainSeconds, samples, channels);
        if (json) {
            printJson(
                QJsonObject{{QStringLiteral("samples"), double(samples)},
                            {QStringLiteral("channels"), channels},
                            {QStringLiteral("fs_hz"), fs},
                            {QStringLiteral("seconds"), best},
                            {QStringLiteral("ns_per_sample"), fastNs},
                            {QStringLiteral("wall_seconds"), bestWall},
                            {QStringLiteral("wall_ns_per_sample"), nsPerSample(bestWall, samples, channels)},
                            {QStringLiteral("repeat"), repeat},
                            {QStringLiteral("cold_ns_per_sample"), nsPerSample(cold, samples, channels)},
                            {QStringLiteral("with_moving_rms_ns_per_sample"),
                             nsPerSample(bestWithRms, samples, channels)},
                            {QStringLiteral("plain_seconds"), plainSeconds},
                            {QStringLiteral("plain_ns_per_sample"), plainNs},
                            {QStringLiteral("max_difference_rms"), worst},
                            {QStringLiteral("tolerance_rms"), kTolerance},
                            {QStringLiteral("agrees"), agrees},
                            {QStringLiteral("settings"), settings.toJson()}});
        } else {
            printText(
                QStringLiteral("EMG pipeline, %1 channel(s) x %2 samples at %3 Hz (%4 min)\n"
                               "fast:  %5 s CPU, %6 ns per sample per channel (best of %7; wall %12 ns; "
                               "first run %13 ns)\n"
                               "fast with moving RMS: %14 ns per sample per channel\n"
                               "plain: %8 s CPU, %9 ns per sample per channel (with moving RMS)\n"
                               "max difference fast vs plain: %10 x RMS (tolerance %11)")
                    .arg(channels)
                    .arg(samples)
                    .arg(fs)
                    .arg(minutes)
                    .arg(best, 0, 'f', 4)
                    .arg(fastNs, 0, 'f', 3)
                    .arg(repeat)
                    .arg(plainSeconds, 0, 'f', 4)
                    .arg(plainNs, 0, 'f', 3)
                    .arg(worst, 0, 'g', 3)
                    .arg(kTolerance, 0, 'g', 3)
                    .arg(nsPerSample(bestWall, samples, channels), 0, 'f', 3)
                    .arg(nsPerSample(cold, samples, channels), 0, 'f', 3)
                    .arg(nsPerSample(bestWithRms, samples, channels), 0, 'f', 3));
        }
        if (!agrees)
            return runtimeFailure(QStringLiteral("fast and plain EMG pipelines differ by %1 x RMS (> %2)")
                                      .arg(worst, 0, 'g', 3)
                                      .arg(kTolerance, 0, 'g', 3));
        return ExitOk;
    } catch (const std::exception &e) {
        return runtimeFailure(QString::fromUtf8(e.what()));
    }
}

} // namespace sare::cli
