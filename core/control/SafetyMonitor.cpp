#include "core/control/SafetyMonitor.h"

#include <bit>
#include <cmath>

namespace sare::control {

namespace {

TimeUs msToUs(double ms)
{
    return TimeUs(std::llround(ms * 1000.0));
}

} // namespace

SafetyMonitor::SafetyMonitor(const ControllerSettings &settings)
{
    setSettings(settings);
}

void SafetyMonitor::setSettings(const ControllerSettings &settings)
{
    m_settings = settings;
    m_sensorTimeoutUs = msToUs(settings.sensorTimeoutMs);
    m_frozenTimeoutUs = msToUs(settings.frozenSensorTimeoutMs);
    m_statusTimeoutUs = msToUs(settings.statusTimeoutMs);
    m_trackingTimeUs = msToUs(settings.trackingErrorTimeMs);
    m_linkWindowUs = msToUs(settings.linkErrorWindowMs);
    m_estopReleaseUs = msToUs(settings.estopReleaseMs);
}

void SafetyMonitor::raise(FaultCode code, TimeUs now, double value, double limit)
{
    const FaultMask bit = faultBit(code);
    if (m_latched & bit)
        return;
    const FaultRecord record{code, now, value, limit};
    if (m_latched == 0)
        m_first = record;
    m_last = record;
    m_latched |= bit;
}

bool SafetyMonitor::sampleOutOfRange(const SksSample &sample) const
{
    const double p = sample.pressureKpa;
    // Written so that NaN counts as out of range.
    return !(p >= m_settings.sensorValidMinKpa && p <= m_settings.sensorValidMaxKpa);
}

bool SafetyMonitor::statusReportsFault(const ActuatorStatus &status) const
{
    return status.faultBits != FaultNone || status.state == ActuatorState::Fault;
}

void SafetyMonitor::onSample(const SksSample &sample, TimeUs now)
{
    // A real sensor's noise toggles the low bits from sample to sample, so a value that repeats
    // bit for bit over frozen_sensor_timeout_ms means a stuck node or a replayed frame.
    const auto bits = std::bit_cast<std::uint64_t>(sample.pressureKpa);
    if (!m_sampleSeen || bits != m_frozenBits) {
        m_frozenBits = bits;
        m_frozenSinceUs = now;
    }
    m_sampleSeen = true;
    m_lastSample = sample;
    m_lastSampleUs = now;
    m_sampleExcused = false;

    if (sampleOutOfRange(sample)) {
        const bool low = sample.pressureKpa < m_settings.sensorValidMinKpa;
        raise(FaultCode::SensorOutOfRange, now, sample.pressureKpa,
              low ? m_settings.sensorValidMinKpa : m_settings.sensorValidMaxKpa);
    }
    if (sample.sensorStatus != 0)
        raise(FaultCode::SensorNodeFault, now, sample.sensorStatus, 0.0);
    if (now - m_frozenSinceUs > m_frozenTimeoutUs)
        raise(FaultCode::SensorFrozen, now, double(now - m_frozenSinceUs) / 1000.0,
              m_settings.frozenSensorTimeoutMs);
}

void SafetyMonitor::onActuatorStatus(const ActuatorStatus &status)
{
    const TimeUs now = status.receivedUs;
    m_statusSeen = true;
    m_lastStatus = status;
    m_statusExcused = false;

    if (statusReportsFault(status))
        raise(FaultCode::ActuatorFault, now, status.faultBits, 0.0);
    if (!(status.linePressureMpa <= m_settings.linePressureLimitMpa))
        raise(FaultCode::OverPressure, now, status.linePressureMpa, m_settings.linePressureLimitMpa);
    if (!(std::abs(status.thrustN) <= m_settings.thrustLimitN))
        raise(FaultCode::OverThrust, now, status.thrustN, m_settings.thrustLimitN);

    // Judged against what the node had been told by the time it sent this status.
    if (const std::optional<double> referenceMm = m_reference.strokeAt(now, status.positionMm)) {
        m_trackingErrorMm = std::abs(*referenceMm - status.positionMm);
        const bool over = !(m_trackingErrorMm <= m_settings.trackingErrorLimitMm);
        if (over && !m_trackingOver)
            m_trackingSinceUs = now;
        m_trackingOver = over;
    }
    check(now);
}

void SafetyMonitor::onCommand(const ActuatorCommand &command, TimeUs now)
{
    // Tracking is judged against Position commands only: Hold and Home let the node move by itself.
    if (command.mode != ActuatorMode::Position)
        m_trackingOver = false;
    m_reference.issued(command, now);
}

void SafetyMonitor::onCommandSent(TimeUs busUs)
{
    m_reference.sent(busUs);
}

void SafetyMonitor::onFrameRejected(FrameRejectReason, TimeUs now)
{
    m_rejectTimes[m_rejectNext] = now;
    m_rejectNext = (m_rejectNext + 1) % kRejectCapacity;
    if (m_rejectCount < kRejectCapacity)
        ++m_rejectCount;
    const int inWindow = rejectedFramesInWindow(now);
    if (inWindow >= m_settings.linkErrorThreshold)
        raise(FaultCode::LinkErrors, now, inWindow, m_settings.linkErrorThreshold);
}

int SafetyMonitor::rejectedFramesInWindow(TimeUs now) const
{
    int count = 0;
    for (int i = 0; i < m_rejectCount; ++i) {
        const TimeUs t = m_rejectTimes[(m_rejectNext - 1 - i + kRejectCapacity) % kRejectCapacity];
        if (now - t > m_linkWindowUs)
            break; // newest first: the rest are older still
        ++count;
    }
    return count;
}

void SafetyMonitor::estop(EStopSource source, TimeUs now)
{
    m_estopSources |= std::uint8_t(1u << static_cast<unsigned>(source));
    m_estopLastUs[static_cast<std::size_t>(source)] = now;
    raise(FaultCode::EStop, now, static_cast<double>(source), 0.0);
}

bool SafetyMonitor::estopActive(TimeUs now) const
{
    for (int i = 0; i < kEStopSourceCount; ++i) {
        if (!(m_estopSources & (1u << unsigned(i))))
            continue;
        if (EStopSource(i) == EStopSource::Operator ||
            now - m_estopLastUs[std::size_t(i)] <= m_estopReleaseUs)
            return true;
    }
    return false;
}

void SafetyMonitor::clearEStop(EStopSource source, TimeUs)
{
    m_estopSources &= std::uint8_t(~(1u << static_cast<unsigned>(source)));
}

void SafetyMonitor::excuseHostStall(TimeUs now)
{
    if (m_sampleSeen && !m_sampleExcused && m_lastSampleUs < now) {
        m_lastSampleUs = now;
        m_sampleExcused = true;
    }
    if (m_statusSeen && !m_statusExcused && m_lastStatus.receivedUs < now) {
        m_lastStatus.receivedUs = now;
        m_statusExcused = true;
    }
}

bool SafetyMonitor::sensorSilent(TimeUs now) const
{
    return m_sampleSeen && now - m_lastSampleUs > m_sensorTimeoutUs;
}

bool SafetyMonitor::statusLost(TimeUs now) const
{
    return m_statusSeen && now - m_lastStatus.receivedUs > m_statusTimeoutUs;
}

bool SafetyMonitor::trackingExceeded(TimeUs now) const
{
    return m_trackingOver && now - m_trackingSinceUs >= m_trackingTimeUs;
}

void SafetyMonitor::check(TimeUs now)
{
    if (sensorSilent(now))
        raise(FaultCode::SensorSilence, now, double(now - m_lastSampleUs) / 1000.0,
              m_settings.sensorTimeoutMs);
    if (statusLost(now))
        raise(FaultCode::ActuatorStatusLost, now, double(now - m_lastStatus.receivedUs) / 1000.0,
              m_settings.statusTimeoutMs);
    if (trackingExceeded(now))
        raise(FaultCode::TrackingError, now, m_trackingErrorMm, m_settings.trackingErrorLimitMm);
}

FaultMask SafetyMonitor::presentConditions(TimeUs now) const
{
    FaultMask present = 0;
    if (sensorSilent(now))
        present |= faultBit(FaultCode::SensorSilence);
    if (m_sampleSeen) {
        if (m_lastSampleUs - m_frozenSinceUs > m_frozenTimeoutUs)
            present |= faultBit(FaultCode::SensorFrozen);
        if (sampleOutOfRange(m_lastSample))
            present |= faultBit(FaultCode::SensorOutOfRange);
        if (m_lastSample.sensorStatus != 0)
            present |= faultBit(FaultCode::SensorNodeFault);
    }
    if (rejectedFramesInWindow(now) >= m_settings.linkErrorThreshold)
        present |= faultBit(FaultCode::LinkErrors);
    if (m_statusSeen) {
        if (statusReportsFault(m_lastStatus))
            present |= faultBit(FaultCode::ActuatorFault);
        if (!(m_lastStatus.linePressureMpa <= m_settings.linePressureLimitMpa))
            present |= faultBit(FaultCode::OverPressure);
        if (!(std::abs(m_lastStatus.thrustN) <= m_settings.thrustLimitN))
            present |= faultBit(FaultCode::OverThrust);
    }
    if (statusLost(now))
        present |= faultBit(FaultCode::ActuatorStatusLost);
    if (trackingExceeded(now))
        present |= faultBit(FaultCode::TrackingError);
    if (estopActive(now))
        present |= faultBit(FaultCode::EStop);
    return present;
}

FaultMask SafetyMonitor::acknowledge(TimeUs now)
{
    const FaultMask persisting = m_latched & presentConditions(now);
    if (persisting != 0)
        return persisting;
    m_latched = 0;
    m_estopSources = 0; // every stop has been released (or has aged out)
    m_first = {};
    m_last = {};
    m_trackingOver = false;
    return 0;
}

} // namespace sare::control
