#include "core/emg/FastEmgPipeline.h"

#include "core/emg/EmgMeasures.h"
#include "core/emg/InterleavedCascade.h"
#include "core/emg/LargeBuffer.h"
#include "core/emg/ZeroPhaseFilter.h"

#include <algorithm>
#include <limits>
#include <stdexcept>
#include <type_traits>

namespace sare::emg {

namespace {

using detail::Lanes;

constexpr int kMaxSections = 11; // order-10 band-pass (10 sections) + notch

template <class F> void withSectionCount(std::size_t sections, F &&f)
{
    auto pick = [&]<int... S>(std::integer_sequence<int, S...>)
    {
        bool done = false;
        ((sections == std::size_t(S + 1) ? (f(std::integral_constant<int, S + 1>{}), done = true) : false),
         ...);
        if (!done)
            throw std::invalid_argument("fast EMG pipeline supports 1.." + std::to_string(kMaxSections) +
                                        " sections, got " + std::to_string(sections));
    };
    pick(std::make_integer_sequence<int, kMaxSections>{});
}

// The two channels of a lane pair, read sample by sample.
struct PairInput {
    const double *a;
    const double *b;
    Lanes at(std::size_t i) const { return Lanes{a[i], b[i]}; }
};

// Forward pass over the odd extension of `in` (length n + 2 pad), written interleaved to `out`.
template <int S>
void forwardPass(const SosCascade &sos, const SosState &unit, PairInput in, std::size_t n, std::size_t pad,
                 double *out)
{
    const Lanes x0 = in.at(0), xLast = in.at(n - 1);
    auto head = [&](std::size_t t) { return 2.0 * x0 - in.at(pad - t); };
    detail::InterleavedCascade<S> cascade(sos, unit, head(0));
    auto store = [](double *base) {
        return [base](std::size_t t, Lanes y) { detail::storePair(base + 2 * t, y); };
    };
    cascade.run(pad, head, store(out));
    cascade.run(
        n, [&](std::size_t t) { return in.at(t); }, store(out + 2 * pad));
    cascade.run(
        pad, [&](std::size_t t) { return 2.0 * xLast - in.at(n - 2 - t); }, store(out + 2 * (pad + n)));
}

// Backward pass over the forward output; `keep(i, y)` receives the outputs for
// signal samples i = n-1 down to 0 (the padding's outputs are not needed).
template <int S, class Keep>
void backwardPass(const SosCascade &sos, const SosState &unit, const double *forward, std::size_t n,
                  std::size_t pad, Keep &&keep)
{
    const std::size_t last = n + 2 * pad - 1;
    auto reversed = [&](std::size_t j) { return detail::loadPair(forward + 2 * j); };
    detail::InterleavedCascade<S> cascade(sos, unit, reversed(last));
    cascade.run(
        pad, [&](std::size_t t) { return reversed(last - t); }, [](std::size_t, Lanes) {});
    cascade.run(
        n, [&](std::size_t t) { return reversed(last - pad - t); },
        [&](std::size_t t, Lanes y) { keep(n - 1 - t, y); });
}

// Sums a long run of values in blocks so rounding stays at the level of a block.
class LaneSum {
public:
    void add(Lanes v)
    {
        m_block += v;
        if (++m_count == 4096)
            fold();
    }
    double lane(int k)
    {
        fold();
        return k == 0 ? m_a.value() : m_b.value();
    }

private:
    void fold()
    {
        m_a.add(m_block[0]);
        m_b.add(m_block[1]);
        m_block = Lanes{0.0, 0.0};
        m_count = 0;
    }
    Lanes m_block = {0.0, 0.0};
    int m_count = 0;
    CompensatedSum m_a, m_b;
};

} // namespace

FastEmgPipeline::FastEmgPipeline(const EmgPipelineSettings &settings, double sampleRateHz)
    : m_settings(settings), m_sampleRateHz(sampleRateHz), m_bandPass(settings.bandPassCascade(sampleRateHz)),
      m_envelope(settings.envelopeCascade(sampleRateHz))
{
    if (m_bandPass.size() > std::size_t(kMaxSections) || m_envelope.size() > std::size_t(kMaxSections))
        throw std::invalid_argument("fast EMG pipeline: too many filter sections");
}

std::size_t FastEmgPipeline::minimumSamples() const
{
    return std::max(sosfiltfiltPadLength(m_bandPass), sosfiltfiltPadLength(m_envelope)) + 1;
}

EmgChannelResult FastEmgPipeline::process(std::span<const double> raw)
{
    EmgChannelResult r;
    processPair(raw, raw, r, nullptr);
    return r;
}

std::vector<EmgChannelResult> FastEmgPipeline::process(const std::vector<std::span<const double>> &channels)
{
    std::vector<EmgChannelResult> results;
    process(channels, results);
    return results;
}

void FastEmgPipeline::process(const std::vector<std::span<const double>> &channels,
                              std::vector<EmgChannelResult> &results)
{
    results.resize(channels.size());
    std::vector<bool> done(channels.size(), false);
    for (std::size_t i = 0; i < channels.size(); ++i) {
        if (done[i])
            continue;
        done[i] = true;
        std::size_t partner = i + 1;
        while (partner < channels.size() && (done[partner] || channels[partner].size() != channels[i].size()))
            ++partner;
        if (partner < channels.size()) {
            done[partner] = true;
            processPair(channels[i], channels[partner], results[i], &results[partner]);
        } else {
            processPair(channels[i], channels[i], results[i], nullptr);
        }
    }
}

void FastEmgPipeline::processPair(std::span<const double> a, std::span<const double> b, EmgChannelResult &ra,
                                  EmgChannelResult *rb)
{
    const std::size_t n = a.size();
    requireLongerThanPad(n, minimumSamples() - 1);
    const std::size_t padBand = sosfiltfiltPadLength(m_bandPass);
    const std::size_t padEnvelope = sosfiltfiltPadLength(m_envelope);
    const SosState unitBand = sosStepState(m_bandPass);
    const SosState unitEnvelope = sosStepState(m_envelope);

    // Lane b writes to the same arrays as lane a when there is no partner: it
    // computes the same values from the same input.
    EmgChannelResult &outB = rb ? *rb : ra;
    for (EmgChannelResult *r : {&ra, &outB}) {
        r->sampleRateHz = m_sampleRateHz;
        if (m_stages.bandpassed)
            resizeForOutput(r->bandpassed, n);
        else
            r->bandpassed.clear();
        resizeForOutput(r->rectified, n);
        resizeForOutput(r->envelope, n);
    }
    resizeForOutput(m_work, 2 * (n + 2 * std::max(padBand, padEnvelope)));
    double *work = m_work.data();
    double *bpA = ra.bandpassed.data(), *bpB = outB.bandpassed.data();
    double *rectA = ra.rectified.data(), *rectB = outB.rectified.data();
    double *envA = ra.envelope.data(), *envB = outB.envelope.data();

    LaneSum rectifiedSum;
    withSectionCount(m_bandPass.size(), [&](auto s) {
        constexpr int S = decltype(s)::value;
        forwardPass<S>(m_bandPass, unitBand, PairInput{a.data(), b.data()}, n, padBand, work);
        auto rectify = [&](std::size_t i, Lanes y) {
            const Lanes r = detail::absolute(y);
            rectA[i] = r[0];
            rectB[i] = r[1];
            rectifiedSum.add(r);
        };
        if (m_stages.bandpassed) {
            backwardPass<S>(m_bandPass, unitBand, work, n, padBand, [&](std::size_t i, Lanes y) {
                bpA[i] = y[0];
                bpB[i] = y[1];
                rectify(i, y);
            });
        } else {
            backwardPass<S>(m_bandPass, unitBand, work, n, padBand, rectify);
        }
    });

    Lanes best = {-std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity()};
    withSectionCount(m_envelope.size(), [&](auto s) {
        constexpr int S = decltype(s)::value;
        forwardPass<S>(m_envelope, unitEnvelope, PairInput{rectA, rectB}, n, padEnvelope, work);
        backwardPass<S>(m_envelope, unitEnvelope, work, n, padEnvelope, [&](std::size_t i, Lanes y) {
            envA[i] = y[0];
            envB[i] = y[1];
            best = y > best ? y : best; // one maxpd; the index is found afterwards
        });
    });
    // The first sample holding the maximum, as std::max_element would pick.
    auto firstIndexOf = [n](const double *env, double value) {
        std::size_t i = 0;
        while (i + 1 < n && env[i] != value)
            ++i;
        return i;
    };

    const std::size_t rmsWindow = m_settings.movingRmsWindowSamples(m_sampleRateHz);
    EmgChannelResult *results[2] = {&ra, rb};
    for (int lane = 0; lane < 2; ++lane) {
        EmgChannelResult *r = results[lane];
        if (!r)
            continue;
        const double sum = rectifiedSum.lane(lane) - 0.5 * (r->rectified.front() + r->rectified.back());
        r->iemg = sum / m_sampleRateHz;
        r->peak.value = best[lane];
        r->peak.index = firstIndexOf(r->envelope.data(), best[lane]);
        r->peak.timeS = double(r->peak.index) / m_sampleRateHz;
        if (m_stages.movingRms)
            movingRms(r->rectified, rmsWindow, r->movingRms);
        else
            r->movingRms.clear();
    }
}

} // namespace sare::emg
