#pragma once
// Synthetic scenario runs whose EMG spectrum falls lift by lift at a known rate: lift k is a sum of
// 24 unit-amplitude sines at random phases spread evenly over f_k ± 40 Hz, with f_k = f_1 + slope
// (k - 1), on noise 100 times weaker; its MDF is then close to f_k, so a run's MDF slope is close
// to `slope` Hz per lift. The assisted runs' amplitude is 0.7 x the unassisted (E = 30 %).

#include "core/report/TrialResultBuilder.h"

#include <cmath>
#include <numbers>
#include <random>

namespace sare::report::test {

inline ScenarioRunInput fatigueRun(trial::TrialScenario scenario, std::uint64_t seed, double firstHz,
                                   double slopeHzPerLift, int lifts, double gain)
{
    constexpr double rate = 2000.0;
    ScenarioRunInput r;
    r.scenario = scenario;
    r.recording = trial::scenarioName(scenario);
    r.channel = QStringLiteral("LES");
    r.emgRateHz = rate;
    r.emg.assign(std::size_t((4.0 * lifts + 1.0) * rate), 0.0);
    std::mt19937_64 rng(seed);
    std::normal_distribution<double> noise(0.0, 0.01 * gain);
    std::uniform_real_distribution<double> phase(0.0, 2.0 * std::numbers::pi);
    for (double &v : r.emg)
        v = noise(rng);
    for (int k = 0; k < lifts; ++k) {
        const double start = 4.0 * k + 0.5;
        const double centre = firstHz + slopeHzPerLift * k;
        for (int c = 0; c < 24; ++c) {
            const double f = centre - 40.0 + 80.0 * c / 23.0;
            const double ph = phase(rng);
            for (std::size_t i = std::size_t(start * rate); i < std::size_t((start + 3.0) * rate); ++i)
                r.emg[i] += gain * std::sin(2.0 * std::numbers::pi * f * double(i) / rate + ph);
        }
        r.lifts.push_back({k + 1, {start, start + 3.0}, true, {}});
    }
    return r;
}

// Unassisted runs fall `unassistedSlope` Hz per lift, assisted ones `assistedSlope`.
inline SubjectInput fatigueSubject(const QString &code, std::uint64_t seed, double assistedSlope,
                                   double unassistedSlope, int lifts = 8)
{
    using trial::TrialScenario;
    SubjectInput s;
    s.subject = code;
    s.subjectNumber = int(seed);
    s.runs = {fatigueRun(TrialScenario::UnloadedUnassisted, seed, 150.0, unassistedSlope, lifts, 1.0),
              fatigueRun(TrialScenario::UnloadedAssisted, seed + 1, 150.0, assistedSlope, lifts, 0.7),
              fatigueRun(TrialScenario::LoadedUnassisted, seed + 2, 140.0, 1.5 * unassistedSlope, lifts, 1.6),
              fatigueRun(TrialScenario::LoadedAssisted, seed + 3, 140.0, 1.5 * assistedSlope, lifts, 1.12)};
    return s;
}

} // namespace sare::report::test
