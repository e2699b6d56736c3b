#pragma once
// What the kernel says about a SocketCAN interface before the suit link binds to it: whether it
// exists and is up, whether it is virtual (vcan: no bitrate), its bitrate and transmit queue.
// The suit's protocol runs at 1 Mbit/s (docs/can-protocol.md); the bitrate is a system setting
// (packaging/ sets it with systemd-networkd), so the link never changes it, and says in words
// when the interface runs at another (Qt's socketcan plugin would otherwise try to apply its own
// 500 kbit/s default and print only the enum number of the key it could not apply).

#include <QString>

namespace sare::devices {

struct SocketCanInterfaceInfo {
    QString name;
    bool exists = false;
    bool up = false;
    bool isCan = false;     // ARPHRD_CAN
    bool isVirtual = false; // vcan, vxcan: no controller, no bitrate
    int bitrate = 0;        // bit/s as the driver reports it; 0 when unknown (virtual, no libsocketcan)
    int txQueueLength = -1; // frames; -1 when unknown

    static SocketCanInterfaceInfo inspect(const QString &name);

    // One sentence for the operator; empty when nothing needs saying (a real interface, up, at
    // the expected bitrate).
    QString note(int expectedBitrate) const;
    static QString bitrateText(int bitsPerSecond); // "1 Mbit/s", "500 kbit/s"
};

} // namespace sare::devices
