#pragma once
// The assist controller of DESIGN §6: a pure state machine stepped with each
// SKS sample and the time, returning the actuator command. No I/O, no event
// loop and no allocation after construction, so it runs on the CAN thread at
// the sensor rate and is tested exhaustively without a bus.
//
// Release strategy (the paper's principle, the default; docs/architecture.md,
// "Assist strategy"):
//   Disarmed --arm--> Repressurising --stroke at max_stroke--> Armed (pressurised: MSAM
//   elongated, slack against the back) --pressure < activation--> Assisting (piston
//   released at release_speed: the MSAM contracts and pulls along the LES through
//   flexion, hold and extension) --pressure > activation + hysteresis--> Repressurising
//   (pushed back at repressurise_speed) --at max stroke--> Armed;
//   Repressurising --pressure < activation--> Assisting.
//
// Follow-the-back strategy (assist_strategy = 1, for comparison):
//   Disarmed --arm--> Armed --pressure < activation--> Following
//   Following --extension (rate or drop from peak) or upright--> Assisting
//   Assisting --upright and stroke released--> Armed;  --re-flexion--> Following
//   any --fault--> Fault (safe action per fault, SafeState.h) --acknowledge, conditions gone--> ReturningHome
//   --home--> Disarmed any --e-stop--> EStop --released + acknowledge--> ReturningHome ReturningHome leaves
//   for Disarmed only when the actuator is home AND reports no latched E-stop or fault: the Home command is
//   what clears the actuator's latch, so an acknowledge always passes through ReturningHome, even at stroke
//   0. Armed/Following/Assisting --disarm--> ReturningHome (or Disarmed when already home)
//
// Sham arm (ArmMode::Sham, a placebo control; docs/trials.md, "Sham scenarios"): whatever the
// strategy, Disarmed --arm--> Repressurising --at max stroke--> Armed, and it never releases: the
// MSAM is held pressurised (elongated, slack against the back) through every lift while the SKS,
// the safety monitor and the actuator run as in an assisted run. Disarm, a fault or an E-stop end
// it as any arming; the next arm chooses its mode again.
//
// Follow-the-back stroke mapping: the MSAM is pre-elongated by pushing the syringe, so while
// Following the stroke is follow_gain × strain (36.1 mm ≈ 20 %), clamped to the
// maximum stroke and rate-limited; Assisting withdraws it at the assist speed
// and the MSAM contracts, in parallel with the erector spinae.
//
// Callers feed step() with every sample, onActuatorStatus() with every status,
// onFrameRejected() with every dropped frame, and call tick() once per control
// period when no sample arrived; they send the command step()/tick() return.

#include "core/control/ControllerSettings.h"
#include "core/control/ControllerState.h"
#include "core/control/SafeState.h"
#include "core/control/SafetyMonitor.h"
#include "core/control/SettingsFields.h"
#include "core/control/StrainFunction.h"
#include "core/control/StrainTracker.h"
#include "core/control/SuitSignals.h"

namespace sare::control {

enum class OperatorRefusal : std::uint8_t {
    None = 0,
    NotDisarmed,       // arm: only from Disarmed
    FaultLatched,      // disarm/arm: a fault must be acknowledged first
    EStopActive,       // an E-stop is pressed or latched
    NoSensorSample,    // arm: no recent SKS sample
    NoActuatorStatus,  // arm: no recent actuator status
    NotAtHome,         // arm: actuator stroke above the home tolerance
    SubjectNotUpright, // arm: pressure not above activation + hysteresis
    NotFaulted,        // acknowledge: nothing to acknowledge
    ConditionPersists, // acknowledge: a latched condition is still present
};
const char *toString(OperatorRefusal refusal);

// How the operator arms: to assist, or as a sham that pressurises and never releases.
enum class ArmMode : std::uint8_t { Assist = 0, Sham = 1 };

struct SettingsApplyResult {
    bool applied = false;
    SettingsMask changed = 0; // fields that differ from the active settings
    SettingsMask refused = 0; // of those, the ones that need Disarmed (when not applied)
    ControllerState state = ControllerState::Disarmed;
};

struct OperatorResult {
    bool accepted = false;
    OperatorRefusal refusal = OperatorRefusal::None;
    FaultMask persisting = 0; // for ConditionPersists: which conditions
};

class AssistController {
public:
    explicit AssistController(const ControllerSettings &settings = {},
                              StrainFunction strain = linearStrain());

