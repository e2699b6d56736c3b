#pragma once
// The EMG pipeline of EmgPipeline, computed fast: channels are processed in
// pairs, one per SIMD lane; each zero-phase pass runs the whole cascade per
// sample with its state in registers (see InterleavedCascade.h); the odd
// extensions are generated on the fly; rectification and the iEMG sum ride
// along with the band-pass backward pass, the peak search with the envelope's
// backward pass. Results agree with EmgPipeline to rounding (direct form I
// instead of SciPy's transposed form II after the first two samples): the
// tests and `sare bench emg` check max |difference| <= 1e-9 x RMS.
// No whole-signal scratch: each pass writes its outputs where the next one
// reads them (docs/architecture.md, "Large blocks"), so process() touches only its
// results, and processInPlace() only the samples and one channel's envelope.

#include "core/emg/BandpassedSignal.h"
#include "core/emg/EmgChannelResult.h"
#include "core/emg/EmgPipelineSettings.h"

#include <cstddef>
#include <functional>
#include <optional>
#include <span>
#include <utility>
#include <vector>

namespace sare::emg {

class FastEmgPipeline {
public:
    FastEmgPipeline(const EmgPipelineSettings &settings, double sampleRateHz);

    EmgChannelResult process(std::span<const double> raw);
    // All channels share this pipeline's sample rate; channels of equal length are paired.
    std::vector<EmgChannelResult> process(const std::vector<std::span<const double>> &channels);
    // The same into existing results, reusing their memory (no allocation when
    // the sizes repeat, as in a benchmark or a stream of equal-length trials).
    void process(const std::vector<std::span<const double>> &channels,
                 std::vector<EmgChannelResult> &results);

    // For callers that keep no whole-signal output (a summary of a long
    // recording): overwrites each channel's samples with its rectified signal,
    // then computes the envelopes into buffers reused for the next channels
    // (two consecutive channels of one length at once, in the SIMD lanes, up
    // to 8 Mi samples each; longer ones one at a time) and calls visit(k,
    // summary, rectified, envelope) for k in order. `summary` has the iEMG and
    // peak and no vectors; the spans are valid during the call. Peak memory
    // beyond the samples: two envelopes of channels up to 8 Mi samples, one
    // envelope of longer channels. The channels must not
    // share memory (each is overwritten once). Throws
    // std::invalid_argument, before anything is overwritten, for a channel
    // shorter than minimumSamples().
    // With setKeepSigns(true), `signs` holds the band-passed signal's sign
    // bits (BandpassedSignal(rectified, *signs) reads it back exactly, for the
    // spectral stage; the visitor may move them away); else nullptr.
    using Visitor = std::function<void(std::size_t channel, const EmgChannelResult &summary,
                                       std::span<const double> rectified, std::span<const double> envelope,
                                       SignBits *signs)>;
    void processInPlace(const std::vector<std::span<double>> &channels, const Visitor &visit);

    // Stages to keep (default: all). Without bandpassed, that vector stays
    // empty; the moving RMS is computed from the rectified signal either way
    // (|x|^2 = x^2, so the values are identical).
    void setStages(const EmgStages &stages) { m_stages = stages; }
    // processInPlace keeps one sign bit per sample (1/64 of the samples' memory).
    void setKeepSigns(bool keep) { m_keepSigns = keep; }

    std::size_t minimumSamples() const;
    const EmgPipelineSettings &settings() const { return m_settings; }

private:
    void processPair(std::span<const double> a, std::span<const double> b, EmgChannelResult &ra,
                     EmgChannelResult *rb);
    // Channels paired for the two SIMD lanes: equal lengths share; a lone one has no partner.
    static std::vector<std::pair<std::size_t, std::optional<std::size_t>>>
    lanePairs(const std::vector<std::size_t> &lengths);

    EmgPipelineSettings m_settings;
    double m_sampleRateHz;
    SosCascade m_bandPass;
    SosCascade m_envelope;
    EmgStages m_stages;
    bool m_keepSigns = false;
};

} // namespace sare::emg
