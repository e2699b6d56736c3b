#pragma once
// The upright baseline: the worker stands still for durationS while the SKS
// pressure is sampled; its mean is the subject's baseline (the controller's
// "upright" pressure, ControllerParameters' SubjectContext) and its SD the
// sensor's noise the thresholds must clear. Refused, saying by how much, when
// the worker moved.

#include "core/fitting/FittingSample.h"

#include <QCoreApplication>
#include <QString>
#include <optional>

namespace sare::fitting {

struct BaselineLimits {
    double durationS = 5.0;
    // Still: the simulated and real SKS read about 0.5 kPa SD at rest; 1.5 kPa (≈ 0.3 % strain at the
    // paper's 4.5 kPa/%) is three times that, well below a sway or the start of a bend.
    double maxSdKpa = 1.5;
    double maxGapS = 0.25; // a longer gap means samples were lost
    int minSamples = 50;
};

struct BaselineResult {
    bool accepted = false;
    QString refusal; // why not, when !accepted
    double meanKpa = 0.0;
    double sdKpa = 0.0;
    double minKpa = 0.0;
    double maxKpa = 0.0;
    int sampleCount = 0;
    double durationS = 0.0;
};

class BaselineCapture {
    Q_DECLARE_TR_FUNCTIONS(BaselineCapture)
public:
    explicit BaselineCapture(const BaselineLimits &limits = {});

    void restart();
    // Feeds one sample; returns true when the capture has just completed (result() is set).
    bool add(const FittingSample &sample);
    bool running() const { return m_started && !m_result; }
    bool complete() const { return m_result.has_value(); }
    const std::optional<BaselineResult> &result() const { return m_result; }
    // The samples so far judged as a complete capture would be (a caller whose own clock ends the
    // capture, as the trial's baseline phase does, before the last sample reached durationS).
    BaselineResult resultSoFar() const { return evaluate(); }
    double elapsedS() const;
    double progress() const; // 0 .. 1
    double remainingS() const;
    const BaselineLimits &limits() const { return m_limits; }

private:
    BaselineResult evaluate() const;

    BaselineLimits m_limits;
    bool m_started = false;
    double m_startS = 0.0;
    double m_lastS = 0.0;
    double m_largestGapS = 0.0;
    // Welford's running mean and variance.
    int m_count = 0;
    double m_mean = 0.0;
    double m_m2 = 0.0;
    double m_min = 0.0;
    double m_max = 0.0;
    std::optional<BaselineResult> m_result;
};

} // namespace sare::fitting
