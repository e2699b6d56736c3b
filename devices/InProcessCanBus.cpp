#include "devices/InProcessCanBus.h"

#include <QCanBus>
#include <QHash>
#include <QPointer>
#include <QSocketNotifier>
#include <QThread>
#include <QVariant>
#include <array>
#include <atomic>
#include <cerrno>
#include <mutex>
#include <sys/eventfd.h>
#include <unistd.h>

namespace sare::devices {

struct InProcessWake {
    InProcessWake() : fd(eventfd(0, EFD_NONBLOCK | EFD_CLOEXEC)) {}
    ~InProcessWake()
    {
        if (fd >= 0)
            ::close(fd);
    }
    InProcessWake(const InProcessWake &) = delete;
    InProcessWake &operator=(const InProcessWake &) = delete;
    void signal() const
    {
        const std::uint64_t one = 1;
        while (::write(fd, &one, sizeof one) < 0 && errno == EINTR) {
        }
    }
    const int fd;
};

namespace {

// Open devices per bus name. One mutex for the registry: writers hold it while they hand a frame
// to each peer (a short append), so a device cannot be destroyed under a writer.
struct Registry {
    PiMutex mutex;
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
    const std::lock_guard lock(r.mutex);
    return int(r.buses.value(busName).size());
}

void InProcessCanBus::drainPending(QCanBusDevice *device)
{
    if (auto *d = qobject_cast<InProcessCanDevice *>(device))
        d->drainIncoming();
}

int InProcessCanBus::drainOnThisThread(const QString &busName)
{
    // Taken under the lock, drained outside it: a drain runs the readers' handlers, which write.
    QList<QPointer<InProcessCanDevice>> devices;
    {
        Registry &r = registry();
        const std::lock_guard lock(r.mutex);
        for (InProcessCanDevice *d : r.buses.value(busName))
            if (d->thread() == QThread::currentThread())
                devices.append(d);
    }
    int drains = 0;
    for (int round = 0; round < 16; ++round) {
        bool any = false;
        for (const QPointer<InProcessCanDevice> &d : devices) {
            if (d && d->hasIncoming()) {
                d->drainIncoming();
                any = true;
                ++drains;
            }
        }
        if (!any)
            break;
    }
    return drains;
}

InProcessCanDevice::InProcessCanDevice(const QString &busName, QObject *parent)
    : QCanBusDevice(parent), m_busName(busName), m_wake(std::make_shared<InProcessWake>())
{
    // Room for a reader a third of a second behind at the suit's rates before a list must grow.
    constexpr qsizetype kBatchFrames = 256;
    m_incoming.reserve(kBatchFrames);
    m_draining.reserve(kBatchFrames);
}

InProcessCanDevice::~InProcessCanDevice()
{
    close();               // unregister before QObject teardown: no writer can reach us after this
    delete m_wakeNotifier; // before its descriptor can go
}

bool InProcessCanDevice::open()
{
    if (m_busName.isEmpty()) {
        setError(tr("in-process bus: empty bus name"), ConnectionError);
        return false;
    }
    if (m_wake->fd < 0) {
        setError(tr("in-process bus %1: no eventfd").arg(m_busName), ConnectionError);
        return false;
    }
    if (!m_wakeNotifier) { // made here, on the thread the device reads on
        m_wakeNotifier = new QSocketNotifier(m_wake->fd, QSocketNotifier::Read, this);
        connect(m_wakeNotifier, &QSocketNotifier::activated, this, &InProcessCanDevice::onWake);
    }
    Registry &r = registry();
    {
        const std::lock_guard lock(r.mutex);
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
        const std::lock_guard lock(r.mutex);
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
    // Readers are woken after the bus lock is released: one woken inside it (the real-time link
    // thread preempting this writer) would find the lock held at its own first write and wait
    // for this thread to be scheduled again.
    std::array<std::shared_ptr<InProcessWake>, 4> wake;
    std::size_t woken = 0;
    Registry &r = registry();
    {
        const std::lock_guard lock(r.mutex);
        const auto it = r.buses.constFind(m_busName);
        if (it != r.buses.cend())
            for (InProcessCanDevice *peer : *it) {
                if (peer == this || !peer->deliver(frame))
                    continue;
                if (woken < wake.size())
                    wake[woken++] = peer->m_wake; // a reference count, no allocation
                else
                    peer->m_wake->signal();
            }
    }
    for (std::size_t i = 0; i < woken; ++i)
        wake[i]->signal();
    emit framesWritten(1);
    return true;
}

bool InProcessCanDevice::deliver(const QCanBusFrame &frame)
{
    const std::lock_guard lock(m_incomingMutex);
    m_incoming.append(frame); // within the capacity a previous batch left: no allocation
    if (m_wakePending)
        return false;
    m_wakePending = true; // one wake-up per batch, not per frame
    return true;
}

bool InProcessCanDevice::hasIncoming()
{
    const std::lock_guard lock(m_incomingMutex);
    return !m_incoming.isEmpty();
}

void InProcessCanDevice::onWake()
{
    std::uint64_t count = 0;
    while (::read(m_wake->fd, &count, sizeof count) < 0 && errno == EINTR) {
    }
    drainIncoming();
}

void InProcessCanDevice::drainIncoming()
{
    {
        const std::lock_guard lock(m_incomingMutex);
        m_incoming.swap(m_draining); // the writers get the emptied list back, capacity and all
        m_wakePending = false;
    }
    if (state() == ConnectedState && !m_draining.isEmpty())
        enqueueReceivedFrames(m_draining);
    m_draining.clear(); // keeps its capacity (Qt 6)
}

} // namespace sare::devices
