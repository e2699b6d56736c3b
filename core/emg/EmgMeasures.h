#pragma once
// Scalar and running measures of a processed EMG channel.

#include "core/emg/EmgChannelResult.h"
#include "core/emg/SampleVector.h"

#include <cmath>
#include <span>
#include <vector>

namespace sare::emg {

// Compensated (Neumaier) sum: the result does not depend on the summation length.
// add() is inline: every lift's iEMG runs it per sample, and as a call it was
// 12 % of `sare emg summary` (docs/architecture.md, "Batch EMG summary").
class CompensatedSum {
public:
    void add(double v)
    {
        const double t = m_sum + v;
        if (std::fabs(m_sum) >= std::fabs(v))
            m_compensation += (m_sum - t) + v;
        else
            m_compensation += (v - t) + m_sum;
        m_sum = t;
    }
    double value() const { return m_sum + m_compensation; }

private:
    double m_sum = 0.0;
    double m_compensation = 0.0;
};

// Trapezoidal integral of uniformly sampled values: dt * (sum - (first + last) / 2).
double trapezoidIntegral(std::span<const double> values, double sampleRateHz);

// sqrt(mean(x^2)) over a centred window of `windowSamples` (odd) samples; the
// window is truncated at both ends of the signal.
std::vector<double> movingRms(std::span<const double> x, std::size_t windowSamples);
void movingRms(std::span<const double> x, std::size_t windowSamples,
               std::vector<double> &out); // reuses `out`
void movingRms(std::span<const double> x, std::size_t windowSamples, SampleVector &out);

// First maximum. Throws std::invalid_argument for an empty signal.
EmgPeak findPeak(std::span<const double> envelope, double sampleRateHz);

double rootMeanSquare(std::span<const double> x);

} // namespace sare::emg
