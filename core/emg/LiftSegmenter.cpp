#include "core/emg/LiftSegmenter.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace sare::emg {

namespace {

void require(bool ok, const std::string &message)
{
    if (!ok)
        throw std::invalid_argument(message);
}

} // namespace

void StrainSegmentationSettings::validate() const
{
    require(std::isfinite(upperFraction) && upperFraction > 0 && upperFraction < 1,
            "strain segmentation: upperFraction must be in (0, 1), got " + std::to_string(upperFraction));
    require(std::isfinite(lowerFraction) && lowerFraction >= 0 && lowerFraction < upperFraction,
            "strain segmentation: lowerFraction must be in [0, upperFraction), got " +
                std::to_string(lowerFraction));
    require(std::isfinite(minDurationS) && minDurationS >= 0,
            "strain segmentation: minDurationS must be >= 0, got " + std::to_string(minDurationS));
}

LiftSegmenter::LiftSegmenter(const StrainSegmentationSettings &strain, const OnsetSettings &onset)
    : m_strain(strain), m_onset(onset)
{
    m_strain.validate();
}

std::vector<LiftWindow> LiftSegmenter::fromStrain(std::span<const double> strain, double sampleRateHz,
                                                  double startOffsetS) const
{
    require(!strain.empty(), "lift segmentation: the strain channel is empty");
    require(std::isfinite(sampleRateHz) && sampleRateHz > 0,
            "lift segmentation: strain sample rate must be > 0 Hz, got " + std::to_string(sampleRateHz));
    for (std::size_t i = 0; i < strain.size(); ++i) { // message only for the failing sample
        if (!std::isfinite(strain[i]))
            require(false,
                    "lift segmentation: strain sample " + std::to_string(i) + " is not a finite number");
    }

    // Work on "flexion" = strain (Rising) or -signal (Falling), so the rest is one code path.
    const double sign = m_strain.polarity == StrainSegmentationSettings::Polarity::Rising ? 1.0 : -1.0;
    const auto [lo, hi] = std::minmax_element(strain.begin(), strain.end());
    const double minFlex = std::min(sign * *lo, sign * *hi);
    const double maxFlex = std::max(sign * *lo, sign * *hi);
    const double range = maxFlex - minFlex;
    require(range > 0, "lift segmentation: the strain channel is flat (no range to set thresholds from)");
    const double upper = minFlex + m_strain.upperFraction * range;
    const double lower = minFlex + m_strain.lowerFraction * range;

    std::vector<LiftWindow> lifts;
    bool seenRest = false; // a sample at or under the lower threshold has been seen
    bool inLift = false;
    std::size_t liftBegin = 0;
    std::size_t lastRest = 0;
    for (std::size_t i = 0; i < strain.size(); ++i) {
        const double flex = sign * strain[i];
        if (!inLift) {
            if (flex <= lower) {
                seenRest = true;
                lastRest = i;
            } else if (flex > upper && seenRest) {
                inLift = true;
                liftBegin = lastRest + 1;
            }
        } else if (flex <= lower) {
            inLift = false;
            const SampleRange samples{liftBegin, i};
            if (double(samples.size()) / sampleRateHz >= m_strain.minDurationS)
                lifts.push_back(LiftWindow::fromSamples(samples, sampleRateHz, startOffsetS));
            lastRest = i;
        }
    }
    return lifts;
}

std::vector<LiftWindow> LiftSegmenter::fromEnvelope(std::span<const double> envelope, double sampleRateHz,
                                                    double startOffsetS) const
{
    std::vector<LiftWindow> lifts;
    for (const SampleRange &burst : m_onset.detect(envelope, sampleRateHz))
        lifts.push_back(LiftWindow::fromSamples(burst, sampleRateHz, startOffsetS));
    return lifts;
}

} // namespace sare::emg
