#include "core/emg/ParallelChannelAnalysis.h"

#include <algorithm>
#include <exception>
#include <thread>
#include <tuple>

namespace sare::emg {

namespace {

struct GroupOutcome {
    std::vector<ChannelLiftAnalysis> results;
    std::optional<EmgChannelError> error; // its channel() already an index into the whole input
    std::exception_ptr other;             // anything else, rethrown as is
};

void analyseGroup(const EmgLiftAnalysis &analysis, const std::vector<EmgChannelBuffer> &channels,
                  std::size_t first, std::size_t count, const std::optional<std::vector<LiftWindow>> &lifts,
                  std::size_t spectralThreads, GroupOutcome &out)
{
    const std::vector<EmgChannelBuffer> group(channels.begin() + std::ptrdiff_t(first),
                                              channels.begin() + std::ptrdiff_t(first + count));
    try {
        out.results = analysis.analyseInPlace(group, lifts, spectralThreads);
    } catch (const EmgChannelError &e) {
        out.error.emplace(first + e.channel(), e.what());
    } catch (...) {
        out.other = std::current_exception();
    }
}

} // namespace

std::vector<ChannelLiftAnalysis> analyseInPlaceOnThreads(const EmgLiftAnalysis &analysis,
                                                         const std::vector<EmgChannelBuffer> &channels,
                                                         const std::optional<std::vector<LiftWindow>> &lifts,
                                                         std::size_t threads)
{
    // Whole pairs per thread: two channels share one thread's SIMD lanes for
    // the cost of one, so splitting a pair over two threads costs more CPU and
    // (measured on a 2-channel recording) more wall time too.
    const std::size_t pairs = (channels.size() + 1) / 2;
    const std::size_t groups = std::clamp<std::size_t>(threads, 1, std::max<std::size_t>(pairs, 1));
    // The spectral stage runs after a group's pipeline, one channel per
    // thread: a group of one pair still uses two threads for it.
    const std::size_t spectralThreads = std::max<std::size_t>(1, threads / groups);
    if (groups == 1)
        return analysis.analyseInPlace(channels, lifts, spectralThreads);

    // Consecutive groups of near-equal numbers of pairs; the earlier groups take the remainder.
    std::vector<GroupOutcome> outcomes(groups);
    std::vector<std::pair<std::size_t, std::size_t>> spans; // first, count
    const std::size_t base = pairs / groups, extra = pairs % groups;
    for (std::size_t g = 0, first = 0; g < groups; ++g) {
        const std::size_t count = std::min(2 * (base + (g < extra ? 1 : 0)), channels.size() - first);
        spans.emplace_back(first, count);
        first += count;
    }
    {
        std::vector<std::jthread> helpers;
        for (std::size_t g = 1; g < groups; ++g)
            helpers.emplace_back([&, g] {
                analyseGroup(analysis, channels, spans[g].first, spans[g].second, lifts, spectralThreads,
                             outcomes[g]);
            });
        analyseGroup(analysis, channels, spans[0].first, spans[0].second, lifts, spectralThreads,
                     outcomes[0]);
    } // the jthreads join here

    for (const GroupOutcome &o : outcomes)
        if (o.other)
            std::rethrow_exception(o.other);
    // One thread reports the lowest rate's channels first, each rate in input order.
    const EmgChannelError *first = nullptr;
    auto key = [&](const EmgChannelError &e) {
        return std::make_tuple(channels[e.channel()].sampleRateHz, e.channel());
    };
    for (const GroupOutcome &o : outcomes)
        if (o.error && (!first || key(*o.error) < key(*first)))
            first = &*o.error;
    if (first)
        throw *first;

    std::vector<ChannelLiftAnalysis> out;
    out.reserve(channels.size());
    for (GroupOutcome &o : outcomes)
        for (ChannelLiftAnalysis &r : o.results)
            out.push_back(std::move(r));
    return out;
}

} // namespace sare::emg
