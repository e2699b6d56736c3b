// The closed loop: simulated suit <-> private in-process bus <-> suit session (link, controller,
// recorder), in fast mode.
// Assistance lowers LES activation and EMG as an emergent result; every injected fault is
// detected and ends with the actuator holding; the run records a readable EDF+ file.
#include "core/storage/EdfReader.h"
#include "devices/sim/ClosedLoopRun.h"

#include <QCoreApplication>
#include <QTemporaryDir>
#include <QtTest>

using namespace sare;
using namespace sare::sim;

Q_DECLARE_METATYPE(sare::sim::FaultKind)

namespace {
ClosedLoopOptions optionsFor(Scenario scenario, double seconds)
{
    ClosedLoopOptions o;
    o.scenario = scenario;
    o.durationS = seconds;
    o.subjectSeed = 3;
    return o;
}

bool everEntered(const ClosedLoopResult &r, control::ControllerState state)
{
    for (const auto &t : r.transitions)
        if (t.to == state)
            return true;
    return false;
}
} // namespace

class TestClosedLoop : public QObject {
    Q_OBJECT
private slots:
    void testAssistedRunLowersActivationAndEmg_data()
    {
        QTest::addColumn<bool>("loaded");
        QTest::newRow("loaded") << true;
    }

    void testAssistedRunLowersActivationAndEmg()
    {
        QFETCH(bool, loaded);
        const double seconds = 5.0; // one lift (1.0-4.4 s)
        const ClosedLoopResult without = runClosedLoop(
            optionsFor(loaded ? Scenario::LoadedUnassisted : Scenario::UnloadedUnassisted, seconds));
        const ClosedLoopResult with = runClosedLoop(
            optionsFor(loaded ? Scenario::LoadedAssisted : Scenario::UnloadedAssisted, seconds));
        QCOMPARE(without.lifts, 1);
        QCOMPARE(with.lifts, 1);
        // The release strategy: pressurised, released on flexion, re-pressurised upright.
        QVERIFY(everEntered(with, control::ControllerState::Assisting));
        QVERIFY(everEntered(with, control::ControllerState::Repressurising));
        QVERIFY(!everEntered(with, control::ControllerState::Following));
        QVERIFY(!everEntered(with, control::ControllerState::Fault));
        QVERIFY(with.emg.peakAssistForceN > 0);
        QCOMPARE(without.emg.peakAssistForceN, 0.0);
        QVERIFY2(
            with.emg.meanActivation < without.emg.meanActivation,
            qPrintable(
                QStringLiteral("%1 vs %2").arg(with.emg.meanActivation).arg(without.emg.meanActivation)));
        QVERIFY(with.emg.meanLesForceN < without.emg.meanLesForceN);
        QVERIFY(with.emg.iemgVs < without.emg.iemgVs);
        QCOMPARE(with.hostFramesRejected, std::uint64_t(0));
        QCOMPARE(with.hostFramesReceived, with.suitFramesSent);
        QCOMPARE(with.stalls, std::int64_t(0));
    }

    void testLoadRaisesActivation()
    {
        const ClosedLoopResult unloaded = runClosedLoop(optionsFor(Scenario::UnloadedUnassisted, 3.0));
        const ClosedLoopResult loaded = runClosedLoop(optionsFor(Scenario::LoadedUnassisted, 3.0));
        QVERIFY(loaded.emg.peakActivation > unloaded.emg.peakActivation);
        QVERIFY(loaded.emg.iemgVs > unloaded.emg.iemgVs);
    }

    void testInjectedFaultIsDetectedAndActuatorHolds_data()
    {
        QTest::addColumn<FaultKind>("kind");
        QTest::addColumn<bool>("followBack");
        for (int i = 0; i < kFaultKindCount; ++i) {
            const auto kind = static_cast<FaultKind>(i);
            QTest::newRow(qPrintable(QStringLiteral("%1 follow-back").arg(QLatin1String(toString(kind)))))
                << kind << true;
            QTest::newRow(qPrintable(QStringLiteral("%1 release").arg(QLatin1String(toString(kind)))))
                << kind << false;
        }
    }

