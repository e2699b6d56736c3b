// TrialRunner driven by a synthetic subject who stoops on each cue: the full
// protocol's sequence of actions, pause, abort, repeat, invalid lifts, the
// Latin-square order, resuming at a later scenario, and refused commands.
#include "TrialDriver.h"

#include "core/trial/TrialRunner.h"

#include <QtTest>

using namespace sare::trial;
using sare::trial::test::TrialDriver;

namespace {

TrialProtocol smallProtocol()
{
    TrialProtocol p;
    p.name = QStringLiteral("test");
    p.scenarios = {kAllScenarios.begin(), kAllScenarios.end()};
    p.liftsPerScenario = 3;
    p.cadenceS = 4.0;
    p.restS = 5.0;
    p.relaxationS = 10.0;
    p.baselineS = 2.0;
    p.countdownS = 3.0;
    return p;
}

TrialRunnerOptions autoOptions()
{
    TrialRunnerOptions o;
    o.subject = QStringLiteral("S07");
    o.autoProceed = true;
    return o;
}

// "kind:text" of every action, for comparing sequences.
QStringList actionTrace(const std::vector<TrialEvent> &events)
{
    QStringList out;
    for (const TrialEvent &e : events)
        if (isAction(e.kind) && e.kind != TrialEventKind::Annotate)
            out << trialEventKindName(e.kind) + (e.text.isEmpty() ? QString() : QStringLiteral(":") + e.text);
    return out;
}

double firstTimeOf(const std::vector<TrialEvent> &events, TrialEventKind kind, const QString &text = {})
{
    for (const TrialEvent &e : events)
        if (e.kind == kind && (text.isEmpty() || e.text == text))
            return e.timeS;
    return -1.0;
}

} // namespace

class TestTrialRunner : public QObject {
    Q_OBJECT

private slots:
    void testFullProtocolSequence()
    {
        TrialRunner runner(smallProtocol(), autoOptions());
        TrialDriver d(runner);
        d.start();
        QCOMPARE(runner.phase(), TrialPhase::Relaxation);
        d.runUntil(1000.0);
        QCOMPARE(runner.phase(), TrialPhase::Finished);
        const QStringList expected{
            "start-recording:S07-baseline",
            "stop-recording:S07-baseline",
            "disarm-assistance",
            "start-recording:S07-unloaded-unassisted-1",
            "stop-recording:S07-unloaded-unassisted-1",
            "disarm-assistance",
            "start-recording:S07-loaded-unassisted-1",
            "stop-recording:S07-loaded-unassisted-1",
            "arm-assistance",
            "start-recording:S07-unloaded-assisted-1",
            "stop-recording:S07-unloaded-assisted-1",
            "disarm-assistance",
            "arm-assistance",
            "start-recording:S07-loaded-assisted-1",
            "stop-recording:S07-loaded-assisted-1",
            "disarm-assistance",
        };
        QCOMPARE(actionTrace(d.events), expected);
        QCOMPARE(d.count(TrialEventKind::Cue), 12);
        QCOMPARE(d.count(TrialEventKind::LiftCounted), 12);

        // Relaxation 10 s, then the 2 s baseline.
        QVERIFY(std::fabs(firstTimeOf(d.events, TrialEventKind::StartRecording) - 10.0) < 0.02);
        QVERIFY(std::fabs(firstTimeOf(d.events, TrialEventKind::StopRecording) - 12.0) < 0.02);
        // The first cue 3 s (countdown) after the scenario's recording starts, then every 4 s.
        std::vector<double> cues;
        for (const TrialEvent &e : d.events)
            if (e.kind == TrialEventKind::Cue && e.scenario == TrialScenario::UnloadedUnassisted)
                cues.push_back(e.timeS);
        QCOMPARE(cues.size(), std::size_t(3));
        const double recStart = firstTimeOf(d.events, TrialEventKind::StartRecording,
                                            QStringLiteral("S07-unloaded-unassisted-1"));
        QVERIFY(std::fabs(cues[0] - recStart - 3.0) < 0.02);
        QVERIFY(std::fabs(cues[1] - cues[0] - 4.0) < 0.02);
        QVERIFY(std::fabs(cues[2] - cues[1] - 4.0) < 0.02);
        // Rest of 5 s between scenarios.
        const double stop1 =
            firstTimeOf(d.events, TrialEventKind::StopRecording, QStringLiteral("S07-unloaded-unassisted-1"));
        const double start2 =
            firstTimeOf(d.events, TrialEventKind::StartRecording, QStringLiteral("S07-loaded-unassisted-1"));
        QVERIFY(std::fabs(start2 - stop1 - 5.0) < 0.05);

        const TrialRecord &r = runner.record();
        QVERIFY(r.finished && !r.aborted);
        QCOMPARE(r.runs.size(), std::size_t(4));
        for (const ScenarioRun &run : r.runs) {
            QCOMPARE(run.outcome, RunOutcome::Completed);
            QCOMPARE(run.validLifts(), 3);
            // Counted lifts are the subject's stoops, in recording time.
            const auto windows = run.validLiftWindows();
            QCOMPARE(windows.size(), std::size_t(3));
            for (std::size_t i = 0; i < windows.size(); ++i) {
                QVERIFY(windows[i].startS > 3.0 + 4.0 * double(i));
                QVERIFY(windows[i].durationS() > 2.0 && windows[i].durationS() < 3.4);
                QVERIFY(run.lifts[i].peakStrainPct > 17.0);
            }
        }
        QCOMPARE(r.order, smallProtocol().scenarios);
    }

