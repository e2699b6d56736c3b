#pragma once
// A CAN bus inside one process (docs/architecture.md, "Isolation"): every
// InProcessCanDevice opened on the same bus name receives the frames the
// others write, delivered on its own thread through its event loop, in write
// order. Nothing outside the process can join it, so a simulated suit on it
// never meets another program's frames, and a lockstep run is not bound by a
// TCP round trip per frame. Frames keep the timestamp their writer gave them.
//
// A writer may be the real-time link thread (`sare bench control` measures the
// control path over this bus): its locks inherit priority (PiMutex), the
// receiver is woken through an eventfd, not a posted event (Qt's post queues
// have plain mutexes and allocate an event per post), and the frame lists keep
// their capacity, so a write neither allocates nor waits on a preempted thread.
//
// Connection string "inprocess:NAME"; InProcessCanBus::uniqueName() gives a
// name no other session of this process uses.

#include "devices/PiMutex.h"

#include <QCanBusDevice>
#include <QList>
#include <QString>
#include <memory>

class QSocketNotifier;

namespace sare::devices {

struct InProcessWake; // the eventfd a device is woken through

class InProcessCanDevice final : public QCanBusDevice {
    Q_OBJECT
public:
    explicit InProcessCanDevice(const QString &busName, QObject *parent = nullptr);
    ~InProcessCanDevice() override;

    bool writeFrame(const QCanBusFrame &frame) override;
    QString interpretErrorFrame(const QCanBusFrame &) override { return QString(); }
    QString busName() const { return m_busName; }

    // Any thread, under the bus lock (the bus calls it); true when the reader must be woken.
    bool deliver(const QCanBusFrame &frame);
    void drainIncoming(); // own thread: take what was delivered now
    bool hasIncoming();   // any thread: something delivered is not yet taken

protected:
    bool open() override;
    void close() override;

private:
    void onWake(); // own thread: the eventfd fired

    const QString m_busName;
    PiMutex m_incomingMutex;
    QList<QCanBusFrame> m_incoming; // writers append under the mutex
    QList<QCanBusFrame> m_draining; // own thread: swapped with m_incoming, emptied, reused
    bool m_wakePending = false;
    std::shared_ptr<InProcessWake> m_wake; // writers hold it past the bus lock to signal it
    QSocketNotifier *m_wakeNotifier = nullptr;
};

// Creates a device for a plugin name: "inprocess" here, anything else through QCanBus (socketcan
// without a bitrate of its own). nullptr with *error set when the plugin cannot make one.
QCanBusDevice *createCanDevice(const QString &plugin, const QString &interfaceName, QString *error);

namespace InProcessCanBus {
QString uniqueName();                    // "sim-<n>", unique in this process
int deviceCount(const QString &busName); // open devices on a bus
// On the device's thread: frames the bus holds for it become readable now (an in-process device
// takes its deliveries; any other device has nothing held back).
void drainPending(QCanBusDevice *device);
// On this thread: every device of the bus that reads on it takes its deliveries, again until none
// has any, so frames and the answers they cause pass without a round of the event loop (a
// lockstep barrier; the devices' wake-ups stay pending and find nothing). Returns the drains.
int drainOnThisThread(const QString &busName);
constexpr const char *kPluginName = "inprocess";
} // namespace InProcessCanBus

} // namespace sare::devices
