#pragma once
// Connection settings of a SuitLink, captured once when the link is created (as
// QGroundControl's LinkConfiguration): changing them means a new link.
//
// Connection strings:
//   socketcan:can0                            SocketCAN interface (real hardware or vcan)
//   virtualcan:tcp://127.0.0.1:PORT/can0      Qt's virtualcan over localhost TCP; the first
//                                             device to open a port becomes its server
//   virtualcan:can0                           virtualcan on its default port 35468
//   sim                                       the simulated suit on a private in-process bus
//   sim:PORT                                  the simulated suit on virtualcan 127.0.0.1:PORT,
//                                             refused when another process serves that port
//   inprocess:NAME                            an in-process bus (InProcessCanBus.h)
//   <plugin>:<interface>                      any other installed Qt CAN bus plugin

#include "devices/SuitMessages.h"

#include <QString>

namespace sare::devices {

struct LinkSettings {
    QString connectionString; // as given
    QString plugin;           // Qt CAN bus plugin, e.g. "socketcan", "virtualcan"
    QString interfaceName;    // the plugin's interface, e.g. "can0", "tcp://127.0.0.1:35468/can0"
    bool simulated = false;   // chosen by "sim": the simulated nodes are expected on this bus
    // Receive time = the frame's own timestamp (a simulated node stamps its frames with its
    // timeline), instead of the host clock at read time; see docs/architecture.md, "Time".
    bool frameTimestamps = false;
    int exclusivePort = 0; // sim:PORT: the TCP port must not already be served by another process

    NodeId localNode = NodeId::Host;      // who this link speaks for (sim nodes may use Sks/Actuator)
    int bitrateBitsPerSecond = 1'000'000; // the bus's bitrate, for the load estimate (set by the system)
    int nodeTimeoutMs = 250;              // a node not heard for this long is offline
    int connectTimeoutMs = 1000;          // a connect attempt that takes longer fails
    int reconnectInitialMs = 100;         // first retry delay; doubles per failure...
    int reconnectMaxMs = 2000;            // ...up to this
    int heartbeatIntervalMs = 100;        // automatic host heartbeat; 0 = off (host node only)
    int identityIntervalMs = 1000;        // own identity frame; 0 = only on request
    int statisticsIntervalMs = 500;       // statisticsUpdated period
    NodeIdentity localIdentity;           // what our identity frame says (node is set to localNode)

    // Parses a connection string; throws std::invalid_argument naming the problem (unknown
    // plugin with the installed ones listed, empty interface, bad port).
    static LinkSettings fromConnectionString(const QString &connection);
};

} // namespace sare::devices
