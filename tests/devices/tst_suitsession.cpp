// The suit session on the simulated suit: the path every composition root uses. Fast lockstep
// cases step the suit on this thread; the stalled-consumer case runs in real time; the real-time
// grant is checked on a plain bus, as a hardware session has it.
#include "core/storage/EdfReader.h"
#include "devices/InProcessCanBus.h"
#include "devices/runtime/CandumpLog.h"
#include "devices/runtime/SuitSession.h"
#include "devices/sim/SimulatedRunMonitor.h"
#include "devices/sim/SimulatedSuit.h"

#include <QElapsedTimer>
#include <QFile>
#include <QSignalSpy>
#include <QTemporaryDir>
#include <QtTest>
#include <algorithm>

using namespace sare;
using control::ControllerState;

namespace {

// A session with a simulated suit stepped in lockstep on this thread.
struct FastRig {
    explicit FastRig(bool assisted = true)
    {
        sim::SimulatedSuitConfig c;
        c.subject.msamCoupled = assisted;
        c.subject.lifts.startDelayS = 1.0;
        suit = std::make_unique<sim::SimulatedSuit>(c, clock);
        runtime::SessionOptions o;
        o.peer = suit.get();
        o.time = &clock;
        o.lockstep = true;
        o.clockIsSimulated = true;
        o.linkOnCallerThread = true;
        o.live = &live;
        session = std::make_unique<runtime::SuitSession>(o);
        monitor = std::make_unique<sim::SimulatedRunMonitor>(&session->auxiliaryInput(), 10000.0);
        suit->setObserver(monitor.get());
    }
    ~FastRig() { session->disconnectSuit(); }
    bool connect()
    {
        QString error;
        if (!session->connectSuit(&error)) {
            qWarning("%s", qPrintable(error));
            return false;
        }
        QElapsedTimer t;
        t.start();
        while (session->status().linkState != devices::SuitLink::State::Connected && t.elapsed() < 3000)
            QCoreApplication::processEvents(QEventLoop::AllEvents, 5);
        return session->status().linkState == devices::SuitLink::State::Connected;
    }
    void run(double seconds)
    {
        suit->runFast(seconds, [this] {
            return session->lockstepSettled(suit->sinkFramesSent(), suit->hostFramesReceived());
        });
        session->pollEvents();
    }
    ControllerState state() const { return session->status().controllerState; }

    sim::SimClock clock{sim::SimClock::Mode::Stepped};
    devices::LiveSignals live;
    std::unique_ptr<sim::SimulatedSuit> suit;
    std::unique_ptr<runtime::SuitSession> session;
    std::unique_ptr<sim::SimulatedRunMonitor> monitor;
};

} // namespace

Q_DECLARE_METATYPE(ControllerState)

class TestSuitSession : public QObject {
    Q_OBJECT
private Q_SLOTS:
    void testEStopThenAcknowledgeFromEveryStateArmsAgain_data()
    {
        QTest::addColumn<ControllerState>("stopIn");
        QTest::newRow("disarmed") << ControllerState::Disarmed;
        // The release strategy's states (follow-the-back's Following is not the default).
        QTest::newRow("re-pressurising") << ControllerState::Repressurising;
        QTest::newRow("armed") << ControllerState::Armed;
        QTest::newRow("assisting") << ControllerState::Assisting;
    }
    void testEStopThenAcknowledgeFromEveryStateArmsAgain()
    {
        QFETCH(ControllerState, stopIn);
        FastRig rig;
        QVERIFY(rig.connect());
        rig.run(0.3);
        if (stopIn != ControllerState::Disarmed) {
            rig.session->arm();
            for (int i = 0; i < 800 && rig.state() != stopIn; ++i)
                rig.run(0.01); // pressurising after arm, pressurised (Armed), released on bending
        }
        QCOMPARE(rig.state(), stopIn);
        rig.session->emergencyStop();
        rig.run(0.05);
        QCOMPARE(rig.state(), ControllerState::EStop);
        rig.run(0.5); // the E-stop frame stops repeating
        rig.session->acknowledge();
        for (int i = 0; i < 200 && rig.state() != ControllerState::Disarmed; ++i)
            rig.run(0.05);
        QCOMPARE(rig.state(), ControllerState::Disarmed);
        QVERIFY(rig.suit->actuator().state() != control::ActuatorState::EStopLatched);
        // Upright again, then arm: the suit must follow and assist the next lift.
        for (int i = 0; i < 100 && rig.suit->lastSample().strainPct > 1.0; ++i)
            rig.run(0.05);
        rig.session->arm();
        bool assisted = false;
        for (int i = 0; i < 120 && !assisted; ++i) {
            rig.run(0.05);
            assisted = rig.state() == ControllerState::Assisting;
        }
        QVERIFY2(assisted, control::toString(rig.state()));
        for (int i = 0; i < 40 && rig.suit->actuator().positionMm() <= 1.0; ++i)
            rig.run(0.025);
        QVERIFY(rig.suit->actuator().positionMm() > 1.0); // the actuator obeys again
        QCOMPARE(int(rig.session->faults().size()), 1);   // the E-stop, nothing after it
        QCOMPARE(rig.session->faults().front().code, QStringLiteral("e-stop"));
    }

