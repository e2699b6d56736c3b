#include "core/control/FaultCode.h"

namespace sare::control {

const char *toString(FaultCode code)
{
    switch (code) {
    case FaultCode::None: return "none";
    case FaultCode::SensorSilence: return "sensor-silence";
    case FaultCode::SensorFrozen: return "sensor-frozen";
    case FaultCode::SensorOutOfRange: return "sensor-out-of-range";
    case FaultCode::SensorNodeFault: return "sensor-node-fault";
    case FaultCode::LinkErrors: return "link-errors";
    case FaultCode::ActuatorFault: return "actuator-fault";
    case FaultCode::OverPressure: return "over-pressure";
    case FaultCode::OverThrust: return "over-thrust";
    case FaultCode::TrackingError: return "tracking-error";
    case FaultCode::ActuatorStatusLost: return "actuator-status-lost";
    case FaultCode::EStop: return "e-stop";
    }
    return "unknown";
}

const char *describe(FaultCode code)
{
    switch (code) {
    case FaultCode::None: return "No fault.";
    case FaultCode::SensorSilence:
        return "No pressure sample from the SKS sensor node within the sensor timeout.";
    case FaultCode::SensorFrozen:
        return "The SKS pressure has stayed bit-identical longer than the frozen-sensor timeout.";
    case FaultCode::SensorOutOfRange: return "The SKS pressure is outside the valid sensor range.";
    case FaultCode::SensorNodeFault: return "The SKS sensor node reports a fault in its status bits.";
    case FaultCode::LinkErrors:
        return "Too many CAN frames rejected (CRC or rolling counter) within the window.";
    case FaultCode::ActuatorFault: return "The actuator node reports a fault.";
    case FaultCode::OverPressure: return "The hydraulic line pressure is above its limit.";
    case FaultCode::OverThrust: return "The actuator thrust is above its limit.";
    case FaultCode::TrackingError:
        return "The actuator position has differed from the commanded stroke by more than the limit for too "
               "long.";
    case FaultCode::ActuatorStatusLost: return "No status from the actuator node within the status timeout.";
    case FaultCode::EStop: return "Emergency stop.";
    }
    return "Unknown fault.";
}

const char *toString(EStopSource source)
{
    switch (source) {
    case EStopSource::Operator: return "operator";
    case EStopSource::SensorNode: return "sensor-node";
    case EStopSource::ActuatorNode: return "actuator-node";
    case EStopSource::External: return "external";
    }
    return "unknown";
}

const char *toString(FrameRejectReason reason)
{
    switch (reason) {
    case FrameRejectReason::Crc: return "crc";
    case FrameRejectReason::Counter: return "counter";
    case FrameRejectReason::Length: return "length";
    case FrameRejectReason::Stale: return "stale";
    case FrameRejectReason::Other: return "other";
    }
    return "unknown";
}

} // namespace sare::control
