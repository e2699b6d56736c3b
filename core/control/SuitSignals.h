#pragma once
// Plain values exchanged between the suit's nodes and the host, in physical
// units. The CAN codec (devices/) turns frames into these and back; the
// controller (core/control) and the recorder consume them without knowing
// about CAN. Times are host-monotonic microseconds.

#include <cstdint>

namespace sare::control {

using TimeUs = std::int64_t;

// One SKS pressure sample as received from the sensor node.
struct SksSample {
    TimeUs receivedUs = 0;
    double pressureKpa = 0.0;
    std::uint8_t sensorStatus = 0; // node's own status bits (0 = healthy)
};

enum class ActuatorMode : std::uint8_t {
    Hold = 0,     // stay where you are (safe state)
    Position = 1, // move to target stroke within the speed limit
    Home = 2,     // return slowly to zero stroke
};

enum class ActuatorState : std::uint8_t {
    Idle = 0,
    Moving = 1,
    Holding = 2,
    Homing = 3,
    Fault = 4,
    HeartbeatLost = 5, // node holds position by itself: host heartbeat/commands stopped
    EStopLatched = 6,  // node holds after an E-stop until a Home command clears the latch
};

// Fault bits reported by the actuator node.
enum ActuatorFaultBit : std::uint8_t {
    FaultNone = 0,
    FaultOverPressure = 1u << 0,
    FaultOverThrust = 1u << 1,
    FaultOverTravel = 1u << 2,
    FaultMotorDriver = 1u << 3,
    FaultOverTemperature = 1u << 4,
    FaultCommandTimeout = 1u << 5,
};

struct ActuatorCommand {
    double targetStrokeMm = 0.0;
    double speedLimitMmPerS = 0.0;
    ActuatorMode mode = ActuatorMode::Hold;
};

struct ActuatorStatus {
    TimeUs receivedUs = 0;
    double positionMm = 0.0;
    double thrustN = 0.0;
    double linePressureMpa = 0.0;
    ActuatorState state = ActuatorState::Idle;
    std::uint8_t faultBits = FaultNone;
};

const char *toString(ActuatorMode mode);
const char *toString(ActuatorState state);

} // namespace sare::control
