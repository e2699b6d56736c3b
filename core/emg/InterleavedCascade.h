#pragma once
// Internal to FastEmgPipeline: a cascade of biquads run over two independent
// signals at once, one per lane of a 2-double SIMD vector (SSE2 on x86-64,
// NEON on AArch64, plain code elsewhere; GCC/Clang vector extensions).
//
// Why it is fast: each section's loop-carried dependency is the bottleneck,
// so the loop runs all sections per sample with their states in registers,
// evaluates each section in direct form I ordered so that only one multiply
// and one subtract sit on the recurrence, y[n] = (b0 x + ((b1 x1 + b2 x2) - a2 y2)) - a1 y1,
// and carries two channels per instruction. The first two samples run in
// transposed direct form II from SciPy's initial state; after them the
// DF-I history (x, y of the last two samples) describes the same state exactly.

#include "core/emg/Lanes.h"
#include "core/emg/SecondOrderSections.h"
#include "core/emg/SosFilter.h"

#include <array>

namespace sare::emg::detail {

template <int S> class InterleavedCascade {
public:
    // `unitState` is sosStepState(sos); first = the pass's first input sample per lane.
    InterleavedCascade(const SosCascade &sos, const SosState &unitState, Lanes first)
    {
        for (int k = 0; k < S; ++k) {
            m_b0[k] = broadcast(sos[k].b0);
            m_b1[k] = broadcast(sos[k].b1);
            m_b2[k] = broadcast(sos[k].b2);
            m_a1[k] = broadcast(sos[k].a1);
            m_a2[k] = broadcast(sos[k].a2);
            m_z0[k] = broadcast(unitState[k][0]) * first;
            m_z1[k] = broadcast(unitState[k][1]) * first;
        }
    }

    // Feeds `count` samples: source(t) gives the input pair of step t
    // (t counts from 0 within this call), sink(t, y) takes the output pair.
    template <class Source, class Sink> void run(std::size_t count, Source &&source, Sink &&sink)
    {
        std::size_t t = 0;
        for (; t < count && m_started < 2; ++t, ++m_started)
            sink(t, directFormIIStep(source(t)));
        if (t == count)
            return;
        // y1[k], y2[k]: section k-1's last two outputs (k = 0: the input), i.e.
        // section k's input history; y1[S], y2[S]: the cascade's output history.
        Lanes y1[S + 1], y2[S + 1];
        for (int k = 0; k <= S; ++k) {
            y1[k] = m_hist1[k];
            y2[k] = m_hist0[k];
        }
        for (; t < count; ++t) {
            Lanes x = source(t);
            for (int k = 0; k < S; ++k) {
                const Lanes y = (m_b0[k] * x + ((m_b1[k] * y1[k] + m_b2[k] * y2[k]) - m_a2[k] * y2[k + 1])) -
                                m_a1[k] * y1[k + 1];
                y2[k] = y1[k];
                y1[k] = x;
                x = y;
            }
            y2[S] = y1[S];
            y1[S] = x;
            sink(t, x);
        }
        for (int k = 0; k <= S; ++k) {
            m_hist1[k] = y1[k];
            m_hist0[k] = y2[k];
        }
    }

private:
    // scipy.signal.sosfilt's step; records the history the DF-I loop starts from.
    Lanes directFormIIStep(Lanes x)
    {
        Lanes *record = m_started == 0 ? m_hist0 : m_hist1;
        record[0] = x;
        for (int k = 0; k < S; ++k) {
            const Lanes y = m_b0[k] * x + m_z0[k];
            m_z0[k] = m_b1[k] * x - m_a1[k] * y + m_z1[k];
            m_z1[k] = m_b2[k] * x - m_a2[k] * y;
            x = y;
            record[k + 1] = y;
        }
        return x;
    }

    Lanes m_b0[S], m_b1[S], m_b2[S], m_a1[S], m_a2[S];
    Lanes m_z0[S], m_z1[S];
    Lanes m_hist0[S + 1] = {}, m_hist1[S + 1] = {}; // per stage: value two samples ago / one sample ago
    int m_started = 0;
};

} // namespace sare::emg::detail
