#include "devices/sim/ClosedLoopRecorder.h"

#include "core/storage/EdfChannelSpec.h"

#include <algorithm>
#include <cmath>

namespace sare::sim {

using control::TimeUs;

namespace {
constexpr TimeUs kFastPeriodUs = 2000; // 500 Hz channels
constexpr TimeUs kSlowPeriodUs = 5000; // 200 Hz channels
constexpr TimeUs kHostLagUs = 20000;   // host data this old is complete in either mode
constexpr int kEmgChannel = 8;
constexpr int kRmsWindowSamples = 500; // 50 ms at 10 kHz
} // namespace

ClosedLoopRecorder::ClosedLoopRecorder(HostSignalQueue &queue, double emgRateHz)
    : m_queue(queue), m_emgRateHz(emgRateHz)
{
    m_heldSks.pressureKpa = 300.0;
}

ClosedLoopRecorder::~ClosedLoopRecorder() = default;

bool ClosedLoopRecorder::open(const QString &path, const QString &subjectCode, const QString &scenario)
{
    m_recorder = std::make_unique<storage::EdfRecorder>();
    storage::EdfRecordingInfo info;
    info.subjectCode = subjectCode;
    info.recordingNote = QStringLiteral("simulated %1").arg(scenario);
    info.adminCode = QStringLiteral("sare simulate");
    if (!m_recorder->open(path, storage::suitRecordingChannels(1), info)) {
        m_error = m_recorder->errorString();
        m_recorder.reset();
        return false;
    }
    m_path = path;
    annotate(0, 0, QStringLiteral("scenario start %1").arg(scenario));
    return true;
}

void ClosedLoopRecorder::annotate(TimeUs timeUs, double durationS, const QString &text)
{
    const TimeUs fromStartUs = std::max<TimeUs>(0, timeUs - std::max<TimeUs>(0, m_originUs));
    if (m_recorder && !m_failed && !m_recorder->annotate(double(fromStartUs) * 1e-6, durationS, text)) {
        m_failed = true;
        m_error = m_recorder->errorString();
    }
}

void ClosedLoopRecorder::addTransitions(const std::vector<control::StateTransition> &transitions)
{
    using control::ControllerState;
    for (const control::StateTransition &t : transitions) {
        if (t.to == ControllerState::Armed && t.from == ControllerState::Disarmed)
            annotate(t.timeUs, 0, QStringLiteral("assist on"));
        if (t.to == ControllerState::Fault || t.to == ControllerState::EStop)
            annotate(t.timeUs, 0, QStringLiteral("fault %1").arg(QLatin1String(control::toString(t.fault))));
        const bool wasAssisting = t.from == ControllerState::Armed || t.from == ControllerState::Following ||
                                  t.from == ControllerState::Assisting;
        const bool assisting = t.to == ControllerState::Armed || t.to == ControllerState::Following ||
                               t.to == ControllerState::Assisting;
        if (wasAssisting && !assisting)
            annotate(t.timeUs, 0, QStringLiteral("assist off"));
    }
}

void ClosedLoopRecorder::pumpHost(TimeUs upToUs)
{
    m_queue.drain(m_sks, m_status);
    appendGrid(upToUs);
    // Drop what has been consumed so memory stays bounded over long runs.
    if (m_sksRead > 4096) {
        m_sks.erase(m_sks.begin(), m_sks.begin() + std::ptrdiff_t(m_sksRead));
        m_sksRead = 0;
    }
    if (m_statusRead > 4096) {
        m_status.erase(m_status.begin(), m_status.begin() + std::ptrdiff_t(m_statusRead));
        m_statusRead = 0;
    }
}

void ClosedLoopRecorder::appendGrid(TimeUs upToUs)
{
    for (auto &b : m_fastBlock)
        b.clear();
    for (auto &b : m_slowBlock)
        b.clear();
    if (m_originUs < 0)
        return;
    for (; m_originUs + m_fastIndex * kFastPeriodUs <= upToUs; ++m_fastIndex) {
        const TimeUs g = m_originUs + m_fastIndex * kFastPeriodUs;
        while (m_sksRead < m_sks.size() && m_sks[m_sksRead].timeUs <= g)
            m_heldSks = m_sks[m_sksRead++];
        m_fastBlock[0].push_back(m_heldSks.pressureKpa);
        m_fastBlock[1].push_back(m_heldSks.strainPct);
        m_fastBlock[2].push_back(m_heldSks.curvaturePerM);
        m_fastBlock[3].push_back(m_heldSks.lumbarFlexionDeg);
        m_fastBlock[4].push_back(double(m_heldSks.controllerState));
    }
    for (; m_originUs + m_slowIndex * kSlowPeriodUs <= upToUs; ++m_slowIndex) {
        const TimeUs g = m_originUs + m_slowIndex * kSlowPeriodUs;
        while (m_statusRead < m_status.size() && m_status[m_statusRead].timeUs <= g)
            m_heldStatus = m_status[m_statusRead++];
        m_slowBlock[0].push_back(m_heldStatus.positionMm);
        m_slowBlock[1].push_back(m_heldStatus.thrustN);
        m_slowBlock[2].push_back(m_heldStatus.linePressureMpa);
    }
    if (!m_recorder || m_failed)
        return;
    for (int c = 0; c < 5; ++c)
        if (!m_fastBlock[c].empty() && !m_recorder->append(c, m_fastBlock[c].data(), m_fastBlock[c].size()))
            m_failed = true;
    for (int c = 0; c < 3; ++c)
        if (!m_slowBlock[c].empty() &&
            !m_recorder->append(5 + c, m_slowBlock[c].data(), m_slowBlock[c].size()))
            m_failed = true;
    if (m_failed)
        m_error = m_recorder->errorString();
}

void ClosedLoopRecorder::onStep(const SuitStep &step)
{
    const SubjectSample &s = *step.subject;
    if (m_originUs < 0)
        m_originUs = step.timeUs;
    ++m_steps;
    m_activationSum += s.activation;
    m_lesSum += s.lesForceN;
    m_assistSum += s.assistForceN;
    m_peakActivation = std::max(m_peakActivation, s.activation);
    m_peakAssist = std::max(m_peakAssist, s.assistForceN);

    const double dt = 1.0 / m_emgRateHz;
    m_emgMv.resize(step.emgV.size());
    for (std::size_t i = 0; i < step.emgV.size(); ++i) {
        const double v = step.emgV[i];
        m_iemg += std::abs(v) * dt;
        m_windowSquares += v * v;
        if (++m_windowCount == kRmsWindowSamples) {
            m_peakRms = std::max(m_peakRms, std::sqrt(m_windowSquares / kRmsWindowSamples));
            m_windowSquares = 0;
            m_windowCount = 0;
        }
        m_emgMv[i] = v * 1000.0;
    }
    if (m_recorder && !m_failed && !m_recorder->append(kEmgChannel, m_emgMv.data(), m_emgMv.size())) {
        m_failed = true;
        m_error = m_recorder->errorString();
    }

    const bool held = step.actuatorHoldingBySelf || step.actuatorMode == control::ActuatorMode::Hold;
    for (std::size_t i = 0; i < m_injected.size(); ++i) {
        if (step.timeUs < m_injected[i].second)
            continue;
        if (!held)
            m_heldSinceUs[i] = -1;
        else if (m_heldSinceUs[i] < 0)
            m_heldSinceUs[i] = step.timeUs;
    }
    if (step.timeUs - m_lastPumpUs >= kFastPeriodUs) {
        m_lastPumpUs = step.timeUs;
        pumpHost(step.timeUs - kHostLagUs);
    }
}

void ClosedLoopRecorder::onFaultInjected(const ScheduledFault &fault, TimeUs timeUs)
{
    m_injected.emplace_back(fault, timeUs);
    m_heldSinceUs.push_back(-1);
    annotate(timeUs, 0, QStringLiteral("inject %1").arg(QLatin1String(toString(fault.kind))));
}

void ClosedLoopRecorder::onLiftStarted(int index, TimeUs timeUs)
{
    if (std::size_t(index) >= m_liftStartUs.size())
        m_liftStartUs.resize(std::size_t(index) + 1, timeUs);
    m_liftStartUs[std::size_t(index)] = timeUs;
}

void ClosedLoopRecorder::onLiftEnded(int index, TimeUs timeUs)
{
    ++m_liftsEnded;
    const TimeUs start =
        std::size_t(index) < m_liftStartUs.size() ? m_liftStartUs[std::size_t(index)] : timeUs;
    annotate(start, double(timeUs - start) * 1e-6, QStringLiteral("lift %1").arg(index + 1));
}

control::TimeUs ClosedLoopRecorder::actuatorHeldSinceUs(std::size_t injection) const
{
    return injection < m_heldSinceUs.size() ? m_heldSinceUs[injection] : -1;
}

bool ClosedLoopRecorder::finish(TimeUs endUs)
{
    pumpHost(endUs);
    if (!m_recorder)
        return true;
    annotate(endUs, 0, QStringLiteral("scenario end"));
    const bool closed = m_recorder->close();
    if (!closed && m_error.isEmpty())
        m_error = m_recorder->errorString();
    return closed && !m_failed;
}

EmgSummary ClosedLoopRecorder::emgSummary() const
{
    EmgSummary e;
    e.iemgVs = m_iemg;
    e.peakRmsV = m_peakRms;
    const double n = m_steps > 0 ? double(m_steps) : 1.0;
    e.meanActivation = m_activationSum / n;
    e.peakActivation = m_peakActivation;
    e.meanLesForceN = m_lesSum / n;
    e.meanAssistForceN = m_assistSum / n;
    e.peakAssistForceN = m_peakAssist;
    return e;
}

} // namespace sare::sim
