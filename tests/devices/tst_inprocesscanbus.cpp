// The private in-process bus a simulated suit uses: frames reach every other device on the same
// bus name, on the receiver's thread, in order, with the writer's timestamp; nothing else joins.
#include "devices/InProcessCanBus.h"

#include <QCoreApplication>
#include <QElapsedTimer>
#include <QThread>
#include <QtTest>
#include <atomic>
#include <memory>

using namespace sare::devices;

namespace {
QCanBusFrame frameWith(quint32 id, int seq)
{
    QCanBusFrame f(id, QByteArray(1, char(seq)));
    f.setTimeStamp(QCanBusFrame::TimeStamp::fromMicroSeconds(1000 * seq));
    return f;
}

template <typename Done> bool pumpUntil(Done done, int timeoutMs = 2000)
{
    QElapsedTimer t;
    t.start();
    while (!done() && t.elapsed() < timeoutMs)
        QCoreApplication::processEvents(QEventLoop::AllEvents, 5);
    return done();
}
} // namespace

class TestInProcessCanBus : public QObject {
    Q_OBJECT
private Q_SLOTS:
    void testPeersOnOneBusHearEachOtherNotThemselves()
    {
        const QString bus = InProcessCanBus::uniqueName();
        InProcessCanDevice a(bus), b(bus);
        QVERIFY(a.connectDevice());
        QVERIFY(b.connectDevice());
        QCOMPARE(InProcessCanBus::deviceCount(bus), 2);
        for (int i = 0; i < 5; ++i)
            QVERIFY(a.writeFrame(frameWith(0x110, i)));
        QVERIFY(pumpUntil([&] { return b.framesAvailable() == 5; }));
        QCOMPARE(a.framesAvailable(), 0);
        for (int i = 0; i < 5; ++i) {
            const QCanBusFrame f = b.readFrame();
            QCOMPARE(f.frameId(), 0x110u);
            QCOMPARE(int(f.payload()[0]), i);
            QCOMPARE(f.timeStamp().microSeconds() + f.timeStamp().seconds() * 1'000'000, qint64(1000 * i));
        }
    }

    void testDifferentBusNamesAreIsolated()
    {
        InProcessCanDevice a(InProcessCanBus::uniqueName()), b(InProcessCanBus::uniqueName());
        QVERIFY(a.busName() != b.busName());
        QVERIFY(a.connectDevice());
        QVERIFY(b.connectDevice());
        QVERIFY(a.writeFrame(frameWith(0x100, 1)));
        QTest::qWait(50);
        QCOMPARE(b.framesAvailable(), 0);
    }

    void testDeliversOnTheReceiversThread()
    {
        const QString bus = InProcessCanBus::uniqueName();
        QThread thread;
        auto *remote = new InProcessCanDevice(bus);
        remote->moveToThread(&thread);
        std::atomic<int> received{0};
        std::atomic<bool> onItsThread{true};
        connect(remote, &QCanBusDevice::framesReceived, remote, [&, remote] {
            onItsThread = onItsThread && QThread::currentThread() == remote->thread();
            while (remote->framesAvailable()) {
                remote->readFrame();
                ++received;
            }
        });
        thread.start();
        bool connected = false;
        QMetaObject::invokeMethod(
            remote, [&] { connected = remote->connectDevice(); }, Qt::BlockingQueuedConnection);
        QVERIFY(connected);
        InProcessCanDevice local(bus);
        QVERIFY(local.connectDevice());
        for (int i = 0; i < 200; ++i)
            QVERIFY(local.writeFrame(frameWith(0x120, i)));
        QVERIFY(pumpUntil([&] { return received.load() == 200; }));
        QVERIFY(onItsThread.load());
        QMetaObject::invokeMethod(
            remote, [remote] { delete remote; }, Qt::BlockingQueuedConnection);
        thread.quit();
        thread.wait();
        QCOMPARE(InProcessCanBus::deviceCount(bus), 1);
    }

