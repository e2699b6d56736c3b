#pragma once
// Faults the SafetyMonitor raises, and the inputs that can raise them. Plain
// enums with static text so that raising a fault never allocates.

#include "core/control/SuitSignals.h"

#include <cstdint>

namespace sare::control {

enum class FaultCode : std::uint8_t {
    None = 0,
    SensorSilence,    // no SKS sample within sensor_timeout_ms
    SensorFrozen,     // SKS value bit-identical for longer than frozen_sensor_timeout_ms
    SensorOutOfRange, // SKS pressure outside [sensor_valid_min_kpa, sensor_valid_max_kpa] or not finite
    SensorNodeFault,  // the sensor node reports non-zero status bits
    LinkErrors,       // link_error_threshold rejected frames (CRC/counter) within link_error_window_ms
    ActuatorFault,    // actuator node reports fault bits or its Fault state
    OverPressure,     // line pressure above line_pressure_limit_mpa
    OverThrust,       // thrust above thrust_limit_n
    TrackingError,    // |commanded - actual| stroke above tracking_error_limit_mm for tracking_error_time_ms
    ActuatorStatusLost, // no actuator status within status_timeout_ms
    EStop,              // emergency stop from any node or the operator
};
inline constexpr int kFaultCodeCount = 12;

// One bit per FaultCode (bit 0 unused: None).
using FaultMask = std::uint16_t;
constexpr FaultMask faultBit(FaultCode code)
{
    return code == FaultCode::None ? FaultMask(0) : FaultMask(1u << static_cast<unsigned>(code));
}

// Who pressed the emergency stop. Every node may send the E-stop frame (DESIGN §5).
enum class EStopSource : std::uint8_t {
    Operator = 0, // the host's own stop button
    SensorNode,
    ActuatorNode,
    External, // any other node on the bus
};
inline constexpr int kEStopSourceCount = 4;

// Why the link dropped a received frame.
enum class FrameRejectReason : std::uint8_t {
    Crc = 0, // CRC-8 mismatch
    Counter, // rolling counter repeated or skipped
    Length,  // wrong DLC
    Stale,   // too old to use
    Other,
};

// A raised fault: what, when, the offending value and the limit it broke
// (units as the fault's parameter; 0 where the fault has no numeric value).
struct FaultRecord {
    FaultCode code = FaultCode::None;
    TimeUs detectedUs = 0;
    double value = 0.0;
    double limit = 0.0;
};

const char *toString(FaultCode code); // stable identifier, e.g. "sensor-silence"
const char *describe(FaultCode code); // one sentence for the operator
const char *toString(EStopSource source);
const char *toString(FrameRejectReason reason);

} // namespace sare::control
