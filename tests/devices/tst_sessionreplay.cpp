// What-if replay (docs/replay.md) on recordings made by the real closed loop: the simulated
// suit through a suit session into an EDF+ and a candump -L frame log. With the recorded
// parameters the replay must reproduce the recorded state changes within one frame period;
// under other parameters it must move the way the physics says.
#include "core/control/ControllerParameters.h"
#include "core/storage/EdfReader.h"
#include "devices/replay/LesForceEstimate.h"
#include "devices/replay/RecordedSessionFile.h"
#include "devices/replay/SessionReplay.h"
#include "devices/replay/TransitionComparison.h"
#include "devices/sim/ClosedLoopRun.h"

#include <QTemporaryDir>
#include <QtTest>

using namespace sare;
using namespace sare::replay;
using control::ControllerState;

namespace {

struct Recorded {
    RecordedSession edf;
    RecordedSession log;
    sim::ClosedLoopResult run;
};

Recorded record(const QTemporaryDir &dir, sim::Scenario scenario, double seconds,
                const std::vector<sim::ScheduledFault> &faults = {},
                const control::ControllerSettings &settings = {}, const QString &name = QStringLiteral("run"))
{
    sim::ClosedLoopOptions o;
    o.scenario = scenario;
    o.durationS = seconds;
    o.subjectSeed = 4;
    o.faults = faults;
    o.controller = settings;
    o.outPath = dir.filePath(name + QStringLiteral(".edf"));
    o.frameLogPath = dir.filePath(name + QStringLiteral(".log"));
    Recorded r;
    r.run = sim::runClosedLoop(o);
    r.edf = readRecordedSession(o.outPath);
    r.log = readRecordedSession(o.frameLogPath);
    return r;
}

ReplayResult replayRecorded(const RecordedSession &s)
{
    ReplayOptions options;
    options.applyRecordedChanges = true;
    return replaySession(s, control::ControllerParameters::toSettings(s.parameters), options);
}

ReplayResult replayWith(const RecordedSession &s, const QString &key, double value)
{
    control::ParameterValues v = s.parameters;
    v.insert(key, value);
    return replaySession(s, control::ControllerParameters::toSettings(v));
}

QString describe(const TransitionComparison &c)
{
    QStringList out;
    for (const TransitionPair &p : c.pairs)
        if (!p.within)
            out << QStringLiteral("%1->%2 at %3 ms: %4")
                       .arg(control::toString(p.recorded.from), control::toString(p.recorded.to))
                       .arg(p.recorded.timeUs / 1000)
                       .arg(p.replayed ? QStringLiteral("%1 ms off").arg(p.offsetMs)
                                       : QStringLiteral("missing"));
    for (const RecordedStateChange &x : c.extra)
        out << QStringLiteral("extra %1->%2 at %3 ms")
                   .arg(control::toString(x.from), control::toString(x.to))
                   .arg(x.timeUs / 1000);
    return out.join(QStringLiteral("; "));
}

} // namespace

class TestSessionReplay : public QObject {
    Q_OBJECT
private slots:
    void testRecordedParametersReproduceTheRecording_data();
    void testRecordedParametersReproduceTheRecording();
    void testParametersAreReadBackFromTheRecording();
    void testAFaultNoSignalCarriesIsReportedNotInvented();
    void testLowerActivationPressureActivatesLaterAndAssistsLess();
    void testSlowerReleaseLeavesTheStrokeUpAndTheForceDown();
    void testFrameLogReplaysTheSameLiftsAsTheEdf();
    void testForcesAgreeWithTheSimulatorsTruth();
};

