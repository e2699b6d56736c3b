#include "app/cli/SimulatedTrial.h"

#include "core/control/ControllerState.h"
#include "core/control/FaultCode.h"
#include "core/storage/EdfRewriter.h"
#include "core/storage/RecordingReader.h"
#include "devices/sim/ClosedLoopRun.h"
#include "devices/sim/LiftTrajectory.h"

#include <QDir>
#include <QFile>
#include <QThread>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <stdexcept>

namespace sare::cli {

namespace {

using trial::TrialEvent;
using trial::TrialEventKind;
using trial::TrialScenario;

constexpr double kIdleStepS = 0.1; // runner clock step while nothing is recorded

// The recording's "Controller state" channel holds int(ControllerState).
bool assistingState(double value)
{
    return control::isAssistActive(control::ControllerState(int(std::lround(value))));
}

sim::Scenario simScenario(TrialScenario scenario, bool armed)
{
    if (trial::isLoaded(scenario))
        return armed ? sim::Scenario::LoadedAssisted : sim::Scenario::LoadedUnassisted;
    return armed ? sim::Scenario::UnloadedAssisted : sim::Scenario::UnloadedUnassisted;
}

class SubjectDriver {
public:
    SubjectDriver(const trial::TrialProtocol &protocol, int subjectNumber,
                  const SimulatedTrialOptions &options)
        : m_protocol(protocol), m_options(options), m_runner(protocol, runnerOptions(subjectNumber, options))
    {
        m_out.input.subject = subjectCode(subjectNumber);
        m_out.input.subjectNumber = subjectNumber;
    }

    SimulatedSubject run()
    {
        take(m_runner.start(0.0));
        while (!m_runner.done()) {
            if (m_options.stopRequested && m_options.stopRequested()) {
                take(m_runner.abort(QStringLiteral("stopped by a signal")));
                break;
            }
            if (m_pendingRecording.isEmpty()) {
                idleStep();
            } else {
                recordAndReplay();
            }
        }
        m_out.record = m_runner.record();
        m_out.simulatedS = m_now;
        collectInputs();
        return m_out;
    }

private:
    static trial::TrialRunnerOptions runnerOptions(int subjectNumber, const SimulatedTrialOptions &o)
    {
        trial::TrialRunnerOptions r;
        r.subject = subjectCode(subjectNumber);
        r.subjectNumber = subjectNumber;
        r.autoProceed = true;
        r.skipRelaxation = o.skipRelaxation;
        r.firstScenario = o.firstScenario;
        return r;
    }

    // The runner's clock on while nothing is recorded (relaxation, rest, countdown).
    void idleStep()
    {
        if (m_options.realTime)
            QThread::msleep(std::uint64_t(kIdleStepS * 1000.0));
        m_now += kIdleStepS;
        take(m_runner.step(m_now, 0.0));
    }

    void take(const std::vector<TrialEvent> &events)
    {
        for (const TrialEvent &e : events) {
            m_out.events.push_back(e);
            switch (e.kind) {
            case TrialEventKind::ArmAssistance: m_armed = true; break;
            case TrialEventKind::DisarmAssistance: m_armed = false; break;
            case TrialEventKind::StartRecording:
                m_pendingRecording = e.text;
                m_recordingFirstEvent = m_out.events.size() - 1;
                m_pendingScenario = e.phase == trial::TrialPhase::Baseline ? std::nullopt : e.scenario;
                break;
            case TrialEventKind::StopRecording: m_recordingStopped = true; break;
            case TrialEventKind::LiftCounted:
                if (m_options.progress)
                    m_options.progress(
                        QStringLiteral("%1 %2: lift %3")
                            .arg(m_out.input.subject, trial::scenarioName(*e.scenario), e.text));
                break;
            default: break;
            }
        }
    }

