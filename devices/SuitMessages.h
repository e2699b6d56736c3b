#pragma once
// Plain values of the suit protocol frames that are not control signals (those live in
// core/control/SuitSignals.h): node identity, host heartbeat, E-stop, identity request.

#include "core/control/SuitSignals.h"

#include <cstdint>
#include <variant>

namespace sare::devices {

// Node addresses on the suit bus. The value is the NodeId signal and the low nibble of the
// node's identity frame ID (0x700 + node).
enum class NodeId : std::uint8_t {
    Sks = 1,      // soft knitting sensor node
    Actuator = 2, // motor controller of the linear actuator
    Host = 3,     // this program
};
constexpr int kNodeCount = 3;
constexpr std::uint8_t kAllNodes = 0xFF; // IdentityRequest target meaning "every node"

enum class HostState : std::uint8_t {
    Starting = 0,
    Disarmed = 1,
    Armed = 2,
    Active = 3, // following or assisting
    Fault = 4,
    EStop = 5,
};

enum class EStopReason : std::uint8_t {
    OperatorButton = 0,
    HostRequest = 1,
    SensorFault = 2,
    ActuatorFault = 3,
    OverPressure = 4,
    OverThrust = 5,
    HeartbeatLost = 6,
    Other = 7,
};

struct NodeIdentity {
    control::TimeUs receivedUs = 0;
    NodeId node = NodeId::Host;
    std::uint8_t firmwareMajor = 0;
    std::uint8_t firmwareMinor = 0;
    std::uint8_t firmwarePatch = 0;
    std::uint16_t serialNumber = 0;
    std::uint8_t hardwareRevision = 0;
};

struct HostHeartbeat {
    control::TimeUs receivedUs = 0;
    HostState state = HostState::Starting;
};

struct EStop {
    control::TimeUs receivedUs = 0;
    NodeId source = NodeId::Host;
    EStopReason reason = EStopReason::Other;
};

struct IdentityRequest {
    control::TimeUs receivedUs = 0;
    std::uint8_t targetNode = kAllNodes; // a NodeId value or kAllNodes
};

// A received command carries its receive time beside the plain command value.
struct ReceivedCommand {
    control::TimeUs receivedUs = 0;
    control::ActuatorCommand command;
};

using SuitMessage = std::variant<control::SksSample, control::ActuatorStatus, ReceivedCommand, HostHeartbeat,
                                 EStop, NodeIdentity, IdentityRequest>;

const char *toString(NodeId node);
const char *toString(HostState state);
const char *toString(EStopReason reason);

} // namespace sare::devices