    ActuatorCommand step(const SksSample &sample, TimeUs now);
    void onActuatorStatus(const ActuatorStatus &status);
    void onFrameRejected(FrameRejectReason reason, TimeUs now);
    ActuatorCommand tick(TimeUs now);
    // The host was not scheduled for a while (see SafetyMonitor::excuseHostStall).
    void excuseHostStall(TimeUs now) { m_safety.excuseHostStall(now); }

    OperatorResult arm(TimeUs now, ArmMode mode = ArmMode::Assist);
    OperatorResult disarm(TimeUs now);
    OperatorResult acknowledgeFault(TimeUs now);
    // E-stop from any node (call for every E-stop frame: a node's stop counts as pressed while its
    // frames repeat) or the operator; returns the Hold command to send at once.
    ActuatorCommand estop(EStopSource source, TimeUs now);
    // The source released its stop (required for the operator's; a node's also ages out).
    void clearEStop(EStopSource source, TimeUs now);
    // The command last returned went out on the bus at `busUs` (the host's clock as it wrote
    // it): the tracking check judges a status only against commands that had reached the node.
    void commandSent(TimeUs busUs) { m_safety.onCommandSent(busUs); }

    // Settings are validated by ControllerParameters. The controller decides from the diff
    // against its own settings which changes need it disarmed (SettingsFields.h) and refuses
    // the whole change, naming those fields, unless it is Disarmed.
    SettingsApplyResult applySettings(const ControllerSettings &settings);
    bool setStrainFunction(StrainFunction strain); // Disarmed only
    const ControllerSettings &settings() const { return m_settings; }

    ControllerState state() const { return m_state; }
    bool shamArmed() const { return m_sham; } // armed by ArmMode::Sham and not disarmed since
    const ActuatorCommand &lastCommand() const { return m_command; }
    double setpointMm() const { return m_setpointMm; }
    double targetStrokeMm() const { return m_targetMm; }
    double strainPct() const { return m_strain.strainPct(); }
    double strainRatePctPerS() const { return m_strain.ratePctPerS(); }
    const SafetyMonitor &safety() const { return m_safety; }
    // What the actuator is driven to while in Fault (Hold in every other state's sense).
    SafeAction safeAction() const { return safeActionFor(m_safety.latched()); }
    const TransitionLog &transitions() const { return m_transitions; }

private:
    void enter(ControllerState to, TimeUs now, TransitionReason reason, FaultCode fault = FaultCode::None);
    void syncFaults(TimeUs now);
    void runStateMachine(double pressureKpa, TimeUs now);
    void updateFollowing(double pressureKpa, TimeUs now);
    void updateAssisting(double pressureKpa, TimeUs now);
    void runReleaseStrategy(double pressureKpa, TimeUs now);
    bool releaseStrategy() const { return m_settings.strategy() == AssistStrategy::Release; }
    // The states and stroke of the release strategy: the paper's, and a sham arm's pressurised hold.
    bool pressurisedStrategy() const { return m_sham || releaseStrategy(); }
    ActuatorCommand makeCommand(TimeUs now);
    void rampSetpoint(double goalMm, double speedMmPerS, TimeUs now);
    double holdPositionMm() const;
    double strokeLimitMm() const;
    bool atHome() const;
    bool actuatorLatched() const; // the node holds by itself until Home clears it
    double releasePressureKpa() const
    {
        return m_settings.activationPressureKpa + m_settings.activationHysteresisKpa;
    }

    ControllerSettings m_settings;
    StrainFunction m_strainOf;
    SafetyMonitor m_safety;
    StrainTracker m_strain;
    TransitionLog m_transitions;

    ControllerState m_state = ControllerState::Disarmed;
    ActuatorCommand m_command;
    double m_setpointMm = 0.0; // rate-limited stroke sent to the actuator
    double m_targetMm = 0.0;   // unlimited stroke the state asks for
    TimeUs m_lastUpdateUs = 0;
    bool m_updated = false;
    bool m_sham = false;           // armed with ArmMode::Sham: never released
    bool m_extending = false;      // strain rate below -extension_rate...
    TimeUs m_extendingSinceUs = 0; // ...since this time
};

} // namespace sare::control
