#pragma once
// Faults the simulated suit can inject, and the `FAULT@SECONDS` schedule the
// `sare simulate --inject` option and tests give. An injected fault starts at
// its time and persists to the end of the run (the E-stop is a burst of E-stop
// frames), so what is measured is how long the host takes to detect it.

#include <QString>
#include <QStringList>
#include <vector>

namespace sare::sim {

enum class FaultKind {
    SensorSilence,    // SKS node stops sending
    SensorFrozen,     // SKS node repeats one value bit for bit
    BitFlips,         // a bit of every SKS frame flipped after its CRC was computed
    SensorOutOfRange, // SKS node reports a pressure outside the valid range
    ActuatorFault,    // actuator node raises its motor-driver fault bit
    OverPressure,     // hydraulic line blocked: line pressure above every limit
    StatusLost,       // actuator node stops sending status
    HeartbeatLost,    // host -> actuator path cut: no heartbeats or commands arrive
    EStop,            // actuator node sends E-stop frames
};
inline constexpr int kFaultKindCount = 9;

const char *toString(FaultKind kind); // "sensor-silence", ...
bool faultKindFromString(const QString &name, FaultKind &kind);
QStringList faultKindNames();

struct ScheduledFault {
    FaultKind kind = FaultKind::SensorSilence;
    double atS = 0.0;
};

// Parses "name@seconds"; throws std::invalid_argument naming the text and what is wrong.
ScheduledFault parseScheduledFault(const QString &text);

} // namespace sare::sim