// The simulator writes its own MSAM and LES forces beside the signals (truth channels): the
// replay's eq. 2 force from the replayed stroke, and its eq. 1 LES force from the recorded strain
// alone, must come out near them, lift by lift, for the subject that was simulated.
void TestSessionReplay::testForcesAgreeWithTheSimulatorsTruth()
{
    QTemporaryDir dir;
    const Recorded r = record(dir, sim::Scenario::LoadedAssisted, 16.0);
    const storage::Recording truth = storage::EdfReader().read(dir.filePath(QStringLiteral("run.edf")));
    const storage::Channel *msam = truth.findChannel(QStringLiteral("MSAM force"));
    const storage::Channel *les = truth.findChannel(QStringLiteral("LES force"));
    const storage::Channel *demand = truth.findChannel(QStringLiteral("LES demand"));
    QVERIFY(msam && les && demand);
    const sim::SubjectProfile profile = sim::SubjectProfile::fromSeed(4);
    const LesForceEstimate estimate(sim::SubjectModel().individual(4),
                                    {profile.bodyMassKg, profile.heightM, 5.0}, r.edf.sensorHeightMm,
                                    r.edf.sensorLengthMm);
    ReplayOptions options;
    options.les = &estimate;
    const ReplayResult replayed =
        replaySession(r.edf, control::ControllerParameters::toSettings(r.edf.parameters), options);
    const auto peakIn = [](const storage::Channel &c, double from, double to) {
        double peak = 0.0;
        for (std::size_t i = std::size_t(std::max(0.0, from * c.sampleRateHz));
             i < c.samples.size() && double(i) / c.sampleRateHz <= to; ++i)
            peak = std::max(peak, c.samples[i]);
        return peak;
    };
    QVERIFY(replayed.lifts.size() >= 3);
    for (const ReplayLift &l : replayed.lifts) {
        QVERIFY(l.les);
        const double msamTruth = peakIn(*msam, l.startS, l.endS);
        const double lesTruth = peakIn(*les, l.startS, l.endS);
        const double demandTruth = peakIn(*demand, l.startS, l.endS);
        const QByteArray what =
            QStringLiteral("lift %1: MSAM %2 vs %3 N, LES %4 vs %5 N, unassisted %6 vs %7 N")
                .arg(l.index)
                .arg(l.peakMsamForceN)
                .arg(msamTruth)
                .arg(l.les->peakN)
                .arg(lesTruth)
                .arg(l.les->peakUnassistedN)
                .arg(demandTruth)
                .toUtf8();
        // Measured: MSAM within 2.5 %, LES within 4 % (the SKS's noise and its sensor model lie
        // between the back's strain and the recorded one; the hip comes from the model's stoop).
        QVERIFY2(std::abs(l.peakMsamForceN - msamTruth) <= 0.05 * msamTruth, what.constData());
        QVERIFY2(std::abs(l.les->peakN - lesTruth) <= 0.06 * lesTruth, what.constData());
        QVERIFY2(std::abs(l.les->peakUnassistedN - demandTruth) <= 0.06 * demandTruth, what.constData());
        QVERIFY(l.les->peakN < l.les->peakUnassistedN); // the assist takes part of the extensor moment
    }
}

void TestSessionReplay::testRecordedParametersReproduceTheRecording_data()
{
    QTest::addColumn<int>("scenario");
    QTest::addColumn<QString>("fault");
    QTest::addColumn<int>("strategy");
    QTest::addColumn<int>("changes"); // at least this many recorded state changes
    QTest::newRow("loaded-assisted") << int(sim::Scenario::LoadedAssisted) << QString() << 0 << 10;
    QTest::newRow("unloaded-assisted") << int(sim::Scenario::UnloadedAssisted) << QString() << 0 << 10;
    // Armed as a sham: pressurised and never released, so a replay armed to assist would not pass.
    QTest::newRow("loaded-sham") << int(sim::Scenario::LoadedSham) << QString() << 0 << 2;
    QTest::newRow("follow-the-back") << int(sim::Scenario::LoadedAssisted) << QString() << 1 << 8;
    // Faults the SKS pressure itself carries: the replayed controller raises them too.
    QTest::newRow("sensor-out-of-range")
        << int(sim::Scenario::LoadedAssisted) << "sensor-out-of-range@9.2" << 0 << 6;
    QTest::newRow("sensor-frozen") << int(sim::Scenario::LoadedAssisted) << "sensor-frozen@6.3" << 0 << 5;
    // An E-stop is an action the replay re-enacts at its recorded time.
    QTest::newRow("e-stop") << int(sim::Scenario::LoadedAssisted) << "estop@7.1" << 0 << 5;
}