    void testManualProceedWaitsInInstructions()
    {
        TrialProtocol p = smallProtocol();
        p.relaxationS = 0.0;
        p.baselineS = 0.0;
        TrialRunnerOptions o = autoOptions();
        o.autoProceed = false;
        TrialRunner runner(p, o);
        TrialDriver d(runner);
        d.start();
        QCOMPARE(runner.phase(), TrialPhase::Instructions);
        d.runUntil(30.0);
        QCOMPARE(runner.phase(), TrialPhase::Instructions);
        QCOMPARE(d.count(TrialEventKind::StartRecording), 0);
        d.take(runner.proceed());
        QCOMPARE(runner.phase(), TrialPhase::Countdown);
        QVERIFY(runner.remainingS() > 2.9);
        d.runUntil(31.5);
        QVERIFY(runner.remainingS() < 1.6 && runner.remainingS() > 1.4);
    }

    void testABaselineThatMovesIsRefusedWithTheFittingWordsAndRecordedAgain()
    {
        TrialProtocol p = smallProtocol();
        p.relaxationS = 0.0;
        TrialRunner runner(p, autoOptions());
        TrialDriver d(runner);
        d.subject.followsCues = false;
        d.subject.jitterPct = 2.5; // swaying: SD ~1.2 % strain, ~5 kPa, over the Fitting screen's 1.5 kPa
        d.start();
        QCOMPARE(runner.phase(), TrialPhase::Baseline);
        d.runUntil(p.baselineS + 0.5, [&] { return d.count(TrialEventKind::BaselineRefused) > 0; });
        QCOMPARE(runner.phase(), TrialPhase::Baseline); // not recorded silently: captured again
        QCOMPARE(runner.baselineAttempt(), 2);
        QCOMPARE(d.count(TrialEventKind::BaselineRefused), 1);
        const auto refused = std::find_if(d.events.begin(), d.events.end(), [](const TrialEvent &e) {
            return e.kind == TrialEventKind::BaselineRefused;
        });
        QVERIFY2(refused->text.startsWith(QStringLiteral("The worker was not still")),
                 qPrintable(refused->text));
        // The same words the Fitting screen uses for the same samples.
        sare::fitting::BaselineLimits limits;
        limits.durationS = p.baselineS;
        QVERIFY(refused->text.contains(QStringLiteral("%1 kPa allowed").arg(limits.maxSdKpa, 0, 'f', 2)));
        // Standing still, the next attempt is accepted into the same file, and the scenarios begin.
        d.subject.jitterPct = 0.1;
        d.runUntil(3 * p.baselineS, [&] { return runner.phase() != TrialPhase::Baseline; });
        QCOMPARE(runner.phase(), TrialPhase::Instructions);
        QCOMPARE(d.count(TrialEventKind::BaselineRefused), 1);
        QCOMPARE(d.count(TrialEventKind::StartRecording), 1);
        QCOMPARE(d.count(TrialEventKind::StopRecording), 1);
    }