    void testSettingsNeedingDisarmAreRefusedWhileArmed()
    {
        FastRig rig;
        QVERIFY(rig.connect());
        rig.run(0.3);
        rig.session->arm();
        rig.run(0.1);
        QCOMPARE(rig.state(), ControllerState::Repressurising); // armed, pressurising the MSAM
        QSignalSpy refused(rig.session.get(), &runtime::SuitSession::settingsRefused);
        QSignalSpy applied(rig.session.get(), &runtime::SuitSession::settingsApplied);
        control::ControllerSettings wider = rig.session->activeSettings();
        wider.sensorTimeoutMs = 500.0;
        const std::uint32_t id = rig.session->applySettings(wider);
        rig.run(0.05);
        QCOMPARE(refused.count(), 1);
        QCOMPARE(refused.first().at(0).value<std::uint32_t>(), id);
        QVERIFY(refused.first().at(1).toStringList().contains(QStringLiteral("sensor_timeout_ms")));
        QCOMPARE(rig.session->activeSettings().sensorTimeoutMs, 20.0);
        // A tunable change is applied while armed, between two control steps.
        control::ControllerSettings tuned = rig.session->activeSettings();
        tuned.followGainMmPerPct = 1.6;
        rig.session->applySettings(tuned);
        rig.run(0.05);
        QCOMPARE(applied.count(), 1);
        QCOMPARE(rig.session->activeSettings().followGainMmPerPct, 1.6);
        rig.session->disarm(); // the pressurised MSAM returns home slowly first
        for (int i = 0; i < 100 && rig.state() != ControllerState::Disarmed; ++i)
            rig.run(0.1);
        QCOMPARE(rig.state(), ControllerState::Disarmed);
        rig.session->applySettings(wider);
        rig.run(0.05);
        QCOMPARE(applied.count(), 2);
        QCOMPARE(rig.session->activeSettings().sensorTimeoutMs, 500.0);
    }

    void testRecordsToEdfWithChannelsMarksAndEmg()
    {
        QTemporaryDir dir;
        FastRig rig;
        QVERIFY(rig.connect());
        runtime::RecordingRequest request;
        request.path = dir.filePath(QStringLiteral("session.edf"));
        request.info.subjectCode = QStringLiteral("W-017");
        request.syncToDisk = false;
        request.silentChannelLagS = 3600;
        QString error;
        QVERIFY2(rig.session->startRecording(request, &error), qPrintable(error));
        QVERIFY(!rig.session->startRecording(request, &error)); // one recording at a time
        rig.session->mark(QStringLiteral("operator mark"));
        rig.run(3.0);
        QVERIFY2(rig.session->stopRecording(&error), qPrintable(error));
        const storage::Recording r = storage::EdfReader().read(request.path);
        const storage::Channel *pressure = r.findChannel(QStringLiteral("SKS pressure"));
        const storage::Channel *emg = r.findChannel(QStringLiteral("EMG 1"));
        QVERIFY(pressure && emg);
        QVERIFY(pressure->durationS() >= 3.0 && pressure->durationS() <= 4.0);
        QVERIFY(emg->durationS() >= 3.0);
        QVERIFY(pressure->samples[100] > 290.0); // upright at the start
        QStringList texts;
        for (const storage::Event &e : r.events)
            texts << e.text;
        QVERIFY2(texts.contains(QStringLiteral("recording start")), qPrintable(texts.join('|')));
        QVERIFY(texts.contains(QStringLiteral("operator mark")));
        QCOMPARE(rig.session->status().recordDropped, std::uint64_t(0));
    }