void TestSessionReplay::testRecordedParametersReproduceTheRecording()
{
    QFETCH(int, scenario);
    QFETCH(QString, fault);
    QFETCH(int, strategy);
    QFETCH(int, changes);
    QTemporaryDir dir;
    QVERIFY(dir.isValid());
    std::vector<sim::ScheduledFault> faults;
    if (!fault.isEmpty())
        faults.push_back(sim::parseScheduledFault(fault));
    control::ControllerSettings settings;
    settings.assistStrategy = strategy;
    const Recorded r = record(dir, sim::Scenario(scenario), 14.0, faults, settings);
    QVERIFY2(r.edf.states.size() >= std::size_t(changes), qPrintable(QString::number(r.edf.states.size())));
    QVERIFY(r.edf.statesExact);
    QCOMPARE(r.edf.framePeriodS, 0.002);
    const ReplayResult replayed = replayRecorded(r.edf);
    const TransitionComparison c =
        compareTransitions(r.edf.states, replayed.stateChanges, r.edf.framePeriodS);
    QVERIFY2(c.reproduced(), qPrintable(describe(c)));
    QVERIFY(c.maxOffsetMs <= 2.0);
    if (!fault.isEmpty()) {
        bool halted = false;
        for (const RecordedStateChange &x : replayed.stateChanges)
            halted |= x.to == ControllerState::Fault || x.to == ControllerState::EStop;
        QVERIFY(halted);
    }
}

void TestSessionReplay::testParametersAreReadBackFromTheRecording()
{
    QTemporaryDir dir;
    control::ControllerSettings settings;
    settings.activationPressureKpa = 268.5;
    settings.releaseSpeedMmPerS = 61.25;
    const Recorded r = record(dir, sim::Scenario::LoadedAssisted, 3.0, {}, settings);
    QCOMPARE(r.edf.parametersSource, QStringLiteral("recorded in the file"));
    QCOMPARE(r.edf.parameters.value(QStringLiteral("activation_pressure_kpa")), 268.5);
    QCOMPARE(r.edf.parameters.value(QStringLiteral("release_speed_mm_per_s")), 61.25);
    QCOMPARE(r.edf.parameters.size(), control::ControllerParameters::settingKeys().size());
    QCOMPARE(r.edf.scenario, QStringLiteral("loaded-assisted"));
    // A frame log has no room for them: defaults, and the reader says so.
    QVERIFY(r.log.parametersSource.startsWith(QStringLiteral("defaults")));
}

void TestSessionReplay::testAFaultNoSignalCarriesIsReportedNotInvented()
{
    QTemporaryDir dir;
    const Recorded r =
        record(dir, sim::Scenario::LoadedAssisted, 10.0, {sim::parseScheduledFault("actuator-fault@6")});
    const ReplayResult replayed = replayRecorded(r.edf);
    // The replay has no actuator fault bits to raise it from: it says so and disarms there,
    // and the comparison does not pass it off as reproduced.
    QVERIFY(std::any_of(replayed.notes.begin(), replayed.notes.end(), [](const QString &n) {
        return n.contains(QLatin1String("no recorded signal carries"));
    }));
    for (const RecordedStateChange &x : replayed.stateChanges)
        QVERIFY(x.to != ControllerState::Fault);
    QVERIFY(!compareTransitions(r.edf.states, replayed.stateChanges, r.edf.framePeriodS).reproduced());
}