    void testJitterWithoutStoopsCountsNothingAndTimesOut()
    {
        TrialProtocol p = smallProtocol();
        p.relaxationS = 0.0;
        p.baselineS = 0.0; // a subject this restless never gives a still baseline (see the baseline test)
        p.scenarios = {TrialScenario::UnloadedUnassisted};
        TrialRunner runner(p, autoOptions());
        TrialDriver d(runner);
        d.subject.followsCues = false;
        d.subject.jitterPct = 2.5; // crosses the 3 % threshold, never reaches 8 %
        d.start();
        d.runUntil(1000.0);
        QCOMPARE(runner.phase(), TrialPhase::Finished);
        QCOMPARE(d.count(TrialEventKind::LiftCounted), 0);
        const ScenarioRun &run = runner.record().runs.front();
        QCOMPARE(run.outcome, RunOutcome::Incomplete);
        QVERIFY(run.note.contains(QStringLiteral("0 of 3")));
        // Missed cues are cued again at the cadence until the timeout.
        QCOMPARE(d.count(TrialEventKind::Cue), int(p.liftingTimeoutS() / p.cadenceS));
    }

    void testPauseFreezesTimersAndDisarms()
    {
        TrialProtocol p = smallProtocol();
        p.relaxationS = 0.0;
        p.baselineS = 0.0;
        p.scenarios = {TrialScenario::LoadedAssisted, TrialScenario::UnloadedUnassisted};
        TrialRunner runner(p, autoOptions());
        TrialDriver d(runner);
        d.start();
        // Into lifting, after the first lift is counted.
        d.runUntil(100.0, [&] { return d.count(TrialEventKind::LiftCounted) == 1; });
        QCOMPARE(runner.phase(), TrialPhase::Lifting);
        const int cuesBefore = d.count(TrialEventKind::Cue);
        d.events.clear();
        d.take(runner.pause());
        QVERIFY(runner.paused());
        QCOMPARE(actionTrace(d.events), QStringList{"disarm-assistance"});
        // The subject keeps stooping while paused: nothing is cued or counted.
        d.subject.liftStarts.push_back(d.nowS + 1.0);
        d.runUntil(d.nowS + 30.0);
        QCOMPARE(d.count(TrialEventKind::Cue), 0);
        QCOMPARE(d.count(TrialEventKind::LiftCounted), 0);
        QCOMPARE(runner.phase(), TrialPhase::Lifting);
        QVERIFY_THROWS_EXCEPTION(TrialCommandError, runner.pause());
        d.take(runner.resume());
        QCOMPARE(actionTrace(d.events), (QStringList{"disarm-assistance", "arm-assistance"}));
        d.runUntil(1000.0, [&] { return runner.phase() == TrialPhase::Rest; });
        QCOMPARE(runner.record().runs.front().outcome, RunOutcome::Completed);
        QCOMPARE(runner.record().runs.front().validLifts(), 3);
        QVERIFY(cuesBefore + d.count(TrialEventKind::Cue) >= 3);
        // The rest timer stands still while paused.
        d.runUntil(d.nowS + 1.0);
        d.take(runner.pause());
        const double left = runner.remainingS();
        d.runUntil(d.nowS + 60.0);
        QCOMPARE(runner.phase(), TrialPhase::Rest);
        QCOMPARE(runner.remainingS(), left);
        d.take(runner.resume());
        d.runUntil(1000.0);
        QCOMPARE(runner.phase(), TrialPhase::Finished);
        QVERIFY_THROWS_EXCEPTION(TrialCommandError, runner.resume());
    }

