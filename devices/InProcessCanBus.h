#pragma once
// A CAN bus inside one process (docs/architecture.md, "Isolation"): every
// InProcessCanDevice opened on the same bus name receives the frames the
// others write, delivered on its own thread through its event loop, in write
// order. Nothing outside the process can join it, so a simulated suit on it
// never meets another program's frames, and a lockstep run is not bound by a
// TCP round trip per frame. Frames keep the timestamp their writer gave them.
//
// Connection string "inprocess:NAME"; InProcessCanBus::uniqueName() gives a
// name no other session of this process uses.

#include <QCanBusDevice>
#include <QList>
#include <QMutex>
#include <QString>

namespace sare::devices {

class InProcessCanDevice final : public QCanBusDevice {
    Q_OBJECT
public:
    explicit InProcessCanDevice(const QString &busName, QObject *parent = nullptr);
    ~InProcessCanDevice() override;

    bool writeFrame(const QCanBusFrame &frame) override;
    QString interpretErrorFrame(const QCanBusFrame &) override { return QString(); }
    QString busName() const { return m_busName; }

    void deliver(const QCanBusFrame &frame); // any thread (the bus calls it)

protected:
    bool open() override;
    void close() override;

private:
    void flushIncoming(); // own thread

    const QString m_busName;
    QMutex m_incomingMutex;
    QList<QCanBusFrame> m_incoming;
    bool m_flushPosted = false;
};

// Creates a device for a plugin name: "inprocess" here, anything else through QCanBus (socketcan
// without a bitrate of its own). nullptr with *error set when the plugin cannot make one.
QCanBusDevice *createCanDevice(const QString &plugin, const QString &interfaceName, QString *error);

namespace InProcessCanBus {
QString uniqueName();                    // "sim-<n>", unique in this process
int deviceCount(const QString &busName); // open devices on a bus
constexpr const char *kPluginName = "inprocess";
} // namespace InProcessCanBus

} // namespace sare::devices
