#pragma once
// Smoothed strain, its rate and the extrema the extension detector needs,
// updated once per SKS sample. The rate is the slope of the smoothed strain
// over a window (not a sample-to-sample difference, which at 500 Hz turns
// 0.1 % of noise into tens of %/s). Fixed-size history: no allocation.

#include "core/control/SuitSignals.h"

#include <array>

namespace sare::control {

class StrainTracker {
public:
    void configure(double filterTimeConstantMs, double rateWindowMs);
    void reset();

    void update(double strainPct, TimeUs now);

    bool valid() const { return m_count > 0; }
    double strainPct() const { return m_filtered; }
    double ratePctPerS() const { return m_rate; }

    // Extremum tracking since the last resetPeak()/resetTrough().
    void resetPeak() { m_peak = m_filtered; }
    void resetTrough() { m_trough = m_filtered; }
    double peakPct() const { return m_peak; }
    double troughPct() const { return m_trough; }

private:
    struct Point {
        TimeUs timeUs = 0;
        double strainPct = 0.0;
    };
    // 256 points cover a 200 ms window (the parameter's maximum) up to 1.28 kHz.
    static constexpr int kHistory = 256;

    double m_tauUs = 0.0;
    TimeUs m_windowUs = 0;
    std::array<Point, kHistory> m_history{};
    int m_next = 0;
    int m_count = 0;
    TimeUs m_lastUs = 0;
    double m_filtered = 0.0;
    double m_rate = 0.0;
    double m_peak = 0.0;
    double m_trough = 0.0;
};

} // namespace sare::control