void TestSessionReplay::testLowerActivationPressureActivatesLaterAndAssistsLess()
{
    QTemporaryDir dir;
    const Recorded r = record(dir, sim::Scenario::LoadedAssisted, 16.0);
    const ReplayResult base = replayRecorded(r.edf);
    const double activation = r.edf.parameters.value(QStringLiteral("activation_pressure_kpa"));
    const ReplayResult lower =
        replayWith(r.edf, QStringLiteral("activation_pressure_kpa"), activation - 40.0);
    QCOMPARE(base.lifts.size(), std::size_t(r.run.lifts));
    QCOMPARE(lower.lifts.size(), base.lifts.size());
    QVERIFY(base.lifts.size() >= 3);
    for (std::size_t i = 0; i < base.lifts.size(); ++i) {
        const ReplayLift &a = base.lifts[i], &b = lower.lifts[i];
        QCOMPARE(b.startS, a.startS); // the same lifts: cut from the recorded strain
        QVERIFY(a.activationS && b.activationS && a.releaseS && b.releaseS);
        // SKS pressure falls as the back flexes: a lower threshold is crossed deeper in the lift.
        QVERIFY2(*b.activationS > *a.activationS + 0.05, qPrintable(QString::number(i)));
        QVERIFY(*b.releaseS < *a.releaseS);
        QVERIFY(b.assistingS < a.assistingS);
    }
}

void TestSessionReplay::testSlowerReleaseLeavesTheStrokeUpAndTheForceDown()
{
    QTemporaryDir dir;
    const Recorded r = record(dir, sim::Scenario::LoadedAssisted, 12.0);
    const ReplayResult base = replayRecorded(r.edf);
    const ReplayResult slow = replayWith(r.edf, QStringLiteral("release_speed_mm_per_s"), 8.0);
    QCOMPARE(slow.lifts.size(), base.lifts.size());
    for (std::size_t i = 1; i < base.lifts.size(); ++i) { // the first lift starts re-pressurised anyway
        // Eq. 2: fluid left in the syringes lets the MSAM lengthen freely, so less of the back's
        // elongation stretches it.
        QVERIFY(slow.lifts[i].minStrokeMm > base.lifts[i].minStrokeMm + 5.0);
        QVERIFY(slow.lifts[i].peakMsamForceN < base.lifts[i].peakMsamForceN);
    }
}

void TestSessionReplay::testFrameLogReplaysTheSameLiftsAsTheEdf()
{
    QTemporaryDir dir;
    const Recorded r = record(dir, sim::Scenario::LoadedAssisted, 12.0);
    QVERIFY(!r.log.statesExact);
    QVERIFY(std::abs(double(r.log.pressure.size()) - double(r.edf.pressure.size())) < 10);
    const ReplayResult fromLog = replayRecorded(r.log);
    const ReplayResult fromEdf = replayRecorded(r.edf);
    const TransitionComparison c = compareWithRecording(r.log, fromLog);
    QCOMPARE(c.toleranceMs, 102.0);
    // The log also holds every command the host sent: the replay sends the same ones, bit for bit
    // as the frame carries them, at the same instants.
    const CommandComparison commands = compareCommands(r.log.commands, fromLog.commands);
    QVERIFY(commands.compared + 2 >= r.log.commands.size());
    QVERIFY(commands.compared > 5000);
    QCOMPARE(commands.identical, commands.compared);
    QVERIFY2(c.reproduced(), qPrintable(describe(c)));
    QCOMPARE(fromLog.lifts.size(), fromEdf.lifts.size());
    for (std::size_t i = 0; i < fromLog.lifts.size(); ++i) {
        QVERIFY(fromLog.lifts[i].activationS && fromEdf.lifts[i].activationS);
        QVERIFY(std::abs(*fromLog.lifts[i].activationS - *fromEdf.lifts[i].activationS) <= 0.0021);
    }
}

QTEST_GUILESS_MAIN(TestSessionReplay)
#include "tst_sessionreplay.moc"
