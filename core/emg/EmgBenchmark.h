#pragma once
// `sare bench emg`: times the EMG engine every command runs (FastEmgPipeline)
// and the whole analysis of `sare emg summary` after the import
// (EmgLiftAnalysis, with and without its spectral stage), on synthetic lifting
// EMG held in memory, and checks both against the plain EmgPipeline on the
// same data. Lives in core so the CLI only formats. Times are CPU time of the
// calling thread (on a shared machine wall time also counts other processes'
// turns); best of `repeat` runs.

#include "core/emg/EmgPipelineSettings.h"

namespace sare::emg {

struct EmgBenchmarkSettings {
    double minutes = 10.0;
    int channels = 2;
    double sampleRateHz = 10000.0;
    int repeat = 3;
};

struct EmgBenchmarkResult {
    std::size_t samples = 0; // per channel
    double seconds = 0.0;    // engine, moving RMS off (the speed target's pipeline), best run
    double wallSeconds = 0.0;
    double coldSeconds = 0.0;          // the first run, fresh output buffers
    double withMovingRmsSeconds = 0.0; // engine with the default 100 ms moving RMS
    double summarySeconds = 0.0;       // EmgLiftAnalysis as `emg summary` runs it, fresh results
    // The same with the spectral stage (MDF/MNF per channel and lift, their
    // trend: issue 24), which `emg summary` runs by default.
    double summaryWithSpectraSeconds = 0.0;
    double plainSeconds = 0.0;     // EmgPipeline, once per channel
    double maxDifferenceRms = 0.0; // worst of engine and summary vs plain, x RMS
    EmgPipelineSettings pipeline;  // the defaults, as the commands use them

    double nsPerSample(double s, int channels) const;
};

class EmgBenchmark {
public:
    // Throws std::invalid_argument when the recording is too short for the filters.
    static EmgBenchmarkResult run(const EmgBenchmarkSettings &settings);
    // The peak memory run() needs, from above: the inputs, the engine's and the summary's
    // outputs for every channel, and one channel's plain pipeline and comparison. Measured
    // (peak RSS of `sare bench emg`, 0.6-2.4 M samples per channel, 1-4 channels): under
    // 80 bytes per sample per channel plus 80 per sample for the plain one.
    static double peakBytes(const EmgBenchmarkSettings &settings);
};

} // namespace sare::emg