    // One closed-loop run for the recording the runner asked for, then the runner
    // steps through its strain until it stops the recording.
    void recordAndReplay()
    {
        const QString name = m_pendingRecording;
        const std::optional<TrialScenario> scenario = m_pendingScenario;
        m_pendingRecording.clear();
        m_recordingStopped = false;
        if (scenario && trial::isAssisted(*scenario) != m_armed)
            throw std::logic_error("simulated trial: assistance state does not match the scenario");

        sim::ClosedLoopOptions o;
        o.scenario = simScenario(scenario.value_or(TrialScenario::UnloadedUnassisted), m_armed);
        o.outPath = QDir(m_options.outDir).filePath(name + QStringLiteral(".edf"));
        o.subjectSeed = (m_options.seed - 1) * 1000 + std::uint64_t(m_out.input.subjectNumber);
        o.realTime = m_options.realTime;
        if (scenario) {
            // Long enough for the protocol's lifts after the countdown, the subject
            // stooping 0.3 s after each cue; the lift itself lasts 3.4 s.
            // The virtual subject keeps its own cadence (sim::LiftProfile), whatever the cues say.
            const double period = std::max(m_protocol.cadenceS, sim::LiftProfile{}.periodS);
            o.firstLiftAtS = m_protocol.countdownS + 0.3;
            o.durationS = m_protocol.countdownS + m_protocol.liftsPerScenario * period + 1.5;
        } else {
            o.firstLiftAtS = m_protocol.baselineS + 60.0; // upright all through the baseline
            o.durationS = m_protocol.baselineS + 0.5;
        }
        o.stopRequested = m_options.stopRequested;
        if (m_options.recordingStarting)
            m_options.recordingStarting(o.outPath, scenario, m_runner.scenarioPosition(),
                                        scenario ? m_runner.record().runs.back().attempt : 1);
        const sim::ClosedLoopResult result = sim::runClosedLoop(o);
        m_out.runs.push_back({name, o.outPath, result.simulatedS, result.wallS, result.lifts});
        m_out.wallS += result.wallS;

        const storage::Recording recording = storage::RecordingReader().read(o.outPath);
        const storage::Channel *strain = recording.findChannel(QStringLiteral("Strain"));
        const storage::Channel *state = recording.findChannel(QStringLiteral("Controller state"));
        if (!strain || strain->sampleRateHz <= 0.0)
            throw std::runtime_error(o.outPath.toStdString() + ": no Strain channel");
        const double start = m_now;
        for (std::size_t i = 0; i < strain->samples.size() && !m_recordingStopped && !m_runner.done(); ++i) {
            m_now = start + strain->startOffsetS + double(i) / strain->sampleRateHz;
            // What the suit did at this sample, as the trial service reports it live: a lift made
            // in the wrong state is invalid and cued again, by the same rule as on the screen.
            if (state && i < state->samples.size())
                m_runner.noteAssistance(m_now, assistingState(state->samples[i]));
            take(m_runner.step(m_now, strain->samples[i]));
        }
        // A fault the controller latched ends the trial safely, as the trial service does live.
        if (!result.latchedFaults.empty() && !m_runner.done()) {
            const control::FaultRecord &f = result.latchedFaults.front().record;
            take(m_runner.abort(QStringLiteral("fault %1: %2")
                                    .arg(QLatin1String(control::toString(f.code)),
                                         QLatin1String(control::describe(f.code)))));
        }
        // Past the recording's end the subject stands still until the runner ends the run.
        while (!m_recordingStopped && !m_runner.done())
            idleStep();
        annotate(o.outPath, m_recordingFirstEvent, start);
        if (m_options.recordingFinished)
            m_options.recordingFinished(o.outPath, scenario ? &m_runner.record().runs.back() : nullptr);
        if (scenario && m_options.progress) {
            const trial::ScenarioRun &run = m_runner.record().runs.back();
            m_options.progress(QStringLiteral("%1 %2: %3, %4 valid lifts (%5 simulated s in %6 s)")
                                   .arg(m_out.input.subject, trial::scenarioName(run.scenario),
                                        trial::runOutcomeName(run.outcome))
                                   .arg(run.validLifts())
                                   .arg(result.simulatedS, 0, 'f', 1)
                                   .arg(result.wallS, 0, 'f', 2));
        }
    }

    // The runner's annotations and cues of this recording go into its EDF+ beside
    // the recorder's own (the closed loop cannot take them while it runs).
    void annotate(const QString &path, std::size_t firstEvent, double recordingStartS) const
    {
        std::vector<storage::EdfAnnotationEntry> all = storage::readEdfAnnotations(path);
        for (std::size_t i = firstEvent; i < m_out.events.size(); ++i) {
            const TrialEvent &e = m_out.events[i];
            if (e.kind == TrialEventKind::StopRecording)
                break;
            QString text;
            if (e.kind == TrialEventKind::Annotate)
                text = e.text;
            else if (e.kind == TrialEventKind::Cue)
                text = QStringLiteral("cue %1").arg(e.lift);
            else
                continue;
            all.push_back({qint64(std::llround((e.timeS - recordingStartS) * 1e4)), -1,
                           QStringLiteral("trial: ") + text});
        }
        const QString annotated = path + QStringLiteral(".annotated");
        QFile::remove(annotated);
        storage::rewriteEdfWithAnnotations(path, annotated, all);
        // rename(2) replaces the file in one step: a kill leaves the old file or the new one under
        // its registered name, never neither (remove-then-rename had a window with no file).
        if (::rename(QFile::encodeName(annotated).constData(), QFile::encodeName(path).constData()) != 0)
            throw std::runtime_error(path.toStdString() +
                                     ": cannot replace it with its annotated copy: " + std::strerror(errno));
    }

    void collectInputs()
    {
        const trial::TrialRecord &record = m_out.record;
        for (TrialScenario s : record.order) {
            const trial::ScenarioRun *run = record.resultRun(s);
            if (!run)
                continue;
            report::ScenarioRunInput in;
            in.scenario = s;
            in.attempt = run->attempt;
            in.recording = run->recordingName;
            in.lifts = report::liftInputsOf(*run);
            const QString path = QDir(m_options.outDir).filePath(run->recordingName + QStringLiteral(".edf"));
            const storage::Recording recording = storage::RecordingReader().read(path);
            const storage::Channel *emg = recording.findChannel(QStringLiteral("EMG 1"));
            if (!emg)
                throw std::runtime_error(path.toStdString() + ": no EMG 1 channel");
            in.channel = emg->name;
            in.emg = emg->samples;
            in.emgRateHz = emg->sampleRateHz;
            in.emgStartS = emg->startOffsetS;
            m_out.input.runs.push_back(std::move(in));
        }
    }

    const trial::TrialProtocol &m_protocol;
    const SimulatedTrialOptions &m_options;
    trial::TrialRunner m_runner;
    SimulatedSubject m_out;
    double m_now = 0.0;
    bool m_armed = false;
    QString m_pendingRecording;
    std::optional<TrialScenario> m_pendingScenario;
    bool m_recordingStopped = false;
    std::size_t m_recordingFirstEvent = 0; // the StartRecording event of the recording under way
};

} // namespace

QString subjectCode(int subjectNumber)
{
    return QStringLiteral("S%1").arg(subjectNumber, 2, 10, QLatin1Char('0'));
}

SimulatedSubject runSimulatedSubject(const trial::TrialProtocol &protocol, int subjectNumber,
                                     const SimulatedTrialOptions &options)
{
    return SubjectDriver(protocol, subjectNumber, options).run();
}

} // namespace sare::cli
