#include "devices/replay/RecordedSession.h"

namespace sare::replay {

using control::ControllerState;

const char *toString(OperatorAction::Kind kind)
{
    switch (kind) {
    case OperatorAction::Kind::Arm: return "arm";
    case OperatorAction::Kind::ArmSham: return "arm sham";
    case OperatorAction::Kind::Disarm: return "disarm";
    case OperatorAction::Kind::Acknowledge: return "acknowledge";
    case OperatorAction::Kind::EStop: return "e-stop";
    }
    return "?";
}

std::vector<OperatorAction> operatorActionsOf(const std::vector<RecordedStateChange> &states, bool sham)
{
    std::vector<OperatorAction> actions;
    for (const RecordedStateChange &c : states) {
        const bool wasActive = control::isAssistActive(c.from);
        const bool halted = c.from == ControllerState::Fault || c.from == ControllerState::EStop;
        if (c.to == ControllerState::EStop)
            actions.push_back({OperatorAction::Kind::EStop, c.timeUs});
        else if (c.from == ControllerState::Disarmed && control::isAssistActive(c.to))
            actions.push_back({sham ? OperatorAction::Kind::ArmSham : OperatorAction::Kind::Arm, c.timeUs});
        else if (halted && c.to == ControllerState::ReturningHome)
            actions.push_back({OperatorAction::Kind::Acknowledge, c.timeUs});
        else if (wasActive && (c.to == ControllerState::ReturningHome || c.to == ControllerState::Disarmed))
            actions.push_back({OperatorAction::Kind::Disarm, c.timeUs});
    }
    return actions;
}

} // namespace sare::replay
