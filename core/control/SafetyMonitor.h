#pragma once
// Watches every sensor sample, actuator status, rejected frame and clock tick
// and raises the faults of DESIGN §6. Faults latch: acknowledge() clears them
// only once every latched condition has gone. Fixed-size state only, so the
// checks run on the CAN thread without allocating.
//
// Detection delay of each fault (the controller then commands Hold on the same
// call, so the safe state follows within one control period of detection):
//   sensor silence      sensor_timeout_ms after the last sample (checked by check())
//   frozen sensor       frozen_sensor_timeout_ms of bit-identical samples
//   out of range/node   immediate, on the sample
//   link errors         immediate, on the link_error_threshold-th reject in the window
//   actuator fault bits, over-pressure, over-thrust: immediate, on the status
//   tracking error      tracking_error_time_ms of |reference - position| > limit, the
//                       reference following the commands as they reached the bus
//                       (CommandReference)
//   status lost         status_timeout_ms after the last status
//   e-stop              immediate; a node's stop counts as pressed while its frames
//                       repeat (estop_release_ms), the operator's until clearEStop()
// Silence and status-lost supervision start with the first sample/status:
// before that the controller refuses to arm.

#include "core/control/CommandReference.h"
#include "core/control/ControllerSettings.h"
#include "core/control/FaultCode.h"
#include "core/control/SuitSignals.h"

#include <array>
#include <cstdint>

namespace sare::control {

class SafetyMonitor {
public:
    explicit SafetyMonitor(const ControllerSettings &settings = {});

    void setSettings(const ControllerSettings &settings);

    void onSample(const SksSample &sample, TimeUs now);
    void onActuatorStatus(const ActuatorStatus &status); // time = status.receivedUs
    void onFrameRejected(FrameRejectReason reason, TimeUs now);
    void onCommand(const ActuatorCommand &command, TimeUs now); // what the controller sent
    // That newest command went out on the bus at `busUs` (the time source's now when it was
    // written; later than `now` above when the host is working through a backlog).
    void onCommandSent(TimeUs busUs);
    void estop(EStopSource source, TimeUs now);
    void clearEStop(EStopSource source, TimeUs now);
    void check(TimeUs now); // timeouts, when no input arrives
    // The host itself was not scheduled until now: a gap in what it received says nothing about
    // the nodes, so silence and status timeouts restart from now (a node that really went
    // silent is then caught one timeout later). Once per frame received: a second stall with no
    // frame in between excuses nothing, since the host ran a whole timeout between the two and
    // read every frame its device held (a host that keeps stalling would otherwise never see a
    // silent sensor). See docs/architecture.md, "Time".
    void excuseHostStall(TimeUs now);

    bool faulted() const { return m_latched != 0; }
    FaultMask latched() const { return m_latched; }
    const FaultRecord &firstFault() const { return m_first; }
    const FaultRecord &lastFault() const { return m_last; }
    // An E-stop is pressed: the operator's until clearEStop(), a node's while its frames repeat.
    bool estopActive(TimeUs now) const;

    // Conditions present now, whether latched or not.
    FaultMask presentConditions(TimeUs now) const;
    // Clears the latch if none of the latched conditions is still present; returns the
    // latched conditions that persist (0 = cleared).
    FaultMask acknowledge(TimeUs now);

    bool hasSample() const { return m_sampleSeen; }
    bool hasStatus() const { return m_statusSeen; }
    const SksSample &lastSample() const { return m_lastSample; }
    const ActuatorStatus &lastStatus() const { return m_lastStatus; }
    TimeUs lastSampleUs() const { return m_lastSampleUs; }
    int rejectedFramesInWindow(TimeUs now) const;
    // Last evaluated |reference - actual| stroke, and since when it has been above the limit.
    double trackingErrorMm() const { return m_trackingErrorMm; }
    bool trackingOverLimit() const { return m_trackingOver; }
    TimeUs trackingOverSinceUs() const { return m_trackingSinceUs; }

private:
    void raise(FaultCode code, TimeUs now, double value, double limit);
    bool sensorSilent(TimeUs now) const;
    bool statusLost(TimeUs now) const;
    bool sampleOutOfRange(const SksSample &sample) const;
    bool trackingExceeded(TimeUs now) const;
    bool statusReportsFault(const ActuatorStatus &status) const;

    ControllerSettings m_settings;
    TimeUs m_sensorTimeoutUs = 0;
    TimeUs m_frozenTimeoutUs = 0;
    TimeUs m_statusTimeoutUs = 0;
    TimeUs m_trackingTimeUs = 0;
    TimeUs m_linkWindowUs = 0;

    FaultMask m_latched = 0;
    FaultRecord m_first;
    FaultRecord m_last;

    bool m_sampleSeen = false;
    SksSample m_lastSample;
    TimeUs m_lastSampleUs = 0;
    bool m_sampleExcused = false; // a stall has restarted the silence timeout since the last sample
    std::uint64_t m_frozenBits = 0;
    TimeUs m_frozenSinceUs = 0;

    bool m_statusSeen = false;
    ActuatorStatus m_lastStatus;
    bool m_statusExcused = false;

    CommandReference m_reference;
    bool m_trackingOver = false; // last evaluated |error| above limit
    TimeUs m_trackingSinceUs = 0;
    double m_trackingErrorMm = 0.0;

    // Times of the most recent rejected frames (a ring as long as the largest threshold).
    static constexpr int kRejectCapacity = 128;
    std::array<TimeUs, kRejectCapacity> m_rejectTimes{};
    int m_rejectCount = 0; // total pushed, saturating at capacity
    int m_rejectNext = 0;

    TimeUs m_estopReleaseUs = 0;
    std::uint8_t m_estopSources = 0;                       // one bit per EStopSource pressed
    std::array<TimeUs, kEStopSourceCount> m_estopLastUs{}; // its latest E-stop
};

} // namespace sare::control
