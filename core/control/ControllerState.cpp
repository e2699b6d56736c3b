#include "core/control/ControllerState.h"

namespace sare::control {

const char *toString(ControllerState state)
{
    switch (state) {
    case ControllerState::Disarmed: return "disarmed";
    case ControllerState::Armed: return "armed";
    case ControllerState::Following: return "following";
    case ControllerState::Assisting: return "assisting";
    case ControllerState::Fault: return "fault";
    case ControllerState::ReturningHome: return "returning-home";
    case ControllerState::EStop: return "e-stop";
    case ControllerState::Repressurising: return "re-pressurising";
    }
    return "unknown";
}

bool isAssistActive(ControllerState state)
{
    switch (state) {
    case ControllerState::Armed:
    case ControllerState::Following:
    case ControllerState::Assisting:
    case ControllerState::Repressurising: return true;
    default: return false;
    }
}

const char *toString(TransitionReason reason)
{
    switch (reason) {
    case TransitionReason::OperatorArm: return "operator-arm";
    case TransitionReason::OperatorDisarm: return "operator-disarm";
    case TransitionReason::OperatorAcknowledge: return "operator-acknowledge";
    case TransitionReason::FlexionDetected: return "flexion-detected";
    case TransitionReason::ExtensionRate: return "extension-rate";
    case TransitionReason::ExtensionDrop: return "extension-drop";
    case TransitionReason::ReturnedUpright: return "returned-upright";
    case TransitionReason::ReleaseComplete: return "release-complete";
    case TransitionReason::ReFlexion: return "re-flexion";
    case TransitionReason::FaultRaised: return "fault-raised";
    case TransitionReason::EStopRaised: return "e-stop-raised";
    case TransitionReason::HomeReached: return "home-reached";
    case TransitionReason::Pressurised: return "pressurised";
    }
    return "unknown";
}

} // namespace sare::control
