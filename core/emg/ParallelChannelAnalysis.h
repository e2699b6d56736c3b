#pragma once
// One recording's channels analysed on several threads (docs/architecture.md,
// "Batch EMG summary"): EmgLiftAnalysis::analyseInPlace on consecutive groups
// of the channels, one group per thread. The pipeline's SIMD lanes compute
// each channel alone with the same operations as in a pair, so the results are
// bit for bit those of one thread, whatever the thread count.

#include "core/emg/EmgLiftAnalysis.h"

#include <cstddef>
#include <optional>
#include <vector>

namespace sare::emg {

// `threads` (>= 1) bounds the threads used, the caller's own included; the
// channels are split into at most `threads` groups of consecutive pairs of
// channels (a pair costs one thread what one channel does, so a two-channel
// recording stays on one thread). Throws
// EmgChannelError naming the first failing channel in the order a single
// thread would have reported it (by sample rate, then input order).
std::vector<ChannelLiftAnalysis> analyseInPlaceOnThreads(const EmgLiftAnalysis &analysis,
                                                         const std::vector<EmgChannelBuffer> &channels,
                                                         const std::optional<std::vector<LiftWindow>> &lifts,
                                                         std::size_t threads);

} // namespace sare::emg
