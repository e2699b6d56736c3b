#include "devices/SuitMessages.h"

namespace sare::devices {

const char *toString(NodeId node)
{
    switch (node) {
    case NodeId::Sks: return "SKS";
    case NodeId::Actuator: return "ACT";
    case NodeId::Host: return "HOST";
    }
    return "unknown";
}

const char *toString(HostState state)
{
    switch (state) {
    case HostState::Starting: return "starting";
    case HostState::Disarmed: return "disarmed";
    case HostState::Armed: return "armed";
    case HostState::Active: return "active";
    case HostState::Fault: return "fault";
    case HostState::EStop: return "e-stop";
    }
    return "unknown";
}

const char *toString(EStopReason reason)
{
    switch (reason) {
    case EStopReason::OperatorButton: return "operator-button";
    case EStopReason::HostRequest: return "host-request";
    case EStopReason::SensorFault: return "sensor-fault";
    case EStopReason::ActuatorFault: return "actuator-fault";
    case EStopReason::OverPressure: return "over-pressure";
    case EStopReason::OverThrust: return "over-thrust";
    case EStopReason::HeartbeatLost: return "heartbeat-lost";
    case EStopReason::Other: return "other";
    }
    return "unknown";
}

} // namespace sare::devices
