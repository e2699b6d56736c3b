#include "core/emg/FastEmgPipeline.h"

#include "core/emg/EmgMeasures.h"
#include "core/emg/InterleavedCascade.h"
#include "core/emg/LargeBuffer.h"
#include "core/emg/ZeroPhaseFilter.h"

#include <algorithm>
#include <cstddef>
#include <cstdint>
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

// Where a pass writes the two channels' outputs (a == b for a lone channel).
struct PairOutput {
    double *a;
    double *b;
    void store(std::size_t i, Lanes y) const
    {
        a[i] = y[0];
        b[i] = y[1];
    }
};

// Forward pass over the odd extension of `in` (length n + 2 pad). The outputs
// for the signal's own samples go to `out`, which may alias `in`: each input
// is read before its slot is written, and the inputs the tail extension needs
// are saved first. The tail's outputs go to `tail` (pad pairs); the head's
// only warm the cascade up, as the backward pass never reads them.
template <int S>
void forwardPass(const SosCascade &sos, const SosState &unit, PairInput in, std::size_t n, std::size_t pad,
                 PairOutput out, std::vector<Lanes> &tail)
{
    const Lanes x0 = in.at(0), xLast = in.at(n - 1);
    std::vector<Lanes> end(pad + 1); // in[n - 1 - pad .. n - 1]
    for (std::size_t k = 0; k <= pad; ++k)
        end[k] = in.at(n - 1 - pad + k);
    auto head = [&](std::size_t t) { return 2.0 * x0 - in.at(pad - t); };
    detail::InterleavedCascade<S> cascade(sos, unit, head(0));
    cascade.run(pad, head, [](std::size_t, Lanes) {});
    cascade.run(
        n, [&](std::size_t t) { return in.at(t); }, [&](std::size_t t, Lanes y) { out.store(t, y); });
    tail.resize(pad);
    // Extension sample t is 2 x[n-1] - x[n-2-t], i.e. end[pad - 1 - t].
    cascade.run(
        pad, [&](std::size_t t) { return 2.0 * xLast - end[pad - 1 - t]; },
        [&](std::size_t t, Lanes y) { tail[t] = y; });
}