    void testAbortKeepsWhatWasRecorded()
    {
        TrialProtocol p = smallProtocol();
        p.relaxationS = 0.0;
        TrialRunner runner(p, autoOptions());
        TrialDriver d(runner);
        d.start();
        // Abort during the third scenario (assisted), after its second lift.
        d.runUntil(1000.0, [&] {
            return runner.currentScenario() == TrialScenario::UnloadedAssisted && runner.validLifts() == 2;
        });
        d.events.clear();
        d.take(runner.abort(QStringLiteral("subject reports discomfort")));
        QCOMPARE(runner.phase(), TrialPhase::Aborted);
        QCOMPARE(actionTrace(d.events),
                 (QStringList{"stop-recording:S07-unloaded-assisted-1", "disarm-assistance"}));
        QVERIFY(d.events.front().text.contains(QStringLiteral("subject reports discomfort")));
        const TrialRecord &r = runner.record();
        QVERIFY(r.aborted && !r.finished);
        QCOMPARE(r.abortReason, QStringLiteral("subject reports discomfort"));
        QCOMPARE(r.runs.size(), std::size_t(3));
        QCOMPARE(r.runs[0].outcome, RunOutcome::Completed);
        QCOMPARE(r.runs[1].outcome, RunOutcome::Completed);
        QCOMPARE(r.runs[2].outcome, RunOutcome::Aborted);
        QCOMPARE(r.runs[2].validLifts(), 2);
        QVERIFY(r.runs[2].recordingEndS > r.runs[2].recordingStartS);
        QVERIFY(runner.step(d.nowS + 1.0, 0.0).empty());
        QVERIFY_THROWS_EXCEPTION(TrialCommandError, runner.abort(QStringLiteral("again")));
    }

    void testAbortDuringBaselineStopsItsRecording()
    {
        TrialProtocol p = smallProtocol();
        p.relaxationS = 0.0;
        TrialRunner runner(p, autoOptions());
        TrialDriver d(runner);
        d.start();
        QCOMPARE(runner.phase(), TrialPhase::Baseline);
        d.events.clear();
        d.take(runner.abort(QStringLiteral("electrode off")));
        QCOMPARE(actionTrace(d.events), (QStringList{"stop-recording:S07-baseline", "disarm-assistance"}));
        QVERIFY(runner.record().runs.empty());
    }

    void testRepeatDuringLiftingStartsANewRun()
    {
        TrialProtocol p = smallProtocol();
        p.relaxationS = 0.0;
        p.baselineS = 0.0;
        p.scenarios = {TrialScenario::LoadedAssisted, TrialScenario::LoadedUnassisted};
        TrialRunner runner(p, autoOptions());
        TrialDriver d(runner);
        d.start();
        d.runUntil(100.0, [&] { return runner.validLifts() == 2; });
        d.events.clear();
        d.take(runner.repeatScenario(QStringLiteral("belt slipped")));
        QCOMPARE(runner.phase(), TrialPhase::Instructions);
        QCOMPARE(actionTrace(d.events), (QStringList{"stop-recording:S07-loaded-assisted-1",
                                                     "disarm-assistance", "arm-assistance"}));
        d.runUntil(1000.0);
        QCOMPARE(runner.phase(), TrialPhase::Finished);
        const TrialRecord &r = runner.record();
        QCOMPARE(r.runs.size(), std::size_t(3));
        QCOMPARE(r.runs[0].outcome, RunOutcome::Repeated);
        QCOMPARE(r.runs[0].note, QStringLiteral("belt slipped"));
        QCOMPARE(r.runs[0].validLifts(), 2);
        QCOMPARE(r.runs[1].attempt, 2);
        QCOMPARE(r.runs[1].recordingName, QStringLiteral("S07-loaded-assisted-2"));
        QCOMPARE(r.resultRun(TrialScenario::LoadedAssisted), &r.runs[1]);
        QCOMPARE(r.resultRun(TrialScenario::LoadedUnassisted), &r.runs[2]);
        QCOMPARE(r.resultRun(TrialScenario::UnloadedAssisted), nullptr);
    }

