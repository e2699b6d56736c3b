#pragma once
// Every setting of the EMG processing pipeline (DESIGN §8), with the defaults
// of the paper's analysis: band-pass 50-400 Hz order 4 zero-phase, full-wave
// rectification, low-pass 10 Hz order 4 zero-phase (linear envelope), moving
// RMS, iEMG and peak. A report prints them with describe()/toJson().

#include "core/emg/SecondOrderSections.h"

#include <QJsonObject>
#include <QString>

namespace sare::emg {

enum class Rectification { FullWave };

struct EmgPipelineSettings {
    double bandPassLowHz = 50.0;
    double bandPassHighHz = 400.0;
    int bandPassOrder = 4;
    double envelopeLowPassHz = 10.0;
    int envelopeOrder = 4;
    bool notchEnabled = false;
    double notchHz = 50.0;
    double notchQ = 30.0;
    double movingRmsWindowMs = 100.0; // centred window; 0 switches the moving RMS off
    Rectification rectification = Rectification::FullWave;

    // Throws std::invalid_argument naming the setting that cannot work at this rate.
    void validate(double sampleRateHz) const;

    // Band-pass sections, followed by the notch section when enabled (one
    // zero-phase pass filters with both, as sosfiltfilt(vstack([bp, notch]))).
    SosCascade bandPassCascade(double sampleRateHz) const;
    SosCascade envelopeCascade(double sampleRateHz) const;
    std::size_t movingRmsWindowSamples(double sampleRateHz) const; // odd, >= 1; 0 when off

    QString describe() const; // one paragraph for a report's methods section
    QJsonObject toJson() const;
};

} // namespace sare::emg
