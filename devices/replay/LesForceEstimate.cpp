#include "devices/replay/LesForceEstimate.h"

#include "core/emg/ButterworthDesign.h"
#include "core/emg/ZeroPhaseFilter.h"
#include "core/model/Anthropometrics.h"
#include "core/model/LinkedSegmentModel.h"
#include "core/model/PassiveLumbarMoment.h"
#include "core/model/SpineCurvature.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace sare::replay {

namespace {

// Kinematics for inverse dynamics are low-passed at 6 Hz (Winter, Biomechanics and Motor Control
// of Human Movement, 4th ed. 2009, ch. 3: 4th-order zero-phase Butterworth at about 6 Hz for
// limb and trunk marker data), which keeps the lift (under 1 Hz) and drops sensor noise that
// the second derivative would amplify.
constexpr double kKinematicsCutoffHz = 6.0;

std::vector<double> lowPassed(const std::vector<double> &x, double rateHz)
{
    emg::ButterworthSpec spec;
    spec.order = 4;
    spec.band = emg::FilterBand::LowPass;
    spec.lowHz = kKinematicsCutoffHz;
    spec.sampleRateHz = rateHz;
    const emg::SosCascade sos = emg::ButterworthDesign::design(spec);
    if (x.size() <= emg::sosfiltfiltPadLength(sos))
        return x;
    return emg::sosFiltFilt(sos, x);
}

// Central differences (one-sided at the ends).
std::vector<double> derivative(const std::vector<double> &x, double dtS)
{
    std::vector<double> d(x.size(), 0.0);
    if (x.size() < 2)
        return d;
    for (std::size_t i = 1; i + 1 < x.size(); ++i)
        d[i] = (x[i + 1] - x[i - 1]) / (2.0 * dtS);
    d.front() = (x[1] - x[0]) / dtS;
    d.back() = (x[x.size() - 1] - x[x.size() - 2]) / dtS;
    return d;
}

} // namespace

LesForceEstimate::LesForceEstimate(const sim::SubjectModel &model, const WorkerBody &body,
                                   double sensorHeightMm, double sensorLengthMm)
    : m_model(model), m_body(body), m_sensorHeightMm(sensorHeightMm), m_sensorLengthMm(sensorLengthMm)
{
    if (!(body.bodyMassKg > 0) || !(body.heightM > 0) || body.handLoadKg < 0)
        throw std::invalid_argument(
            "LesForceEstimate: body mass and height must be positive, the load not negative");
    if (!(sensorHeightMm > 0) || !(sensorLengthMm > 0))
        throw std::invalid_argument("LesForceEstimate: the sensor's h and L must be positive");
}

std::vector<LiftLesForce> LesForceEstimate::perLift(const std::vector<FineSample> &fine,
                                                    const std::vector<ReplayLift> &lifts, bool assist) const
{
    std::vector<LiftLesForce> out(lifts.size());
    if (fine.size() < 3 || lifts.empty())
        return out;
    sim::VirtualSubjectConfig config;
    m_model.applyTo(config);
    // The MSAM lies over the sensor: its arm is this recording's h, not the model's default.
    config.body.assistMomentArmM = m_sensorHeightMm / 1000.0;
    const model::LinkedSegmentModel body(
        model::Anthropometrics(m_body.bodyMassKg, m_body.heightM).twoLinkBody(), config.body);
    const model::PassiveLumbarMoment passive(config.passive);
    model::SpineCurvatureParameters sp;
    sp.sensorHeightMm = m_sensorHeightMm;
    sp.sensorLengthMm = m_sensorLengthMm;
    const model::SpineCurvature spine(sp);

    const double dtS = (fine.back().timeS - fine.front().timeS) / double(fine.size() - 1);
    std::vector<double> lumbar(fine.size());
    for (std::size_t i = 0; i < fine.size(); ++i)
        lumbar[i] = spine.lumbarFlexionRad(std::max(0.0, fine[i].strainPct));
    lumbar = lowPassed(lumbar, 1.0 / dtS);
    const double trunkRad = m_model.trunkInclinationDeg * M_PI / 180.0;

    for (std::size_t l = 0; l < lifts.size(); ++l) {
        const ReplayLift &lift = lifts[l];
        const auto first =
            std::size_t(std::lower_bound(fine.begin(), fine.end(), lift.startS,
                                         [](const FineSample &f, double t) { return f.timeS < t; }) -
                        fine.begin());
        std::size_t last = first;
        double peakLumbar = 0.0;
        while (last < fine.size() && fine[last].timeS <= lift.endS)
            peakLumbar = std::max(peakLumbar, lumbar[last++]);
        if (last - first < 3 || !(peakLumbar > 0))
            continue;
        // The virtual subject's stoop: hip and lumbar move together, the hip reaching the rest
        // of the trunk's inclination at the lift's deepest lumbar flexion (LiftTrajectory).
        const double hipRatio = std::max(0.0, trunkRad - peakLumbar) / peakLumbar;
        std::vector<double> q2(lumbar.begin() + std::ptrdiff_t(first), lumbar.begin() + std::ptrdiff_t(last));
        const std::vector<double> qd2 = derivative(q2, dtS), qdd2 = derivative(qd2, dtS);
        LiftLesForce &r = out[l];
        for (std::size_t i = 0; i < q2.size(); ++i) {
            const Eigen::Vector2d q(hipRatio * q2[i], q2[i]);
            const Eigen::Vector2d qd(hipRatio * qd2[i], qd2[i]);
            const Eigen::Vector2d qdd(hipRatio * qdd2[i], qdd2[i]);
            const double passiveNm = passive.momentNm(q2[i] * 180.0 / M_PI);
            const double force = assist ? fine[first + i].msamForceN : 0.0;
            const Eigen::Vector2d without = body.inverseDynamics(q, qd, qdd, {m_body.handLoadKg, 0.0});
            const Eigen::Vector2d with = body.inverseDynamics(q, qd, qdd, {m_body.handLoadKg, force});
            const double lesWithout = body.lesForceN(without[1], 0.0, passiveNm);
            const double lesWith = body.lesForceN(with[1], force, passiveNm);
            r.peakN = std::max(r.peakN, lesWith);
            r.peakUnassistedN = std::max(r.peakUnassistedN, lesWithout);
            r.impulseNs += lesWith * dtS;
            r.impulseUnassistedNs += lesWithout * dtS;
        }
    }
    return out;
}

} // namespace sare::replay
