// SuitLink over Qt's virtualcan with real frames between two endpoints: a raw QCanBusDevice
// peer (the "suit") and the link on its own thread. The reconnect case runs the peer in a
// child process (this executable with --virtualcan-peer PORT) so that the bus's TCP server
// can really go away and come back.
#include "devices/FrameCodec.h"
#include "devices/LinkSettings.h"
#include "devices/SuitLinkThread.h"

#include <QCanBus>
#include <QCoreApplication>
#include <QLoggingCategory>
#include <QProcess>
#include <QSignalSpy>
#include <QTest>
#include <QThread>
#include <QTimer>
#include <atomic>
#include <memory>
#include <mutex>
#include <stdexcept>
#include <vector>

using namespace sare::devices;
using sare::control::ActuatorCommand;
using sare::control::ActuatorMode;
using sare::control::ActuatorStatus;
using sare::control::SksSample;

namespace {

// Unique per test process so parallel ctest runs do not share a bus; below the Linux
// ephemeral range so no outgoing socket holds the port.
quint16 basePort()
{
    return quint16(20000 + (QCoreApplication::applicationPid() % 5000) * 2);
}

QString virtualCanUrl(quint16 port)
{
    return QStringLiteral("tcp://127.0.0.1:%1/can0").arg(port);
}

LinkSettings testSettings(quint16 port)
{
    LinkSettings s = LinkSettings::fromConnectionString("virtualcan:" + virtualCanUrl(port));
    s.nodeTimeoutMs = 150;
    s.connectTimeoutMs = 300;
    s.reconnectInitialMs = 50;
    s.reconnectMaxMs = 200;
    s.statisticsIntervalMs = 100;
    return s;
}

// The other end of the bus: a plain virtualcan device on the test's main thread.
class BusPeer {
public:
    explicit BusPeer(quint16 port)
    {
        QString error;
        m_device.reset(QCanBus::instance()->createDevice("virtualcan", virtualCanUrl(port), &error));
        if (!m_device || !m_device->connectDevice())
            throw std::runtime_error("peer: " + error.toStdString());
        QObject::connect(m_device.get(), &QCanBusDevice::framesReceived, [this] {
            while (m_device->framesAvailable())
                received.push_back(m_device->readFrame());
        });
    }
    bool waitConnected()
    {
        return QTest::qWaitFor([this] { return m_device->state() == QCanBusDevice::ConnectedState; }, 5000);
    }
    void write(const QCanBusFrame &frame)
    {
        if (!m_device->writeFrame(frame))
            throw std::runtime_error("peer: writeFrame failed");
    }
    std::vector<QCanBusFrame> framesWithId(std::uint32_t id) const
    {
        std::vector<QCanBusFrame> out;
        for (const QCanBusFrame &f : received)
            if (f.frameId() == id)
                out.push_back(f);
        return out;
    }
    FrameCodec codec;
    std::vector<QCanBusFrame> received;

private:
    std::unique_ptr<QCanBusDevice> m_device;
};

// Sink that reacts to each sample on the link thread by writing a command at once.
class ReactingSink : public SampleSink {
public:
    explicit ReactingSink(SuitLink *link) : m_link(link) {}
    void onSksSample(const SksSample &sample) override
    {
        {
            const std::lock_guard lock(mutex);
            samples.push_back(sample);
            threads.push_back(QThread::currentThread());
        }
        m_link->sendCommand(
            ActuatorCommand{(300.0 - sample.pressureKpa) / 2.0, 50.0, ActuatorMode::Position});
    }
    void onActuatorStatus(const ActuatorStatus &) override {}
    void onFrameRejected(RejectReason reason, const QString &) override { rejects.push_back(reason); }
    std::mutex mutex;
    std::vector<SksSample> samples;
    std::vector<QThread *> threads;
    std::vector<RejectReason> rejects; // link thread only; read after the link stopped

private:
    SuitLink *m_link;
};

bool waitForState(SuitLink *link, SuitLink::State state, int timeoutMs = 5000)
{
    return QTest::qWaitFor([&] { return link->state() == state; }, timeoutMs);
}

// virtualcan reports a client connected before its relay server has registered it; frames
// sent to it before then are dropped. Once the peer hears the link's heartbeat (sent on
// connect, after the registration line on the same socket) the relay forwards both ways.
bool waitForBus(SuitLink *link, const BusPeer &peer)
{
    return waitForState(link, SuitLink::State::Connected) &&
           QTest::qWaitFor([&] { return !peer.framesWithId(frame_id::HostHeartbeat).empty(); }, 5000);
}

} // namespace

