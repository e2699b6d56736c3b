#include "devices/SuitProtocol.h"

#include <cstring>

namespace sare::devices {

namespace {

constexpr ValueName kNodeNames[] = {{1, "SKS"}, {2, "ACT"}, {3, "HOST"}};
constexpr ValueName kEStopReasons[] = {{0, "OperatorButton"}, {1, "HostRequest"},  {2, "SensorFault"},
                                       {3, "ActuatorFault"},  {4, "OverPressure"}, {5, "OverThrust"},
                                       {6, "HeartbeatLost"},  {7, "Other"}};
constexpr ValueName kModes[] = {{0, "Hold"}, {1, "Position"}, {2, "Home"}};
constexpr ValueName kActuatorStates[] = {{0, "Idle"},   {1, "Moving"}, {2, "Holding"},
                                         {3, "Homing"}, {4, "Fault"},  {5, "HeartbeatLost"}, {6, "EStopLatched"}};
constexpr ValueName kHostStates[] = {{0, "Starting"}, {1, "Disarmed"}, {2, "Armed"},
                                     {3, "Active"},   {4, "Fault"},    {5, "EStop"}};

constexpr const char *kCounterComment = "4-bit rolling counter, +1 per frame of this ID, wraps 15 -> 0";
constexpr const char *kCrcComment = "CRC-8 SAE J1850 (poly 0x1D, init 0xFF, xor 0xFF) over ID low byte, ID "
                                    "high byte, data bytes before this one";

constexpr CanSignalSpec kEStopSignals[] = {
    {"SourceNode", 0, 8, false, 1, 0, 1, 3, "", SignalRole::Value, "node that raised the stop", kNodeNames},
    {"Reason", 8, 4, false, 1, 0, 0, 7, "", SignalRole::Value, "why the stop was raised", kEStopReasons},
    {"Counter", 12, 4, false, 1, 0, 0, 15, "", SignalRole::Counter, kCounterComment},
    {"Crc", 16, 8, false, 1, 0, 0, 255, "", SignalRole::Crc, kCrcComment},
};

constexpr CanSignalSpec kCommandSignals[] = {
    {"TargetStroke", 0, 16, false, 0.01, 0, 0, 200, "mm", SignalRole::Value, "piston stroke to move to"},
    {"SpeedLimit", 16, 16, false, 0.01, 0, 0, 500, "mm/s", SignalRole::Value, "maximum piston speed"},
    {"Mode", 32, 4, false, 1, 0, 0, 2, "", SignalRole::Value, "actuator mode", kModes},
    {"Counter", 36, 4, false, 1, 0, 0, 15, "", SignalRole::Counter, kCounterComment},
    {"Crc", 40, 8, false, 1, 0, 0, 255, "", SignalRole::Crc, kCrcComment},
};

constexpr CanSignalSpec kSksSignals[] = {
    {"Pressure", 0, 16, false, 0.01, 0, 0, 600, "kPa", SignalRole::Value, "SKS inner fluid pressure"},
    {"SensorStatus", 16, 8, false, 1, 0, 0, 255, "", SignalRole::Value, "node status bits, 0 = healthy"},
    {"Counter", 24, 4, false, 1, 0, 0, 15, "", SignalRole::Counter, kCounterComment},
    {"Crc", 32, 8, false, 1, 0, 0, 255, "", SignalRole::Crc, kCrcComment},
};

constexpr CanSignalSpec kStatusSignals[] = {
    {"Position", 0, 16, false, 0.01, 0, 0, 200, "mm", SignalRole::Value, "piston stroke"},
    {"Thrust", 16, 12, true, 1, 0, -2000, 2000, "N", SignalRole::Value,
     "actuator thrust, + pushes the piston"},
    {"State", 28, 4, false, 1, 0, 0, 6, "", SignalRole::Value, "actuator state", kActuatorStates},
    {"LinePressure", 32, 12, false, 0.005, 0, 0, 20, "MPa", SignalRole::Value, "hydraulic line pressure"},
    {"Counter", 44, 4, false, 1, 0, 0, 15, "", SignalRole::Counter, kCounterComment},
    {"FaultBits", 48, 8, false, 1, 0, 0, 63, "", SignalRole::Value,
     "bit0 over-pressure, bit1 over-thrust, bit2 over-travel, bit3 motor driver, bit4 over-temperature, "
     "bit5 command timeout"},
    {"Crc", 56, 8, false, 1, 0, 0, 255, "", SignalRole::Crc, kCrcComment},
};

constexpr CanSignalSpec kHeartbeatSignals[] = {
    {"HostState", 0, 4, false, 1, 0, 0, 5, "", SignalRole::Value, "host controller state", kHostStates},
    {"Counter", 4, 4, false, 1, 0, 0, 15, "", SignalRole::Counter, kCounterComment},
    {"Crc", 8, 8, false, 1, 0, 0, 255, "", SignalRole::Crc, kCrcComment},
};

constexpr CanSignalSpec kIdentitySignals[] = {
    {"NodeId", 0, 8, false, 1, 0, 1, 3, "", SignalRole::Value, "sending node, equals ID - 0x700", kNodeNames},
    {"FirmwareMajor", 8, 8, false, 1, 0, 0, 255, "", SignalRole::Value, "firmware version major"},
    {"FirmwareMinor", 16, 8, false, 1, 0, 0, 255, "", SignalRole::Value, "firmware version minor"},
    {"FirmwarePatch", 24, 8, false, 1, 0, 0, 255, "", SignalRole::Value, "firmware version patch"},
    {"SerialNumber", 32, 16, false, 1, 0, 0, 65535, "", SignalRole::Value, "node serial number"},
    {"HardwareRevision", 48, 4, false, 1, 0, 0, 15, "", SignalRole::Value, "board revision"},
    {"Counter", 52, 4, false, 1, 0, 0, 15, "", SignalRole::Counter, kCounterComment},
    {"Crc", 56, 8, false, 1, 0, 0, 255, "", SignalRole::Crc, kCrcComment},
};

constexpr CanSignalSpec kRequestSignals[] = {
    {"TargetNode", 0, 8, false, 1, 0, 1, 255, "", SignalRole::Value, "node to answer, 255 = every node"},
};

constexpr std::uint8_t node(NodeId id)
{
    return static_cast<std::uint8_t>(id);
}

const CanFrameSpec kFrames[] = {
    {frame_id::EStop, "EStop", kAnySender, "SKS,ACT,HOST", 3, 100, false,
     "Emergency stop from any node: sent at once, repeated every 100 ms while active. Receivers go to the "
     "safe "
     "state (actuator holds). Counter tracked per source node.",
     kEStopSignals},
    {frame_id::ActuatorCommand, "ActuatorCommand", node(NodeId::Host), "ACT", 6, 2, true,
     "Host to actuator, one per SKS sample (500 Hz). The actuator holds position by itself when commands or "
     "heartbeats stop.",
     kCommandSignals},
    {frame_id::SksPressure, "SksPressure", node(NodeId::Sks), "HOST,ACT", 5, 2, true,
     "SKS pressure sample, 500 Hz default.", kSksSignals},
    {frame_id::ActuatorStatus, "ActuatorStatus", node(NodeId::Actuator), "HOST", 8, 5, true,
     "Actuator state at 200 Hz.", kStatusSignals},
    {frame_id::HostHeartbeat, "HostHeartbeat", node(NodeId::Host), "SKS,ACT", 2, 100, true,
     "Host alive, 10 Hz. Missing heartbeats make the actuator hold (state HeartbeatLost).",
     kHeartbeatSignals},
    {frame_id::nodeIdentity(NodeId::Sks), "SksIdentity", node(NodeId::Sks), "HOST", 8, 1000, true,
     "SKS node identity and version, 1 Hz and on request.", kIdentitySignals},
    {frame_id::nodeIdentity(NodeId::Actuator), "ActuatorIdentity", node(NodeId::Actuator), "HOST", 8, 1000,
     true, "Actuator node identity and version, 1 Hz and on request.", kIdentitySignals},
    {frame_id::nodeIdentity(NodeId::Host), "HostIdentity", node(NodeId::Host), "SKS,ACT", 8, 1000, true,
     "Host identity and version, 1 Hz and on request.", kIdentitySignals},
    {frame_id::IdentityRequest, "IdentityRequest", node(NodeId::Host), "SKS,ACT", 1, 0, false,
     "Asks one node (or 255: all) to send its identity frame now. Event frame: no counter, no CRC.",
     kRequestSignals},
};

} // namespace

bool CanFrameSpec::hasCounter() const
{
    return signalWithRole(SignalRole::Counter) != nullptr;
}
bool CanFrameSpec::hasCrc() const
{
    return signalWithRole(SignalRole::Crc) != nullptr;
}

const CanSignalSpec *CanFrameSpec::signal(const char *signalName) const
{
    for (const CanSignalSpec &s : signalSpecs)
        if (std::strcmp(s.name, signalName) == 0)
            return &s;
    return nullptr;
}

const CanSignalSpec *CanFrameSpec::signalWithRole(SignalRole role) const
{
    for (const CanSignalSpec &s : signalSpecs)
        if (s.role == role)
            return &s;
    return nullptr;
}

std::span<const CanFrameSpec> suitFrames()
{
    return kFrames;
}

const CanFrameSpec *findFrame(std::uint32_t id)
{
    for (const CanFrameSpec &f : kFrames)
        if (f.id == id)
            return &f;
    return nullptr;
}

const char *senderName(std::uint8_t sender)
{
    if (sender == kAnySender)
        return "any";
    return toString(static_cast<NodeId>(sender));
}

int worstCaseFrameBits(int dlc)
{
    const int dataBits = 8 * dlc;
    return 47 + dataBits + (34 + dataBits - 1) / 4;
}

BusLoad defaultBusLoad(bool includeEvents)
{
    BusLoad load;
    for (const CanFrameSpec &f : kFrames) {
        if (f.cycleMs <= 0 || (!f.countsInDefaultLoad && !includeEvents))
            continue;
        const double rate = 1000.0 / f.cycleMs;
        const double bits = rate * worstCaseFrameBits(f.dlc);
        load.lines.push_back({&f, rate, bits});
        load.bitsPerSecond += bits;
    }
    load.fraction = load.bitsPerSecond / kBitrateBitsPerSecond;
    return load;
}

} // namespace sare::devices
