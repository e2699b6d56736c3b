#pragma once
// The EMG pipeline of DESIGN §8, written plainly from the reference pieces
// (sosFiltFilt, std::abs, trapezoid, max): band-pass zero-phase -> full-wave
// rectification -> envelope low-pass zero-phase; moving RMS, iEMG, peak.
// FastEmgPipeline computes the same numbers faster and is checked against this.

#include "core/emg/EmgChannelResult.h"
#include "core/emg/EmgPipelineSettings.h"

#include <span>

namespace sare::emg {

class EmgPipeline {
public:
    // Throws std::invalid_argument if a setting cannot work at this sample rate.
    EmgPipeline(const EmgPipelineSettings &settings, double sampleRateHz);

    // Throws std::invalid_argument when `raw` is not longer than minimumSamples() - 1.
    EmgChannelResult process(std::span<const double> raw) const;

    std::size_t minimumSamples() const; // shortest input the zero-phase filters accept
    const SosCascade &bandPass() const { return m_bandPass; }
    const SosCascade &envelopeLowPass() const { return m_envelope; }
    const EmgPipelineSettings &settings() const { return m_settings; }
    double sampleRateHz() const { return m_sampleRateHz; }

private:
    EmgPipelineSettings m_settings;
    double m_sampleRateHz;
    SosCascade m_bandPass;
    SosCascade m_envelope;
};

} // namespace sare::emg
