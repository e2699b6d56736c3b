#pragma once
// Synthetic surface EMG of the lumbar erector spinae at 10 kHz (DESIGN §7):
// Gaussian white noise shaped to the surface-EMG band, its amplitude modulated
// by muscle activation, plus an additive noise floor and optional mains hum and
// ECG (QRS-like pulses). Deterministic from a seed. Output in volts. The EMG
// goes to the recorder (it is a separate acquisition, as the paper's PowerLab),
// never onto the CAN bus.
//
// With muscleFatigue on, the activation history drives a MuscleFatigueModel
// (docs/architecture.md, "Muscle fatigue in the synthetic EMG"): its conduction
// velocity ratio S = CV/CV0 compresses the spectrum, the shaping filters' corner
// frequencies moving to S times their fresh values, and (fatigueScalesAmplitude)
// raises the activation-driven RMS by S^-1/2, as the scaling model
// P_S(f) = S^-2 P(f / S) implies (Lindstrom & Magnusson 1977, Proc IEEE 65:653-662).
// Off, the samples are bit-identical to the generator without the model.

#include "devices/sim/MuscleFatigueModel.h"
#include "devices/sim/SimRandom.h"

#include <cstdint>
#include <optional>
#include <span>
#include <vector>

namespace sare::sim {

struct SyntheticEmgConfig {
    double sampleRateHz = 10000.0;
    double bandLowHz = 20.0; // surface EMG band shaping
    double bandHighHz = 450.0;
    double fullActivationRmsV = 0.4e-3; // RMS at activation 1 (typical 0.05-1 mV)
    double noiseFloorRmsV = 4e-6;       // electrode/amplifier noise, independent of activation
    double mainsAmplitudeV = 0.0;       // 0 = off; e.g. 10e-6
    double mainsFrequencyHz = 50.0;
    double ecgAmplitudeV = 0.0; // R-peak amplitude; 0 = off; e.g. 40e-6
    double heartRateHz = 1.2;
    std::uint64_t seed = 1;
    bool muscleFatigue = false; // off: the fixed spectrum (the simulated suit turns it on: ClosedLoopOptions)
    bool fatigueScalesAmplitude = true;
    MuscleFatigueParameters fatigue;
};

class SyntheticEmg {
public:
    explicit SyntheticEmg(const SyntheticEmgConfig &config = {});

    // Fills `out` with consecutive samples; activation (0..1, clamped) ramps
    // linearly from activationFrom to activationTo across the block.
    void generate(double activationFrom, double activationTo, std::span<double> out);

    const SyntheticEmgConfig &config() const { return m_config; }
    std::int64_t samplesGenerated() const { return m_sampleIndex; }
    // Expected RMS of the activation-driven part alone (what an envelope follows), fresh.
    double expectedRmsV(double activation) const;
    // CV/CV0 the spectrum is scaled by now (1 without fatigue), quantised as applied.
    double spectralScale() const { return m_appliedScale; }
    const MuscleFatigueModel *fatigueModel() const { return m_fatigue ? &*m_fatigue : nullptr; }

private:
    struct Biquad {
        double b0 = 1, b1 = 0, b2 = 0, a1 = 0, a2 = 0;
        double z1 = 0, z2 = 0;
        double process(double x)
        {
            // Transposed direct form II.
            const double y = b0 * x + z1;
            z1 = b1 * x - a1 * y + z2;
            z2 = b2 * x - a2 * y;
            return y;
        }
    };
    static Biquad lowPass(double cutoffHz, double fs);
    static Biquad highPass(double cutoffHz, double fs);
    void design(double scale);
    double measuredUnitGain(double scale) const;
    double tabulatedUnitGain(double scale) const;
    void followFatigue(double activation);
    double shapedNoise();
    double ecgAt(double timeS);
    double qrsShape(double dtS) const;

    SyntheticEmgConfig m_config;
    SimRandom m_random;
    SimRandom m_floorRandom;
    SimRandom m_beatRandom;
    Biquad m_stages[3];
    double m_unitGain = 1.0; // scales shaped noise to unit RMS
    std::optional<MuscleFatigueModel> m_fatigue;
    double m_appliedScale = 1.0;
    double m_fatigueGain = 1.0;      // S^-1/2 or 1
    std::vector<double> m_gainTable; // with fatigue: unit gains over the reachable scales
    std::int64_t m_sampleIndex = 0;
    double m_previousBeatS = -1.0;
    double m_nextBeatS = 0.3;
};

} // namespace sare::sim