class TestSuitLink : public QObject {
    Q_OBJECT
private Q_SLOTS:
    void initTestCase()
    {
        // The first virtualcan device of a process hosts that process's relay server, on the
        // thread that opened it: make it this long-lived main-thread peer.
        m_peer = std::make_unique<BusPeer>(basePort());
        QVERIFY(m_peer->waitConnected());
    }
    void cleanupTestCase() { m_peer.reset(); }
    void init()
    {
        // Frames of the previous test's link may still sit in the relay: let them pass first.
        QTest::qWait(100);
        m_peer->received.clear();
    }

    void testParsesConnectionStrings()
    {
        const LinkSettings sock = LinkSettings::fromConnectionString("socketcan:can0");
        QCOMPARE(sock.plugin, QString("socketcan"));
        QCOMPARE(sock.interfaceName, QString("can0"));
        const LinkSettings virt = LinkSettings::fromConnectionString("virtualcan:tcp://127.0.0.1:35999/can0");
        QCOMPARE(virt.plugin, QString("virtualcan"));
        QCOMPARE(virt.interfaceName, QString("tcp://127.0.0.1:35999/can0"));
        const LinkSettings sim = LinkSettings::fromConnectionString("sim");
        QVERIFY(sim.simulated);
        QCOMPARE(sim.plugin, QString("inprocess")); // a private bus...
        QVERIFY(sim.interfaceName != LinkSettings::fromConnectionString("sim").interfaceName); // ...each
        QVERIFY(sim.frameTimestamps);
        QCOMPARE(LinkSettings::fromConnectionString("sim:36001").interfaceName,
                 QString("tcp://127.0.0.1:36001/can0"));
    }
    void testRejectsBadConnectionStringsNamingTheProblem()
    {
        const QStringList bad = {"can0", "nosuchplugin:can0", "sim:99999",
                                 "socketcan:", "virtualcan:http://x/can0"};
        const QStringList expected = {"PLUGIN:INTERFACE", "no CAN bus plugin 'nosuchplugin'", "port '99999'",
                                      "no interface", "tcp://127.0.0.1:PORT/can0"};
        for (int i = 0; i < bad.size(); ++i) {
            try {
                LinkSettings::fromConnectionString(bad[i]);
                QFAIL(qPrintable("accepted " + bad[i]));
            } catch (const std::invalid_argument &e) {
                QVERIFY2(QString(e.what()).contains(expected[i]), e.what());
            }
        }
    }
    void testDeliversSamplesToSinkOnLinkThreadAndSinkWritesCommands()
    {
        SuitLinkThread runner(testSettings(basePort()));
        SuitLink *link = runner.link();
        ReactingSink sink(link);
        link->setSampleSink(&sink);
        QSignalSpy samples(link, &SuitLink::sksSampleReceived);
        QSignalSpy online(link, &SuitLink::nodeOnlineChanged);
        runner.start();
        QVERIFY(waitForBus(link, *m_peer));

        const int n = 20;
        for (int i = 0; i < n; ++i) {
            m_peer->write(m_peer->codec.encode(SksSample{0, 300.0 - i, 0}));
            QTest::qWait(2);
        }
        QTRY_COMPARE_WITH_TIMEOUT(samples.count(), n, 5000);
        QTRY_COMPARE_WITH_TIMEOUT(int(m_peer->framesWithId(frame_id::ActuatorCommand).size()), n, 5000);
        runner.stop();

        QCOMPARE(online.first().at(0).value<NodeId>(), NodeId::Sks);
        QCOMPARE(online.first().at(1).toBool(), true);
        QCOMPARE(int(sink.samples.size()), n);
        for (int i = 0; i < n; ++i) {
            QCOMPARE(sink.samples[i].pressureKpa, 300.0 - i);
            QVERIFY(sink.threads[i] != QThread::currentThread()); // the link thread, not ours
            QCOMPARE(sink.threads[i], sink.threads[0]);
            if (i > 0)
                QVERIFY(sink.samples[i].receivedUs >= sink.samples[i - 1].receivedUs);
        }
        FrameCodec decoder;
        const auto commands = m_peer->framesWithId(frame_id::ActuatorCommand);
        for (int i = 0; i < n; ++i) {
            const DecodeResult r = decoder.decode(commands[i], 0);
            QVERIFY2(r.accepted, qPrintable(r.detail));
            QCOMPARE(std::get<ReceivedCommand>(r.message).command.targetStrokeMm, i / 2.0);
        }
    }
    void testSendsHeartbeatIdentityAndQueuedCommandsFromOtherThreads()
    {
        SuitLinkThread runner(testSettings(basePort()));
        SuitLink *link = runner.link();
        QSignalSpy identities(link, &SuitLink::identityReceived);
        runner.start();
        QVERIFY(waitForBus(link, *m_peer));
        link->setHostState(HostState::Armed);
        link->sendCommand(ActuatorCommand{12.5, 40.0, ActuatorMode::Position}); // from the test thread
        link->sendEStop(EStopReason::OperatorButton);
        m_peer->write(m_peer->codec.encode(IdentityRequest{0, std::uint8_t(NodeId::Host)}));
        m_peer->write(m_peer->codec.encode(NodeIdentity{0, NodeId::Actuator, 2, 1, 0, 4242, 3}));
        QTRY_VERIFY_WITH_TIMEOUT(m_peer->framesWithId(frame_id::HostHeartbeat).size() >= 3, 5000);
        QTRY_VERIFY_WITH_TIMEOUT(m_peer->framesWithId(frame_id::nodeIdentity(NodeId::Host)).size() >= 2,
                                 5000);
        QTRY_COMPARE_WITH_TIMEOUT(identities.count(), 1, 5000);
        runner.stop();

        FrameCodec decoder;
        const auto command = decoder.decode(m_peer->framesWithId(frame_id::ActuatorCommand).at(0), 0);
        QVERIFY2(command.accepted, qPrintable(command.detail));
        QCOMPARE(std::get<ReceivedCommand>(command.message).command.targetStrokeMm, 12.5);
        const auto stop = decoder.decode(m_peer->framesWithId(frame_id::EStop).at(0), 0);
        QCOMPARE(std::get<EStop>(stop.message).source, NodeId::Host);
        QCOMPARE(std::get<EStop>(stop.message).reason, EStopReason::OperatorButton);
        bool sawArmed = false;
        for (const QCanBusFrame &f : m_peer->framesWithId(frame_id::HostHeartbeat)) {
            const DecodeResult r = decoder.decode(f, 0);
            QVERIFY2(r.accepted, qPrintable(r.detail)); // consecutive counters, valid CRC
            sawArmed = sawArmed || std::get<HostHeartbeat>(r.message).state == HostState::Armed;
        }
        QVERIFY(sawArmed);
        const auto identity = identities.first().at(0).value<NodeIdentity>();
        QCOMPARE(identity.node, NodeId::Actuator);
        QCOMPARE(identity.serialNumber, std::uint16_t{4242});
    }
    void testCountsAndReportsRejectedFrames()
    {
        SuitLinkThread runner(testSettings(basePort()));
        SuitLink *link = runner.link();
        ReactingSink sink(link);
        link->setSampleSink(&sink);
        QSignalSpy rejected(link, &SuitLink::frameRejected);
        runner.start();
        QVERIFY(waitForBus(link, *m_peer));

        const QCanBusFrame good = m_peer->codec.encode(SksSample{0, 280, 0});
        QCanBusFrame corrupt = good;
        QByteArray p = corrupt.payload();
        p[0] = char(p[0] ^ 0x01);
        corrupt.setPayload(p);
        m_peer->write(good);
        m_peer->write(good); // repeated counter
        m_peer->write(corrupt);
        m_peer->write(QCanBusFrame(0x555, QByteArray(2, '\0')));
        QTRY_COMPARE_WITH_TIMEOUT(rejected.count(), 3, 5000);
        QSignalSpy stats(link, &SuitLink::statisticsUpdated);
        QVERIFY(stats.wait(2000));
        const LinkStatistics s = stats.last().at(0).value<LinkStatistics>();
        runner.stop();

        QCOMPARE(rejected.at(0).at(0).value<RejectReason>(), RejectReason::RepeatedCounter);
        QCOMPARE(rejected.at(1).at(0).value<RejectReason>(), RejectReason::BadCrc);
        QCOMPARE(rejected.at(2).at(0).value<RejectReason>(), RejectReason::UnknownId);
        QCOMPARE(s.codec.rejectedFor(RejectReason::RepeatedCounter), std::uint64_t{1});
        QCOMPARE(s.codec.rejectedFor(RejectReason::BadCrc), std::uint64_t{1});
        QCOMPARE(s.codec.rejectedFor(RejectReason::UnknownId), std::uint64_t{1});
        QCOMPARE(s.codec.accepted, std::uint64_t{1});
        QCOMPARE(s.perFrameId.at(frame_id::SksPressure).rxFrames, std::uint64_t{3});
        QCOMPARE(int(sink.rejects.size()), 3);
        QCOMPARE(int(sink.samples.size()), 1);
    }
    void testNodeGoesOfflineAfterSilenceAndStatisticsShowTraffic()
    {
        SuitLinkThread runner(testSettings(basePort()));
        SuitLink *link = runner.link();
        QSignalSpy online(link, &SuitLink::nodeOnlineChanged);
        QSignalSpy stats(link, &SuitLink::statisticsUpdated);
        runner.start();
        QVERIFY(waitForBus(link, *m_peer));
        for (int i = 0; i < 60; ++i) {
            m_peer->write(m_peer->codec.encode(ActuatorStatus{0, 10.0, 200.0, 1.0, {}, 0}));
            QTest::qWait(3);
        }
        QTRY_VERIFY_WITH_TIMEOUT(online.count() >= 1, 5000);
        bool sawTraffic = false;
        for (int i = 0; i < stats.count() && !sawTraffic; ++i) {
            const auto s = stats.at(i).at(0).value<LinkStatistics>();
            sawTraffic = s.perFrameId.count(frame_id::ActuatorStatus) &&
                         s.perFrameId.at(frame_id::ActuatorStatus).rxRateHz > 0 && s.busLoad > 0 &&
                         s.online(NodeId::Actuator);
        }
        QTRY_VERIFY_WITH_TIMEOUT(online.count() >= 2, 5000); // silence: offline
        if (!sawTraffic) { // a statistics period may not have ended while frames flowed
            QVERIFY(stats.wait(2000));
            sawTraffic =
                stats.last().at(0).value<LinkStatistics>().perFrameId.at(frame_id::ActuatorStatus).rxFrames ==
                60;
        }
        runner.stop();
        QVERIFY(sawTraffic);
        QCOMPARE(online.at(0).at(0).value<NodeId>(), NodeId::Actuator);
        QCOMPARE(online.at(0).at(1).toBool(), true);
        QCOMPARE(online.at(1).at(0).value<NodeId>(), NodeId::Actuator);
        QCOMPARE(online.at(1).at(1).toBool(), false);
    }
    void testReconnectsAfterTheBusGoesAwayAndComesBack()
    {
        const quint16 port = basePort() + 1;
        QProcess peer;
        auto startPeer = [&] {
            peer.start(QCoreApplication::applicationFilePath(), {"--virtualcan-peer", QString::number(port)});
            // It prints "ready" once it serves the bus.
            const bool ready = peer.waitForStarted(5000) && peer.waitForReadyRead(5000);
            peer.readAll();
            return ready;
        };
        QVERIFY(startPeer());
        SuitLinkThread runner(testSettings(port));
        SuitLink *link = runner.link();
        QSignalSpy states(link, &SuitLink::stateChanged);
        QSignalSpy online(link, &SuitLink::nodeOnlineChanged);
        runner.start();
        QVERIFY(waitForState(link, SuitLink::State::Connected));
        QTRY_VERIFY_WITH_TIMEOUT(online.count() >= 1, 5000); // the peer's SKS frames arrive

        peer.kill(); // the bus server goes away
        peer.waitForFinished(5000);
        QVERIFY(waitForState(link, SuitLink::State::Reconnecting));
        QTRY_VERIFY_WITH_TIMEOUT(online.count() >= 2, 5000); // SKS offline
        QTest::qWait(400);                                   // a few failed attempts with backoff

        QVERIFY(startPeer()); // the bus comes back
        QVERIFY(waitForState(link, SuitLink::State::Connected, 10000));
        QTRY_VERIFY_WITH_TIMEOUT(online.count() >= 3, 5000); // SKS online again
        QSignalSpy stats(link, &SuitLink::statisticsUpdated);
        QVERIFY(stats.wait(2000));
        const auto s = stats.last().at(0).value<LinkStatistics>();
        runner.stop();
        peer.kill();
        peer.waitForFinished(5000);

        QCOMPARE(online.at(1).at(1).toBool(), false);
        QCOMPARE(online.at(2).at(1).toBool(), true);
        QVERIFY(s.reconnects >= 1);
        bool toldLoss = false;
        for (const auto &args : states)
            toldLoss = toldLoss || (args.at(0).value<SuitLink::State>() == SuitLink::State::Reconnecting &&
                                    args.at(1).toString().contains("bus lost") &&
                                    args.at(1).toString().contains("reconnecting"));
        QVERIFY(toldLoss);
    }

private:
    std::unique_ptr<BusPeer> m_peer;
};