    void testRepeatDuringRestRunsTheFinishedScenarioAgain()
    {
        TrialProtocol p = smallProtocol();
        p.relaxationS = 0.0;
        p.baselineS = 0.0;
        p.scenarios = {TrialScenario::UnloadedUnassisted, TrialScenario::LoadedUnassisted};
        TrialRunner runner(p, autoOptions());
        TrialDriver d(runner);
        d.start();
        d.runUntil(1000.0, [&] { return runner.phase() == TrialPhase::Rest; });
        QCOMPARE(runner.currentScenario(), TrialScenario::LoadedUnassisted);
        d.take(runner.repeatScenario(QStringLiteral("EMG lead loose")));
        QCOMPARE(runner.currentScenario(), TrialScenario::UnloadedUnassisted);
        d.runUntil(1000.0);
        const TrialRecord &r = runner.record();
        QCOMPARE(r.runs.size(), std::size_t(3));
        QCOMPARE(r.runs[0].outcome, RunOutcome::Repeated);
        QCOMPARE(r.runs[1].scenario, TrialScenario::UnloadedUnassisted);
        QCOMPARE(r.runs[1].attempt, 2);
        QCOMPARE(r.runs[2].scenario, TrialScenario::LoadedUnassisted);
    }

    void testInvalidLiftIsReplacedByAnExtraLift()
    {
        TrialProtocol p = smallProtocol();
        p.relaxationS = 0.0;
        p.baselineS = 0.0;
        p.scenarios = {TrialScenario::UnloadedUnassisted};
        TrialRunner runner(p, autoOptions());
        TrialDriver d(runner);
        d.start();
        d.runUntil(100.0, [&] { return d.count(TrialEventKind::LiftCounted) == 2; });
        d.take(runner.markLiftInvalid(2, QStringLiteral("knees bent (squat, not stoop)")));
        QCOMPARE(runner.validLifts(), 1);
        QVERIFY_THROWS_EXCEPTION(TrialCommandError, runner.markLiftInvalid(2, QStringLiteral("again")));
        QVERIFY_THROWS_EXCEPTION(TrialCommandError,
                                 runner.markLiftInvalid(9, QStringLiteral("no such lift")));
        QVERIFY_THROWS_EXCEPTION(TrialCommandError, runner.markLiftInvalid(1, QStringLiteral("  ")));
        d.runUntil(1000.0);
        QCOMPARE(runner.phase(), TrialPhase::Finished);
        const ScenarioRun &run = runner.record().runs.front();
        QCOMPARE(run.outcome, RunOutcome::Completed);
        QCOMPARE(run.lifts.size(), std::size_t(4));
        QCOMPARE(run.validLifts(), 3);
        QVERIFY(!run.lifts[1].valid);
        QCOMPARE(run.lifts[1].invalidReason, QStringLiteral("knees bent (squat, not stoop)"));
        QCOMPARE(run.validLiftWindows().size(), std::size_t(3));
        QCOMPARE(d.count(TrialEventKind::Cue), 4);
        QCOMPARE(d.count(TrialEventKind::LiftInvalidated), 1);
        // After the end a lift can still be marked invalid, with a reason.
        d.take(runner.markLiftInvalid(4, QStringLiteral("dropped the load")));
        QCOMPARE(runner.record().runs.front().validLifts(), 2);
    }

