#include "devices/InProcessCanBus.h"

#include <QCanBus>
#include <QVariant>
#include <QHash>
#include <QMetaObject>
#include <atomic>

namespace sare::devices {

namespace {

// Open devices per bus name. One mutex for the registry: writers hold it while they hand a frame
// to each peer (a short append), so a device cannot be destroyed under a writer.
struct Registry {
    QMutex mutex;
    QHash<QString, QList<InProcessCanDevice *>> buses;
};

Registry &registry()
{
    static Registry r;
    return r;
}

} // namespace

QCanBusDevice *createCanDevice(const QString &plugin, const QString &interfaceName, QString *error)
{
    if (plugin == QLatin1String(InProcessCanBus::kPluginName))
        return new InProcessCanDevice(interfaceName);
    QCanBusDevice *device = QCanBus::instance()->createDevice(plugin, interfaceName, error);
    // A SocketCAN interface's bitrate is the system's to set (SocketCanInterface.h): Qt's plugin
    // would otherwise try its own 500 kbit/s default at every connect and warn when it cannot.
    if (device && plugin == QLatin1String("socketcan"))
        device->setConfigurationParameter(QCanBusDevice::BitRateKey, QVariant());
    return device;
}

QString InProcessCanBus::uniqueName()
{
    static std::atomic<int> next{1};
    return QStringLiteral("sim-%1").arg(next.fetch_add(1));
}

int InProcessCanBus::deviceCount(const QString &busName)
{
    Registry &r = registry();
    const QMutexLocker lock(&r.mutex);
    return int(r.buses.value(busName).size());
}

InProcessCanDevice::InProcessCanDevice(const QString &busName, QObject *parent)
    : QCanBusDevice(parent), m_busName(busName)
{
}

InProcessCanDevice::~InProcessCanDevice()
{
    close(); // unregister before QObject teardown: no writer can reach us after this
}

bool InProcessCanDevice::open()
{
    if (m_busName.isEmpty()) {
        setError(tr("in-process bus: empty bus name"), ConnectionError);
        return false;
    }
    Registry &r = registry();
    {
        const QMutexLocker lock(&r.mutex);
        QList<InProcessCanDevice *> &devices = r.buses[m_busName];
        if (!devices.contains(this))
            devices.append(this);
    }
    setState(ConnectedState);
    return true;
}

void InProcessCanDevice::close()
{
    Registry &r = registry();
    {
        const QMutexLocker lock(&r.mutex);
        auto it = r.buses.find(m_busName);
        if (it != r.buses.end()) {
            it->removeAll(this);
            if (it->isEmpty())
                r.buses.erase(it);
        }
    }
    if (state() != UnconnectedState)
        setState(UnconnectedState);
}

bool InProcessCanDevice::writeFrame(const QCanBusFrame &frame)
{
    if (state() != ConnectedState) {
        setError(tr("in-process bus %1: not connected").arg(m_busName), WriteError);
        return false;
    }
    if (!frame.isValid()) {
        setError(tr("in-process bus %1: invalid frame").arg(m_busName), WriteError);
        return false;
    }
    Registry &r = registry();
    {
        const QMutexLocker lock(&r.mutex);
        const auto it = r.buses.constFind(m_busName);
        if (it != r.buses.cend())
            for (InProcessCanDevice *peer : *it)
                if (peer != this)
                    peer->deliver(frame);
    }
    emit framesWritten(1);
    return true;
}

void InProcessCanDevice::deliver(const QCanBusFrame &frame)
{
    const QMutexLocker lock(&m_incomingMutex);
    m_incoming.append(frame);
    if (m_flushPosted)
        return;
    m_flushPosted = true; // one wake-up per batch, not per frame
    QMetaObject::invokeMethod(this, &InProcessCanDevice::flushIncoming, Qt::QueuedConnection);
}

void InProcessCanDevice::flushIncoming()
{
    QList<QCanBusFrame> frames;
    {
        const QMutexLocker lock(&m_incomingMutex);
        frames.swap(m_incoming);
        m_flushPosted = false;
    }
    if (state() == ConnectedState && !frames.isEmpty())
        enqueueReceivedFrames(frames);
}

} // namespace sare::devices