// Child mode: serve a virtualcan bus on PORT and send SKS frames at 100 Hz until killed.
static int runPeer(int argc, char **argv)
{
    QCoreApplication app(argc, argv);
    const quint16 port = quint16(QString::fromLatin1(argv[2]).toUInt());
    QString error;
    std::unique_ptr<QCanBusDevice> device(
        QCanBus::instance()->createDevice("virtualcan", virtualCanUrl(port), &error));
    if (!device || !device->connectDevice())
        return 1;
    FrameCodec codec;
    QTimer send;
    QObject::connect(&send, &QTimer::timeout, [&] {
        if (device->state() == QCanBusDevice::ConnectedState)
            device->writeFrame(codec.encode(SksSample{0, 300.0, 0}));
    });
    QObject::connect(device.get(), &QCanBusDevice::stateChanged, [](QCanBusDevice::CanBusDeviceState s) {
        if (s == QCanBusDevice::ConnectedState) {
            std::fputs("ready\n", stdout);
            std::fflush(stdout);
        }
    });
    send.start(10);
    QTimer::singleShot(60000, &app, &QCoreApplication::quit); // never outlive a crashed test
    return app.exec();
}

int main(int argc, char **argv)
{
    if (argc >= 3 && qstrcmp(argv[1], "--virtualcan-peer") == 0)
        return runPeer(argc, argv);
    QCoreApplication app(argc, argv);
    QLoggingCategory::setFilterRules(QStringLiteral("qt.canbus.plugins.virtualcan.info=false"));
    TestSuitLink test;
    return QTest::qExec(&test, argc, argv);
}

#include "tst_suitlink.moc"
