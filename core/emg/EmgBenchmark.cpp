#include "core/emg/EmgBenchmark.h"

#include "core/emg/EmgLiftAnalysis.h"
#include "core/emg/EmgPipeline.h"
#include "core/emg/EmgResultComparison.h"
#include "core/emg/EmgTestSignal.h"
#include "core/emg/FastEmgPipeline.h"

#include <QElapsedTimer>
#include <algorithm>
#include <cmath>
#include <ctime>
#include <stdexcept>
#include <string>

namespace sare::emg {

namespace {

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

} // namespace

double EmgBenchmarkResult::nsPerSample(double s, int channels) const
{
    return s * 1e9 / (double(samples) * double(channels));
}

double EmgBenchmark::peakBytes(const EmgBenchmarkSettings &b)
{
    constexpr double kBytesPerSample = 80.0;
    const double samples = b.minutes * 60.0 * b.sampleRateHz;
    return kBytesPerSample * samples * (double(b.channels) + 1.0);
}

EmgBenchmarkResult EmgBenchmark::run(const EmgBenchmarkSettings &b)
{
    EmgBenchmarkResult out;
    const double fs = b.sampleRateHz;
    out.samples = std::size_t(std::llround(b.minutes * 60.0 * fs));
    std::vector<std::vector<double>> data;
    std::vector<std::span<const double>> spans;
    for (int c = 0; c < b.channels; ++c)
        data.push_back(EmgTestSignal::generate(EmgTestSignal::liftingEmg(fs, 1000 + c), out.samples));
    for (const auto &d : data)
        spans.emplace_back(d);

    // The pipeline of the speed target (band-pass, rectification, envelope,
    // iEMG, peak; moving RMS off), then the same with the moving RMS.
    EmgPipelineSettings withoutRms = out.pipeline;
    withoutRms.movingRmsWindowMs = 0.0;
    FastEmgPipeline fast(withoutRms, fs);
    FastEmgPipeline fastWithRms(out.pipeline, fs);
    if (out.samples < fast.minimumSamples())
        throw std::invalid_argument(std::to_string(out.samples) + " samples are too few for the filters");
    // Repetitions reuse the result buffers, so the best run measures the
    // pipeline rather than the kernel handing out fresh pages; the first
    // (cold) run is reported too.
    std::vector<EmgChannelResult> fastResults;
    out.seconds = out.wallSeconds = out.withMovingRmsSeconds = out.summarySeconds =
        out.summaryWithSpectraSeconds = INFINITY;
    for (int r = 0; r < b.repeat; ++r) {
        QElapsedTimer timer;
        const double cpuStart = threadCpuSeconds();
        timer.start();
        fast.process(spans, fastResults);
        out.wallSeconds = std::min(out.wallSeconds, double(timer.nsecsElapsed()) * 1e-9);
        const double cpu = threadCpuSeconds() - cpuStart;
        out.seconds = std::min(out.seconds, cpu);
        if (r == 0)
            out.coldSeconds = cpu;
    }
    for (int r = 0; r < b.repeat; ++r) {
        const double cpuStart = threadCpuSeconds();
        fastWithRms.process(spans, fastResults);
        out.withMovingRmsSeconds = std::min(out.withMovingRmsSeconds, threadCpuSeconds() - cpuStart);
    }

    // What `sare emg summary` runs once the file is read, with its defaults;
    // fresh results each time, as the command has.
    EmgLiftAnalysis analysis(out.pipeline, LiftSegmenter{});
    analysis.setStages(EmgStages::liftsOnly());
    std::vector<EmgChannelInput> inputs;
    for (const auto &span : spans)
        inputs.push_back({span, fs, 0.0});
    std::vector<ChannelLiftAnalysis> analysed;
    // First, and dropped before the plain run: it also keeps the band-passed
    // signals, which the spectra read (peakBytes() holds it).
    EmgLiftAnalysis withSpectra = analysis;
    withSpectra.setSpectralFatigue(SpectralFatigueSettings{});
    for (int r = 0; r < b.repeat; ++r) {
        analysed.clear();
        const double cpuStart = threadCpuSeconds();
        analysed = withSpectra.analyse(inputs, std::nullopt);
        out.summaryWithSpectraSeconds =
            std::min(out.summaryWithSpectraSeconds, threadCpuSeconds() - cpuStart);
    }
    for (int r = 0; r < b.repeat; ++r) {
        analysed.clear();
        const double cpuStart = threadCpuSeconds();
        analysed = analysis.analyse(inputs, std::nullopt);
        out.summarySeconds = std::min(out.summarySeconds, threadCpuSeconds() - cpuStart);
    }

    const EmgPipeline plain(out.pipeline, fs);
    for (std::size_t c = 0; c < spans.size(); ++c) {
        const double cpuStart = threadCpuSeconds();
        const EmgChannelResult reference = plain.process(spans[c]);
        out.plainSeconds += threadCpuSeconds() - cpuStart;
        // The summary keeps no band-passed signal or moving RMS: compare what it keeps.
        EmgChannelResult kept = reference;
        kept.bandpassed.clear();
        kept.movingRms.clear();
        out.maxDifferenceRms =
            std::max({out.maxDifferenceRms, compareResults(fastResults[c], reference).worst(),
                      compareResults(analysed[c].processed, kept).worst()});
    }
    return out;
}

} // namespace sare::emg