    void testEachRecordingOfASessionStartsAtItsOwnZero()
    {
        // A trial records one file per scenario run in one session: the third file must hold its
        // own seconds, not start after the time the earlier files took.
        QTemporaryDir dir;
        FastRig rig;
        QVERIFY(rig.connect());
        for (int i = 0; i < 3; ++i) {
            runtime::RecordingRequest request;
            request.path = dir.filePath(QStringLiteral("run-%1.edf").arg(i));
            request.syncToDisk = false;
            request.silentChannelLagS = 3600;
            QString error;
            QVERIFY2(rig.session->startRecording(request, &error), qPrintable(error));
            rig.run(2.0);
            QVERIFY2(rig.session->stopRecording(&error), qPrintable(error));
            const storage::Recording r = storage::EdfReader().read(request.path);
            const storage::Channel *pressure = r.findChannel(QStringLiteral("SKS pressure"));
            QVERIFY(pressure);
            QVERIFY2(pressure->durationS() >= 2.0 && pressure->durationS() <= 3.0,
                     qPrintable(QStringLiteral("file %1: %2 s").arg(i).arg(pressure->durationS())));
            // Measured, not padded with a held value to the EMG's length.
            const auto [lo, hi] = std::minmax_element(pressure->samples.begin(), pressure->samples.end());
            QVERIFY2(*hi - *lo > 1.0, qPrintable(QStringLiteral("file %1: flat at %2 kPa").arg(i).arg(*lo)));
            for (const storage::Event &e : r.events)
                QVERIFY2(!e.text.startsWith(QStringLiteral("gap")), qPrintable(e.text));
        }
    }

