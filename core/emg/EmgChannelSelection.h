#pragma once
// Which channels of a recording the EMG pipeline runs on, and why the others
// are left out. A recording mixes EMG with other signals (the suit's own EDF+
// has "SKS pressure", "Strain", ..., "EMG 1"; a LabChart export may hold a
// 100 Hz channel that no 50-400 Hz band-pass fits): one channel that cannot
// take the pipeline must not refuse the whole file, and the user must see
// what was skipped and why rather than a channel silently missing.
//
// Rules, in order:
//  1. Without an explicit choice, when some channel's label names EMG
//     ("EMG 1", "EMG left", "sEMG"), the channels whose labels do not are
//     skipped as "not EMG"; when no label names EMG, every channel is a
//     candidate (a CSV with columns "ch1", "ch2"). The strain channel used for
//     the lifts is never a candidate.
//  2. A candidate is skipped when the pipeline's filters cannot work at its
//     sample rate, when it is shorter than the filters' padding, or when it
//     has gaps (empty or NaN samples), with that reason.

#include "core/emg/EmgPipelineSettings.h"

#include <QString>
#include <optional>
#include <vector>

namespace sare::emg {

struct EmgChannelCandidate {
    QString name;
    double sampleRateHz = 0.0;
    std::size_t samples = 0;
    std::size_t gapSamples = 0;
};

struct SkippedChannel {
    std::size_t index = 0; // into the candidates
    QString name;
    QString reason; // one sentence, without the channel's name
};

struct EmgChannelSelection {
    std::vector<std::size_t> selected; // indices into the candidates, in order
    std::vector<SkippedChannel> skipped;
};

// True when the label names surface EMG: the word "EMG" (or "sEMG"), any case.
bool isEmgLabel(const QString &label);

// `requested`: the channels the user named (indices, in their order), or
// nullopt to choose automatically; `strainIndex`: the strain channel, if any.
EmgChannelSelection selectEmgChannels(const std::vector<EmgChannelCandidate> &channels,
                                      const EmgPipelineSettings &settings,
                                      const std::optional<std::vector<std::size_t>> &requested,
                                      std::optional<std::size_t> strainIndex);

} // namespace sare::emg
