#pragma once
// The hardware path on the real Linux CAN stack (issue 17 item 4): runs inside the VM of
// scripts/socketcan-vm/run-in-vm.sh, where vcan0 is a kernel vcan interface, and drives the
// programs as an operator would: `sare emulate` as the suit's firmware, `sare record`,
// `sare trial run --connect` and `sare-studio` as the host, candump as the independent witness of
// what went over the bus.
// Outside the VM (no vcan0) every check is skipped. docs/hardware.md, "The hardware path on a
// real kernel".
#include "CandumpRates.h"
#include "VmPrograms.h"

#include <QJsonObject>
#include <QList>
#include <QTemporaryDir>

#include <memory>

struct PeriodicFrame {
    quint32 id = 0;
    QString name;
    double rateHz = 0;
};

class TestSocketCanVm : public QObject {
    Q_OBJECT

private slots:
    void initTestCase();
    void vcanRoundTrip();        // a. vcan0 up, cansend -> candump
    void studioOnVcan();         // b. sare-studio --connect socketcan:vcan0 beside the emulated suit
    void recordArmed();          // c. sare emulate + sare record --arm: nodes, frame rates, EDF+
    void linkLossDuringRecord(); // d. vcan0 down for 2 s during a recording
    void trialConnected();       // e. sare trial run --connect: a whole trial, its files and database
    void fullTransmitQueue();    // f. a flood into a one-frame transmit queue
    void cleanupTestCase();

private:
    std::unique_ptr<sare::test::Program> startCandump(const QString &name);
    sare::test::CandumpLog stopCandump(sare::test::Program &candump, const QString &name);
    std::unique_ptr<sare::test::Program> startEmulate(const QString &name, const QString &scenario);
    std::unique_ptr<sare::test::Program> startRecord(const QString &name, const QString &edf, int seconds);
    bool waitForFrame(const QString &logName, quint32 id, int timeoutMs);
    QString workPath(const QString &name) const { return m_work.filePath(name); }
    QString outPath(const QString &name) const { return QDir(m_out).filePath(name); }

    QString m_out;        // what the host gets back (run-in-vm.sh --keep)
    QTemporaryDir m_work; // recordings and databases, on the guest's tmpfs
    QList<PeriodicFrame> m_frames;
    bool m_hasEmulate = false, m_hasRecord = false;
};

// Helpers shared by the checks.
QString readText(const QString &path);
QString jsonText(const QJsonObject &o);
void verifyNodesOnline(const QJsonObject &json, const char *who);

extern const QString kSare;
extern const QString kBus;
