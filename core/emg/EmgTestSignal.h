#pragma once
// A deterministic, closed-form test signal: EMG-like noise (from a 64-bit
// linear congruential generator, so any language can reproduce it exactly),
// optionally modulated by lift-like bursts, plus sines and an offset.
// tests/data/emg/make_golden.py implements the same formula for the golden
// vectors; `sare bench emg` uses it for its synthetic recordings.
//
//   t = i / fs
//   x[i] = offset + sum_k A_k sin(2 pi f_k t + phi_k)
//          + noise * (floor + (1 - floor) sin^2(pi t / burstPeriod)) * (2 u_i - 1)
//   u_i = (s_i >> 11) * 2^-53,  s_i = s_{i-1} * 6364136223846793005 + 1442695040888963407 (mod 2^64), s_{-1}
//   = seed

#include <cstdint>
#include <vector>

namespace sare::emg {

struct Sine {
    double amplitude = 0.0;
    double frequencyHz = 0.0;
    double phaseRad = 0.0;
};

struct EmgTestSignalSpec {
    double sampleRateHz = 10000.0;
    std::uint64_t seed = 1;
    double offset = 0.0;
    double noiseAmplitude = 1.0;
    double burstPeriodS = 0.0; // 0: no burst modulation
    double burstFloor = 0.1;   // noise fraction between bursts
    std::vector<Sine> sines;
};

class EmgTestSignal {
public:
    // Surface-EMG-like test channel: noise bursting every 4 s (lifts), 50 Hz
    // mains hum and a slow baseline wander, in millivolts.
    static EmgTestSignalSpec liftingEmg(double sampleRateHz, std::uint64_t seed);
    static std::vector<double> generate(const EmgTestSignalSpec &spec, std::size_t sampleCount);
};

} // namespace sare::emg
