#include "core/control/SuitSignals.h"

namespace sare::control {

const char *toString(ActuatorMode mode)
{
    switch (mode) {
    case ActuatorMode::Hold: return "hold";
    case ActuatorMode::Position: return "position";
    case ActuatorMode::Home: return "home";
    }
    return "unknown";
}

const char *toString(ActuatorState state)
{
    switch (state) {
    case ActuatorState::Idle: return "idle";
    case ActuatorState::Moving: return "moving";
    case ActuatorState::Holding: return "holding";
    case ActuatorState::Homing: return "homing";
    case ActuatorState::Fault: return "fault";
    case ActuatorState::HeartbeatLost: return "heartbeat-lost";
    case ActuatorState::EStopLatched: return "estop-latched";
    }
    return "unknown";
}

} // namespace sare::control
