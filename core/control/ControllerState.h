#pragma once
// States of the assist controller (DESIGN §6) and the record of each change
// of state, kept in a fixed-capacity ring so stepping never allocates.

#include "core/control/FaultCode.h"
#include "core/control/SuitSignals.h"

#include <array>
#include <cstddef>
#include <cstdint>

namespace sare::control {

enum class ControllerState : std::uint8_t {
    Disarmed = 0,  // no assistance; actuator holds
    Armed,         // waiting for flexion: release strategy pressurised at max stroke, follow-the-back at home
    Following,     // follow-the-back only: stroke follows strain so the MSAM lengthens with the back
    Assisting,     // stroke released so the MSAM contracts and helps the erector spinae
    Fault,         // latched; the fault's safe action (SafeState.h) until acknowledged
    ReturningHome, // after acknowledge or disarm: slow Home move, then Disarmed
    EStop,         // emergency stop; holds position until released and acknowledged
    Repressurising, // release strategy: upright again (or just armed), piston pushed back gently
};
inline constexpr int kControllerStateCount = 8;

enum class TransitionReason : std::uint8_t {
    OperatorArm = 0,
    OperatorDisarm,
    OperatorAcknowledge,
    FlexionDetected, // pressure below the activation threshold
    ExtensionRate,   // strain rate below -extension_rate for extension_time
    ExtensionDrop,   // strain fell extension_drop from its peak
    ReturnedUpright, // pressure back above activation + hysteresis
    ReleaseComplete, // stroke back at zero while upright
    ReFlexion,       // strain rose again by extension_drop while Assisting
    FaultRaised,     // see StateTransition::fault
    EStopRaised,
    HomeReached,
    Pressurised, // release strategy: the stroke is back at max stroke
};

struct StateTransition {
    ControllerState from = ControllerState::Disarmed;
    ControllerState to = ControllerState::Disarmed;
    TimeUs timeUs = 0;
    TransitionReason reason = TransitionReason::OperatorArm;
    FaultCode fault = FaultCode::None; // the fault, for FaultRaised/EStopRaised
};

const char *toString(ControllerState state);
const char *toString(TransitionReason reason);
// The states in which assistance is on (the actuator may move to assist): Armed, Following,
// Assisting, Re-pressurising. What a trial notes per lift, and what quitting asks about.
bool isAssistActive(ControllerState state);

// The most recent transitions, oldest first; older ones are overwritten.
// totalCount() lets a reader on another cycle pick up only what is new.
class TransitionLog {
public:
    static constexpr std::size_t kCapacity = 64;

    void push(const StateTransition &transition)
    {
        m_entries[m_total % kCapacity] = transition;
        ++m_total;
    }
    std::size_t size() const { return m_total < kCapacity ? std::size_t(m_total) : kCapacity; }
    bool empty() const { return m_total == 0; }
    std::uint64_t totalCount() const { return m_total; }
    // index 0 = oldest still held
    const StateTransition &operator[](std::size_t index) const
    {
        const std::uint64_t first = m_total - size();
        return m_entries[(first + index) % kCapacity];
    }
    const StateTransition &back() const { return m_entries[(m_total - 1) % kCapacity]; }
    void clear() { m_total = 0; }

private:
    std::array<StateTransition, kCapacity> m_entries{};
    std::uint64_t m_total = 0;
};

} // namespace sare::control