    void testDrainOnThisThreadPassesFramesAndAnswersWithoutTheEventLoop()
    {
        // A lockstep barrier: a frame, the answer it causes, and the answer to that pass between
        // two devices of this thread at once; a device read on another thread is left alone.
        const QString bus = InProcessCanBus::uniqueName();
        InProcessCanDevice a(bus), b(bus);
        QVERIFY(a.connectDevice());
        QVERIFY(b.connectDevice());
        QThread thread;
        auto *remote = new InProcessCanDevice(bus);
        remote->moveToThread(&thread);
        std::atomic<bool> remoteOnItsThread{true};
        std::atomic<int> heardByRemote{0};
        connect(remote, &QCanBusDevice::framesReceived, remote, [&, remote] {
            remoteOnItsThread = remoteOnItsThread && QThread::currentThread() == remote->thread();
            while (remote->framesAvailable()) {
                remote->readFrame();
                ++heardByRemote;
            }
        });
        thread.start();
        bool connected = false;
        QMetaObject::invokeMethod(
            remote, [&] { connected = remote->connectDevice(); }, Qt::BlockingQueuedConnection);
        QVERIFY(connected);
        int heardByA = 0, heardByB = 0;
        connect(&b, &QCanBusDevice::framesReceived, &b, [&] {
            while (b.framesAvailable()) {
                if (b.readFrame().frameId() != 0x110u)
                    continue;
                ++heardByB;
                QVERIFY(b.writeFrame(frameWith(0x100, heardByB))); // b answers a
            }
        });
        connect(&a, &QCanBusDevice::framesReceived, &a, [&] {
            while (a.framesAvailable())
                if (a.readFrame().frameId() == 0x100u)
                    ++heardByA;
        });
        QVERIFY(a.writeFrame(frameWith(0x110, 1)));
        QVERIFY(a.writeFrame(frameWith(0x110, 2)));
        QCOMPARE(InProcessCanBus::drainOnThisThread(bus), 2); // b, then a with b's answers
        QCOMPARE(heardByB, 2);
        QCOMPARE(heardByA, 2);
        QCOMPARE(InProcessCanBus::drainOnThisThread(bus), 0);          // nothing left
        QVERIFY(pumpUntil([&] { return heardByRemote.load() == 4; })); // its own thread took them
        QVERIFY(remoteOnItsThread.load());
        QMetaObject::invokeMethod(
            remote, [remote] { delete remote; }, Qt::BlockingQueuedConnection);
        thread.quit();
        thread.wait();
    }

    void testClosedDeviceNeitherSendsNorHears()
    {
        const QString bus = InProcessCanBus::uniqueName();
        InProcessCanDevice a(bus), b(bus);
        QVERIFY(a.connectDevice());
        QVERIFY(!b.writeFrame(frameWith(0x100, 1))); // never connected
        QVERIFY(b.connectDevice());
        b.disconnectDevice();
        QVERIFY(a.writeFrame(frameWith(0x100, 2)));
        QTest::qWait(30);
        QCOMPARE(b.framesAvailable(), 0);
        QCOMPARE(InProcessCanBus::deviceCount(bus), 1);
    }

    void testFactoryMakesInProcessDevicesAndNamesUnknownPlugins()
    {
        QString error;
        std::unique_ptr<QCanBusDevice> d(
            createCanDevice(QStringLiteral("inprocess"), QStringLiteral("x"), &error));
        QVERIFY(dynamic_cast<InProcessCanDevice *>(d.get()));
        std::unique_ptr<QCanBusDevice> none(
            createCanDevice(QStringLiteral("nosuchplugin"), QStringLiteral("x"), &error));
        QVERIFY(!none);
        QVERIFY(!error.isEmpty());
    }
};

QTEST_GUILESS_MAIN(TestInProcessCanBus)
#include "tst_inprocesscanbus.moc"