    void testFrameLogHoldsEveryFrameTheHostSaw()
    {
        QTemporaryDir dir;
        FastRig rig;
        QVERIFY(rig.connect());
        const QString path = dir.filePath(QStringLiteral("frames.log"));
        QString error;
        QVERIFY2(rig.session->startFrameLog(path, &error), qPrintable(error));
        rig.run(1.0);
        QVERIFY(rig.session->stopFrameLog(&error));
        QVERIFY(!rig.session->startFrameLog(path, &error)); // never overwrites
        QVERIFY(error.contains(path));
        QFile f(path);
        QVERIFY(f.open(QIODevice::ReadOnly));
        int sks = 0, commands = 0, lines = 0;
        qint64 first = -1, last = -1;
        while (!f.atEnd()) {
            const auto line = runtime::parseCandumpLine(f.readLine(), &error);
            QVERIFY2(line, qPrintable(error));
            ++lines;
            sks += line->frame.frameId() == 0x110 ? 1 : 0;
            commands += line->frame.frameId() == 0x100 ? 1 : 0;
            first = first < 0 ? line->epochUs : first;
            last = line->epochUs;
        }
        QVERIFY(sks >= 499 && sks <= 502); // 500 Hz for 1 s of simulated time
        QVERIFY(commands >= sks);
        QVERIFY(last - first >= 990'000 && last - first <= 1'010'000); // in session time
        QCOMPARE(rig.session->status().frameLogDropped, std::uint64_t(0));
    }

    void testStatusSaysWhatRealTimeTheLinkThreadGot()
    {
#if defined(__SANITIZE_ADDRESS__) || defined(__SANITIZE_THREAD__)
        QSKIP("the grant locks memory: not under a sanitizer's shadow memory");
#endif
        // A session on a plain bus, as on hardware: its link thread asks at connect.
        runtime::SessionOptions o;
        o.connection = QStringLiteral("inprocess:") + devices::InProcessCanBus::uniqueName();
        auto session = std::make_unique<runtime::SuitSession>(o);
        QString error;
        QVERIFY2(session->connectSuit(&error), qPrintable(error));
        const runtime::RealTimeGrant g = session->status().realTime;
        session->disconnectSuit();
        QVERIFY(g.requested);
        if (g.granted) {
            QCOMPARE(g.policy, QStringLiteral("SCHED_FIFO"));
            QCOMPARE(g.priority, 50);
            QVERIFY2(g.memoryLocked, qPrintable(g.reason));
        } else {
            QVERIFY(!g.reason.isEmpty()); // the refusal in words
        }

        o.realTimeScheduling = false;
        session = std::make_unique<runtime::SuitSession>(o);
        QVERIFY2(session->connectSuit(&error), qPrintable(error));
        QVERIFY(!session->status().realTime.requested);
        QCOMPARE(session->status().realTime.reason, QStringLiteral("not requested"));
    }

    void testStalledLiveConsumerLeavesControlUnchanged()
    {
        // Real time: the GUI side stops draining the live ring for 60 s. Control goes on with the
        // same reaction time; the live ring drops its oldest samples instead of growing.
        sim::SimClock clock(sim::SimClock::Mode::RealTime);
        sim::SimulatedSuitConfig c;
        sim::SimulatedSuit suit(c, clock);
        devices::LiveSignals live;
        runtime::SessionOptions o;
        o.peer = &suit;
        o.time = &clock;
        o.live = &live;
        o.realTimeScheduling = false; // tests share the machine; tst_realtimescheduling covers it
        runtime::SuitSession session(o);
        QString error;
        QVERIFY2(session.connectSuit(&error), qPrintable(error));
        std::vector<devices::LiveSample> drained;
        const auto phase = [&](int ms, bool drain) {
            QElapsedTimer t;
            t.start();
            while (t.elapsed() < ms) {
                QTest::qWait(16);
                if (drain) {
                    drained.clear();
                    live.pressureKpa.drainInto(drained);
                }
            }
        };
        phase(1000, true);
        const runtime::LatencyHistogram warm = session.latency();
        phase(4000, true);
        const runtime::LatencyHistogram draining = session.latency();
        phase(60000, false);
        const runtime::LatencyHistogram stalled = session.latency();
        const auto p99 = [](runtime::LatencyHistogram later, const runtime::LatencyHistogram &earlier) {
            later.subtract(earlier);
            return later.percentileUs(0.99);
        };
        const std::int64_t p99Draining = p99(draining, warm);
        const std::int64_t p99Stalled = p99(stalled, draining);
        qInfo("reaction p99: %lld us while the live view drains, %lld us while it is stalled 60 s",
              static_cast<long long>(p99Draining), static_cast<long long>(p99Stalled));
        QVERIFY(stalled.count() - draining.count() > 25000); // 500 Hz kept up for 60 s
        // Loose bounds: the tests run beside others (and under the sanitizers); the figures are
        // printed above for the record. A consumer on the control path would cost milliseconds.
        QVERIFY2(p99Stalled <= std::max<std::int64_t>(3 * p99Draining, p99Draining + 500),
                 qPrintable(QStringLiteral("%1 vs %2").arg(p99Stalled).arg(p99Draining)));
        // Nothing piled up elsewhere: the ring holds the stall (or its newest 65 536 samples, the
        // drop-oldest case tst_livesignalbuffer pins), up to the sample just taken.
        const std::uint64_t pushed = live.pressureKpa.pushedCount();
        drained.clear();
        live.pressureKpa.drainInto(drained);
        QVERIFY(!drained.empty() && drained.size() <= 65536);
        QVERIFY(drained.size() + live.pressureKpa.droppedForConsumer() >= std::size_t(25000));
        QVERIFY(live.pressureKpa.pushedCount() - pushed < 50);
        const double behindS = double(clock.nowUs()) * 1e-6 - drained.back().timeS;
        QVERIFY2(behindS < 0.5, qPrintable(QString::number(behindS)));
        session.pollEvents();
        qInfo("host stalls: %llu", static_cast<unsigned long long>(session.status().hostStalls));
        for (const runtime::SessionFault &f : session.faults())
            qWarning("fault %s at %.3f s: value %g, limit %g", qPrintable(f.code), double(f.atUs) * 1e-6,
                     f.record.value, f.record.limit);
        QCOMPARE(int(session.faults().size()), 0);
    }
};

QTEST_GUILESS_MAIN(TestSuitSession)
#include "tst_suitsession.moc"
