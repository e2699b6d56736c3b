#pragma once
// What a what-if replay needs from a recorded suit session (docs/replay.md): the SKS pressure
// at its recorded times, the controller states the session went through, the operator's
// actions (arm, disarm, acknowledge, E-stop) the states imply, and the controller parameters
// the session ran with. Read from an EDF+ the program recorded (EdfSessionReader), a candump -L
// frame log of the suit's bus (FrameLogSessionReader), or built from the GUI's live history.

#include "core/control/ControllerParameters.h"
#include "core/control/ControllerState.h"
#include "core/control/StrainFunction.h"
#include "core/control/SuitSignals.h"

#include <QString>
#include <QStringList>
#include <vector>

namespace sare::replay {

struct PressureSample {
    control::TimeUs timeUs = 0; // from the recording's zero
    double pressureKpa = 0.0;
};

// A change of the recorded controller state, at the first sample that shows the new state.
struct RecordedStateChange {
    control::TimeUs timeUs = 0;
    control::ControllerState from = control::ControllerState::Disarmed;
    control::ControllerState to = control::ControllerState::Disarmed;
};

// What the operator (or a node's E-stop) did, as the replay re-enacts it.
struct OperatorAction {
    enum class Kind { Arm, ArmSham, Disarm, Acknowledge, EStop };
    Kind kind = Kind::Arm;
    control::TimeUs timeUs = 0;
};
const char *toString(OperatorAction::Kind kind);

// Parameters applied while recording ("param key=value" annotations after the file's zero).
struct ParameterChange {
    control::TimeUs timeUs = 0;
    control::ParameterValues values; // only the keys that changed
};

// A command the host sent (a frame log's 0x100 frames), as the actuator received it.
struct RecordedCommand {
    control::TimeUs timeUs = 0;
    control::ActuatorCommand command;
};

struct RecordedSession {
    QString path;                // the file it came from ("live history" for the GUI's)
    QString kind;                // "EDF+", "candump -L frame log", "live history"
    double framePeriodS = 0.002; // SKS sample period (500 Hz)
    std::vector<PressureSample> pressure;
    std::vector<RecordedStateChange> states; // empty when the source does not carry them
    bool statesExact = true;                 // states at each sample (EDF+); false: from 10 Hz heartbeats
    // The arm was under way at the first sample (a trial arms as it starts recording): the
    // actuator's head start is not in the file, so the first re-pressurisation is not compared.
    bool armedAtStart = false;
    std::vector<OperatorAction> actions;
    std::vector<RecordedCommand> commands; // a frame log's; empty for an EDF+
    // A frame log's suit frames the codec refused (CRC, counter, length, range), at their times:
    // the controller counts them as the control loop did (AssistController::onFrameRejected).
    std::vector<std::pair<control::TimeUs, control::FrameRejectReason>> rejectedFrames;
    // The parameters at the recording's zero, and where they came from ("recorded in the file",
    // "defaults: the file does not record them", a database row, ...).
    control::ParameterValues parameters;
    QString parametersSource;
    std::vector<ParameterChange> parameterChanges;
    // The linear strain calibration the recording's strain channel used (its annotation).
    double baselinePressureKpa = control::kDefaultBaselinePressureKpa;
    double sensitivityKpaPerPct = control::kDefaultSensitivityKpaPerPct;
    double sensorHeightMm = 60.0;  // h of the recording's "sensor h, L" annotation
    double sensorLengthMm = 300.0; // L of it (the MSAM lies over the sensor)
    QString scenario;              // "loaded-assisted" when annotated, else empty
    QStringList notes;             // what the reader had to assume, for the user
};

// The operator actions a state sequence implies: Disarmed -> active state is an arm (sham when
// the recording's scenario says so), an active state -> ReturningHome/Disarmed a disarm, Fault
// or EStop -> ReturningHome an acknowledge, anything -> EStop an E-stop. Faults are not actions:
// the replayed controller raises its own from the signals.
std::vector<OperatorAction> operatorActionsOf(const std::vector<RecordedStateChange> &states, bool sham);

} // namespace sare::replay