    void testInjectedFaultIsDetectedAndActuatorHolds()
    {
        QFETCH(FaultKind, kind);
        QFETCH(bool, followBack);
        // A pressurise (SafeState.h) needs up to 36.1 mm / 25 mm/s after detection before it holds.
        ClosedLoopOptions o = optionsFor(Scenario::LoadedAssisted, 3.6);
        o.armAtS = 0.2;
        o.firstLiftAtS = 0.3;
        if (followBack) {
            o.controller.assistStrategy = int(control::AssistStrategy::FollowBack);
            o.subjectModel = SubjectModel::legacy(); // its 1.5 s flexion: still following at 1.5 s
        }
        o.faults = {{kind, 1.5}}; // follow-back: flexion, the actuator is following; release: released
        const ClosedLoopResult r = runClosedLoop(o);
        QVERIFY(!r.transitions.empty());
        bool activeBefore = false;
        for (const auto &t : r.transitions)
            activeBefore |= t.to == (followBack ? control::ControllerState::Following
                                                : control::ControllerState::Assisting) &&
                            t.timeUs < 1'500'000;
        QVERIFY2(activeBefore, "the fault must hit an assisting suit");
        QCOMPARE(r.faults.size(), std::size_t(1));
        const FaultOutcome &f = r.faults.front();
        QVERIFY2(f.detected, toString(kind));
        // Simulated time: each fault's own timeout (at most 200 ms, frozen sensor) plus margin.
        QVERIFY2(f.detectedAfterMs >= 0 && f.detectedAfterMs < 300,
                 qPrintable(QString::number(f.detectedAfterMs)));
        QVERIFY2(f.actuatorHeld, toString(kind));
        QVERIFY(r.finalControllerState == control::ControllerState::Fault ||
                r.finalControllerState == control::ControllerState::EStop);
    }

    void testRecordsReadableEdfWithAnnotations()
    {
        QTemporaryDir dir;
        QVERIFY(dir.isValid());
        ClosedLoopOptions o = optionsFor(Scenario::UnloadedAssisted, 5.0);
        o.outPath = dir.filePath(QStringLiteral("run.edf"));
        o.faults = {{FaultKind::EStop, 4.6}};
        const ClosedLoopResult r = runClosedLoop(o);
        QCOMPARE(r.outPath, o.outPath);
        const storage::Recording rec = storage::EdfReader().read(o.outPath);
        const storage::Channel *emg = rec.findChannel(QStringLiteral("EMG 1"));
        const storage::Channel *pressure = rec.findChannel(QStringLiteral("SKS pressure"));
        QVERIFY(emg && pressure);
        QCOMPARE(emg->sampleRateHz, 10000.0);
        QVERIFY(emg->samples.size() >= 50000);
        QVERIFY(pressure->samples.size() >= 2500);
        QVERIFY(std::abs(pressure->samples[100] - 300.0) < 5.0);
        // Ground truth, so efficiency can be audited from the file.
        const storage::Channel *msam = rec.findChannel(QStringLiteral("MSAM force"));
        const storage::Channel *available = rec.findChannel(QStringLiteral("MSAM available"));
        const storage::Channel *les = rec.findChannel(QStringLiteral("LES force"));
        const storage::Channel *demand = rec.findChannel(QStringLiteral("LES demand"));
        const storage::Channel *passive = rec.findChannel(QStringLiteral("Passive moment"));
        QVERIFY(msam && available && les && demand && passive);
        QCOMPARE(les->sampleRateHz, 1000.0);
        QVERIFY(les->samples.size() >= 5000);
        double msamPeak = 0, passivePeak = 0, lesBelowDemand = 0;
        for (std::size_t i = 0; i < les->samples.size(); ++i) {
            msamPeak = std::max(msamPeak, msam->samples[i]);
            passivePeak = std::max(passivePeak, passive->samples[i]);
            QVERIFY(msam->samples[i] <= available->samples[i] + 0.05); // 16-bit steps
            lesBelowDemand = std::max(lesBelowDemand, les->samples[i] - demand->samples[i]);
        }
        QVERIFY2(msamPeak > 20.0, qPrintable(QString::number(msamPeak)));
        QVERIFY(passivePeak > 5.0);
        QVERIFY(lesBelowDemand < 0.1); // the assist never adds LES force
        QStringList texts;
        for (const auto &e : rec.events)
            texts << e.text;
        const QString all = texts.join(QLatin1Char('|'));
        QVERIFY2(all.contains(QStringLiteral("scenario start")), qPrintable(all));
        QVERIFY(all.contains(QStringLiteral("sim lift 1"))); // the simulated worker's own, its ground truth
        QVERIFY(all.contains(QStringLiteral("assist on")));
        QVERIFY(all.contains(QStringLiteral("inject estop")));
        QVERIFY(all.contains(QStringLiteral("fault e-stop")));
        QVERIFY(all.contains(QStringLiteral("scenario end")));
    }

    void testRefusesToOverwriteARecording()
    {
        QTemporaryDir dir;
        ClosedLoopOptions o = optionsFor(Scenario::UnloadedUnassisted, 1.0);
        o.outPath = dir.filePath(QStringLiteral("taken.edf"));
        QFile f(o.outPath);
        QVERIFY(f.open(QIODevice::WriteOnly));
        f.write("keep me");
        f.close();
        QVERIFY_THROWS_EXCEPTION(std::runtime_error, runClosedLoop(o));
        QVERIFY(f.open(QIODevice::ReadOnly));
        QCOMPARE(f.readAll(), QByteArray("keep me"));
    }
};

QTEST_GUILESS_MAIN(TestClosedLoop)
#include "tst_closedloop.moc"
