#include "devices/SocketCanInterface.h"

#include <QFile>
#include <QFileInfo>

#include <dlfcn.h>
#include <linux/can/netlink.h>

namespace sare::devices {

namespace {

constexpr int kArphrdCan = 280; // linux/if_arp.h ARPHRD_CAN
constexpr unsigned kIffUp = 0x1;

QByteArray readSysfs(const QString &name, const char *attribute)
{
    QFile f(QStringLiteral("/sys/class/net/%1/%2").arg(name, QLatin1String(attribute)));
    if (!f.open(QIODevice::ReadOnly))
        return {};
    return f.readAll().trimmed();
}

// The bitrate lives in netlink (IFLA_CAN_BITTIMING), not in sysfs. libsocketcan reads it; it is
// the library Qt's own plugin loads at run time, so it is loaded the same way here and its
// absence only means "unknown".
int readBitrate(const QString &name)
{
    using GetBittiming = int (*)(const char *, struct can_bittiming *);
    static void *const library = dlopen("libsocketcan.so.2", RTLD_NOW | RTLD_LOCAL);
    if (!library)
        return 0;
    static const auto get = reinterpret_cast<GetBittiming>(dlsym(library, "can_get_bittiming"));
    if (!get)
        return 0;
    struct can_bittiming timing = {};
    if (get(name.toLocal8Bit().constData(), &timing) != 0)
        return 0;
    return int(timing.bitrate);
}

} // namespace

SocketCanInterfaceInfo SocketCanInterfaceInfo::inspect(const QString &name)
{
    SocketCanInterfaceInfo info;
    info.name = name;
    if (name.isEmpty() || name.contains(QLatin1Char('/')))
        return info;
    const QByteArray type = readSysfs(name, "type");
    info.exists = !type.isEmpty();
    if (!info.exists)
        return info;
    info.isCan = type.toInt() == kArphrdCan;
    bool ok = false;
    const unsigned flags = readSysfs(name, "flags").toUInt(&ok, 16);
    info.up = ok && (flags & kIffUp);
    const QByteArray queue = readSysfs(name, "tx_queue_len");
    info.txQueueLength = queue.isEmpty() ? -1 : queue.toInt();
    // Software interfaces live under /sys/devices/virtual; a controller has a bus device.
    info.isVirtual = QFileInfo(QStringLiteral("/sys/class/net/%1").arg(name))
                         .canonicalFilePath()
                         .startsWith(QLatin1String("/sys/devices/virtual/"));
    if (info.isCan && !info.isVirtual)
        info.bitrate = readBitrate(name);
    return info;
}

QString SocketCanInterfaceInfo::bitrateText(int bitsPerSecond)
{
    if (bitsPerSecond >= 1'000'000 && bitsPerSecond % 1'000'000 == 0)
        return QStringLiteral("%1 Mbit/s").arg(bitsPerSecond / 1'000'000);
    if (bitsPerSecond >= 1000 && bitsPerSecond % 1000 == 0)
        return QStringLiteral("%1 kbit/s").arg(bitsPerSecond / 1000);
    return QStringLiteral("%1 bit/s").arg(bitsPerSecond);
}

QString SocketCanInterfaceInfo::note(int expectedBitrate) const
{
    const QString expected = bitrateText(expectedBitrate);
    if (!exists)
        return QStringLiteral("there is no network interface '%1' (is the CAN adapter plugged in, its "
                              "driver loaded?)")
            .arg(name);
    if (!isCan)
        return QStringLiteral("'%1' is not a CAN interface").arg(name);
    if (isVirtual)
        return QStringLiteral("%1 is a virtual CAN interface: it has no bitrate (the suit's bus runs at %2)")
            .arg(name, expected);
    QString text;
    if (bitrate == 0)
        text = QStringLiteral("the bitrate of %1 is unknown (the suit's bus runs at %2)").arg(name, expected);
    else if (bitrate != expectedBitrate)
        text = QStringLiteral("%1 runs at %2 but the suit's bus runs at %3: set it with 'ip link set %1 "
                              "down; ip link set %1 type can bitrate %4; ip link set %1 up'")
                   .arg(name, bitrateText(bitrate), expected)
                   .arg(expectedBitrate);
    if (!up)
        text += QStringLiteral("%1%2 is down: bring it up with 'ip link set %2 up type can bitrate %3'")
                    .arg(text.isEmpty() ? QString() : QStringLiteral("; "), name)
                    .arg(expectedBitrate);
    return text;
}

} // namespace sare::devices