// Backward pass over a forward pass's outputs (`forward` for the signal's
// samples, then `tail`); `keep(i, y)` receives the outputs for signal samples
// i = n-1 down to 0 and may overwrite forward[i], which is read just before.
template <int S, class Keep>
void backwardPass(const SosCascade &sos, const SosState &unit, PairInput forward,
                  const std::vector<Lanes> &tail, std::size_t n, Keep &&keep)
{
    const std::size_t pad = tail.size();
    detail::InterleavedCascade<S> cascade(sos, unit, pad ? tail[pad - 1] : forward.at(n - 1));
    cascade.run(
        pad, [&](std::size_t t) { return tail[pad - 1 - t]; }, [](std::size_t, Lanes) {});
    cascade.run(
        n, [&](std::size_t t) { return forward.at(n - 1 - t); },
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

// Zero-phase band-pass of a pair, rectified: forward from `in` into `rect`,
// backward in place there (and into `bandpassed` when kept). `rect` may alias `in`.
// With `signs` (two, one per lane; the same one twice for a lone channel),
// each lane's sign bits, so the band-passed signal can be read back from the
// rectified one (BandpassedSignal).
void bandPassRectify(const SosCascade &sos, PairInput in, PairOutput rect, const PairOutput *bandpassed,
                     std::size_t n, LaneSum &sum, SignBits *const *signs = nullptr)
{
    const std::size_t pad = sosfiltfiltPadLength(sos);
    const SosState unit = sosStepState(sos);
    std::vector<Lanes> tail;
    withSectionCount(sos.size(), [&](auto s) {
        constexpr int S = decltype(s)::value;
        forwardPass<S>(sos, unit, in, n, pad, rect, tail);
        auto rectify = [&](std::size_t i, Lanes y) {
            const Lanes r = detail::absolute(y);
            rect.store(i, r);
            sum.add(r);
        };
        const PairInput forward{rect.a, rect.b};
        if (bandpassed) {
            backwardPass<S>(sos, unit, forward, tail, n, [&](std::size_t i, Lanes y) {
                bandpassed->store(i, y);
                rectify(i, y);
            });
        } else if (signs) {
            SignBits &a = *signs[0], &b = *signs[1];
            a.reset(n);
            if (&b != &a)
                b.reset(n);
            // The pass runs from the last sample down: a word of bits is
            // gathered in registers and stored once it is complete.
            std::size_t word = (n - 1) >> 6;
            std::uint64_t bitsA = 0, bitsB = 0;
            backwardPass<S>(sos, unit, forward, tail, n, [&](std::size_t i, Lanes y) {
                if ((i >> 6) != word) {
                    a.setWord(word, bitsA);
                    b.setWord(word, bitsB);
                    word = i >> 6;
                    bitsA = bitsB = 0;
                }
                bitsA |= std::uint64_t(y[0] < 0.0) << (i & 63);
                bitsB |= std::uint64_t(y[1] < 0.0) << (i & 63);
                rectify(i, y);
            });
            a.setWord(word, bitsA);
            b.setWord(word, bitsB);
        } else {
            backwardPass<S>(sos, unit, forward, tail, n, rectify);
        }
    });
}

// Zero-phase envelope of a rectified pair into `envelope` (not aliasing
// `rect`, which stays); returns each lane's maximum.
Lanes lowPass(const SosCascade &sos, PairInput rect, PairOutput envelope, std::size_t n)
{
    const std::size_t pad = sosfiltfiltPadLength(sos);
    const SosState unit = sosStepState(sos);
    std::vector<Lanes> tail;
    Lanes best = {-std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity()};
    withSectionCount(sos.size(), [&](auto s) {
        constexpr int S = decltype(s)::value;
        forwardPass<S>(sos, unit, rect, n, pad, envelope, tail);
        backwardPass<S>(sos, unit, PairInput{envelope.a, envelope.b}, tail, n, [&](std::size_t i, Lanes y) {
            envelope.store(i, y);
            best = y > best ? y : best; // one maxpd; the index is found afterwards
        });
    });
    return best;
}

// The first sample holding the maximum, as std::max_element would pick.
std::size_t firstIndexOf(std::span<const double> envelope, double value)
{
    std::size_t i = 0;
    while (i + 1 < envelope.size() && envelope[i] != value)
        ++i;
    return i;
}

// iEMG: the trapezoidal rule over a rectified signal, from its plain sum.
double trapezoid(double sum, std::span<const double> rectified, double sampleRateHz)
{
    return (sum - 0.5 * (rectified.front() + rectified.back())) / sampleRateHz;
}

// Longest channel whose envelope processInPlace computes in a pair, with a
// second buffer: 8 Mi samples (64 MiB), 14 minutes at 10 kHz. The pair halves
// the envelope's cost (a lone lane costs as much as two); beyond this the
// second buffer would cost more memory than the time is worth.
constexpr std::size_t kPairedEnvelopeSamples = std::size_t(8) << 20;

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

std::vector<std::pair<std::size_t, std::optional<std::size_t>>>
FastEmgPipeline::lanePairs(const std::vector<std::size_t> &lengths)
{
    std::vector<std::pair<std::size_t, std::optional<std::size_t>>> pairs;
    std::vector<bool> done(lengths.size(), false);
    for (std::size_t i = 0; i < lengths.size(); ++i) {
        if (done[i])
            continue;
        done[i] = true;
        std::size_t partner = i + 1;
        while (partner < lengths.size() && (done[partner] || lengths[partner] != lengths[i]))
            ++partner;
        if (partner < lengths.size()) {
            done[partner] = true;
            pairs.emplace_back(i, partner);
        } else {
            pairs.emplace_back(i, std::nullopt);
        }
    }
    return pairs;
}

void FastEmgPipeline::process(const std::vector<std::span<const double>> &channels,
                              std::vector<EmgChannelResult> &results)
{
    results.resize(channels.size());
    std::vector<std::size_t> lengths;
    for (const auto &c : channels)
        lengths.push_back(c.size());
    for (const auto &[i, partner] : lanePairs(lengths)) {
        if (partner)
            processPair(channels[i], channels[*partner], results[i], &results[*partner]);
        else
            processPair(channels[i], channels[i], results[i], nullptr);
    }
}

void FastEmgPipeline::processPair(std::span<const double> a, std::span<const double> b, EmgChannelResult &ra,
                                  EmgChannelResult *rb)
{
    const std::size_t n = a.size();
    requireLongerThanPad(n, minimumSamples() - 1);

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
    const PairOutput rect{ra.rectified.data(), outB.rectified.data()};
    const PairOutput bandpassed{ra.bandpassed.data(), outB.bandpassed.data()};
    LaneSum rectifiedSum;
    bandPassRectify(m_bandPass, PairInput{a.data(), b.data()}, rect,
                    m_stages.bandpassed ? &bandpassed : nullptr, n, rectifiedSum);
    const Lanes best = lowPass(m_envelope, PairInput{rect.a, rect.b},
                               PairOutput{ra.envelope.data(), outB.envelope.data()}, n);

    const std::size_t rmsWindow = m_settings.movingRmsWindowSamples(m_sampleRateHz);
    EmgChannelResult *results[2] = {&ra, rb};
    for (int lane = 0; lane < 2; ++lane) {
        EmgChannelResult *r = results[lane];
        if (!r)
            continue;
        r->iemg = trapezoid(rectifiedSum.lane(lane), r->rectified, m_sampleRateHz);
        r->peak.value = best[lane];
        r->peak.index = firstIndexOf(r->envelope, best[lane]);
        r->peak.timeS = double(r->peak.index) / m_sampleRateHz;
        if (m_stages.movingRms)
            movingRms(r->rectified, rmsWindow, r->movingRms);
        else
            r->movingRms.clear();
    }
}

void FastEmgPipeline::processInPlace(const std::vector<std::span<double>> &channels, const Visitor &visit)
{
    std::vector<std::size_t> lengths;
    for (const auto &c : channels) {
        requireLongerThanPad(c.size(), minimumSamples() - 1);
        lengths.push_back(c.size());
    }
    std::vector<double> iemg(channels.size());
    std::vector<SignBits> signs(m_keepSigns ? channels.size() : 0);
    for (const auto &[i, partner] : lanePairs(lengths)) {
        const std::span<double> a = channels[i], b = partner ? channels[*partner] : channels[i];
        LaneSum sum;
        SignBits *laneSigns[2] = {nullptr, nullptr};
        if (m_keepSigns)
            laneSigns[0] = laneSigns[1] = &signs[i];
        if (m_keepSigns && partner)
            laneSigns[1] = &signs[*partner];
        bandPassRectify(m_bandPass, PairInput{a.data(), b.data()}, PairOutput{a.data(), b.data()}, nullptr,
                        a.size(), sum, m_keepSigns ? laneSigns : nullptr);
        iemg[i] = trapezoid(sum.lane(0), a, m_sampleRateHz);
        if (partner)
            iemg[*partner] = trapezoid(sum.lane(1), b, m_sampleRateHz);
    }
    // Envelopes: two consecutive channels of one length share the SIMD lanes
    // into two buffers while a channel is short enough (kPairedEnvelopeSamples);
    // a longer recording keeps one buffer for one channel after another, so its
    // peak stays the samples plus one envelope. A lane computes the same values
    // alone as in a pair, and the channels are visited in order either way.
    SampleVector envelope, partnerEnvelope;
    const auto visitOne = [&](std::size_t k, double best, std::span<const double> rect,
                              std::span<const double> env) {
        EmgChannelResult summary;
        summary.sampleRateHz = m_sampleRateHz;
        summary.iemg = iemg[k];
        summary.peak.value = best;
        summary.peak.index = firstIndexOf(env, best);
        summary.peak.timeS = double(summary.peak.index) / m_sampleRateHz;
        visit(k, summary, rect, env, m_keepSigns ? &signs[k] : nullptr);
    };
    for (std::size_t k = 0; k < channels.size();) {
        const std::span<const double> rect = channels[k];
        const bool pair = k + 1 < channels.size() && channels[k + 1].size() == rect.size() &&
                          rect.size() <= kPairedEnvelopeSamples;
        const std::span<const double> partner = pair ? std::span<const double>(channels[k + 1]) : rect;
        resizeForOutput(envelope, rect.size());
        if (pair)
            resizeForOutput(partnerEnvelope, rect.size());
        double *partnerOut = pair ? partnerEnvelope.data() : envelope.data();
        const Lanes best = lowPass(m_envelope, PairInput{rect.data(), partner.data()},
                                   PairOutput{envelope.data(), partnerOut}, rect.size());
        visitOne(k, best[0], rect, envelope);
        if (pair)
            visitOne(k + 1, best[1], partner, partnerEnvelope);
        k += pair ? 2 : 1;
    }
}

} // namespace sare::emg