    void testALiftWithTheSuitInTheWrongStateIsInvalidAndCuedAgain()
    {
        TrialProtocol p = smallProtocol();
        p.relaxationS = 0.0;
        p.baselineS = 0.0;
        p.scenarios = {TrialScenario::UnloadedAssisted, TrialScenario::UnloadedUnassisted};
        TrialRunner runner(p, autoOptions());
        TrialDriver d(runner);
        // The controller refuses to arm through the second assisted lift (as it does while the
        // subject is bent), and stays armed into the first unassisted lift.
        d.onStep = [&](TrialDriver &drv) {
            const auto scenario = runner.currentScenario();
            if (!scenario || runner.phase() != TrialPhase::Lifting)
                return;
            const std::vector<double> &starts = drv.subject.liftStarts;
            const bool inLift =
                !starts.empty() && drv.nowS >= starts.back() && drv.nowS < starts.back() + drv.subject.liftS;
            const std::size_t liftsSoFar = runner.record().runs.back().lifts.size();
            bool assisting = isAssisted(*scenario);
            if (isAssisted(*scenario) && liftsSoFar == 1 && inLift)
                assisting = false;
            if (!isAssisted(*scenario) && liftsSoFar == 0 && inLift)
                assisting = true;
            runner.noteAssistance(drv.nowS, assisting);
        };
        d.start();
        d.runUntil(1000.0);
        QCOMPARE(runner.phase(), TrialPhase::Finished);
        const ScenarioRun &assisted = runner.record().runs.at(0);
        QCOMPARE(assisted.outcome, RunOutcome::Completed);
        QCOMPARE(assisted.lifts.size(), std::size_t(4));
        QCOMPARE(assisted.validLifts(), 3);
        QVERIFY(!assisted.lifts[1].valid);
        QCOMPARE(assisted.lifts[1].invalidReason,
                 QStringLiteral("the suit was not assisting during the lift"));
        const ScenarioRun &unassisted = runner.record().runs.at(1);
        QCOMPARE(unassisted.validLifts(), 3);
        QVERIFY(!unassisted.lifts[0].valid);
        QCOMPARE(unassisted.lifts[0].invalidReason,
                 QStringLiteral("the suit was assisting in an unassisted scenario"));
        QCOMPARE(d.count(TrialEventKind::LiftInvalidated), 2);
        QCOMPARE(d.count(TrialEventKind::Cue), 8); // one extra cue per invalid lift
    }

    void testLatinSquareOrderAndResume()
    {
        TrialProtocol p = smallProtocol();
        p.order = ScenarioOrder::LatinSquare;
        p.relaxationS = 0.0;
        TrialRunnerOptions o = autoOptions();
        o.subjectNumber = 2;
        o.firstScenario = 2; // resuming after an interruption: no baseline, third scenario first
        TrialRunner runner(p, o);
        QCOMPARE(runner.record().order, p.orderFor(2));
        TrialDriver d(runner);
        d.start();
        QCOMPARE(runner.phase(), TrialPhase::Instructions);
        d.runUntil(1000.0);
        const TrialRecord &r = runner.record();
        QVERIFY(r.baselineRecording.isEmpty());
        QCOMPARE(r.runs.size(), std::size_t(2));
        QCOMPARE(r.runs[0].scenario, p.orderFor(2)[2]);
        QCOMPARE(r.runs[1].scenario, p.orderFor(2)[3]);
        o.firstScenario = 4;
        QVERIFY_THROWS_EXCEPTION(std::invalid_argument, TrialRunner(p, o));
    }

    void testSkipEndsRelaxationAndRest()
    {
        TrialProtocol p = smallProtocol();
        p.relaxationS = 1800.0;
        p.restS = 600.0;
        TrialRunner runner(p, autoOptions());
        TrialDriver d(runner);
        d.start();
        QVERIFY(runner.remainingS() > 1799.0);
        d.take(runner.skip());
        QCOMPARE(runner.phase(), TrialPhase::Baseline);
        QVERIFY_THROWS_EXCEPTION(TrialCommandError, runner.skip());
        d.runUntil(1000.0, [&] { return runner.phase() == TrialPhase::Rest; });
        d.take(runner.skip());
        QCOMPARE(runner.phase(), TrialPhase::Instructions);
    }

    void testCommandsOutOfPhaseAreRefused()
    {
        TrialRunner runner(smallProtocol(), autoOptions());
        QVERIFY_THROWS_EXCEPTION(TrialCommandError, runner.proceed());
        QVERIFY_THROWS_EXCEPTION(TrialCommandError, runner.pause());
        QVERIFY_THROWS_EXCEPTION(TrialCommandError, runner.repeatScenario(QStringLiteral("x")));
        QVERIFY_THROWS_EXCEPTION(TrialCommandError, runner.markLiftInvalid(1, QStringLiteral("x")));
        QVERIFY(runner.step(1.0, 0.0).empty()); // not started
        runner.start(0.0);
        QVERIFY_THROWS_EXCEPTION(TrialCommandError, runner.start(0.0));
        QVERIFY_THROWS_EXCEPTION(TrialCommandError, runner.repeatScenario(QStringLiteral("x")));
    }
};

QTEST_GUILESS_MAIN(TestTrialRunner)
#include "tst_trialrunner.moc"
