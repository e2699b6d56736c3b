#pragma once
// A stored trial session made in the test, for the Reports screen's tests: one subject, the four
// scenarios each with a suit EDF+ holding "EMG 1" (1 kHz) and a lift every 6 s, registered in a
// studio database as a finished trial registers them. runS sets each run's length: 20 s gives a
// quick session, 450 s a 30-minute one (4 x 7.5 min) whose report takes the analysis a while.

#include "core/storage/EdfRecorder.h"
#include "core/storage/StudioDatabase.h"
#include "core/storage/TrialStore.h"

#include <QDir>
#include <QTemporaryDir>

#include <cmath>
#include <memory>
#include <numbers>

namespace sare::test {

using namespace sare::storage;

inline const QByteArray kStoredProtocol =
    R"({"format":"sare-protocol","version":1,"name":"stored test protocol",
 "scenarios":["unloaded-unassisted","loaded-unassisted","unloaded-assisted","loaded-assisted"],
 "order":"fixed","load_mass_kg":5,"lifts_per_scenario":3,"cadence_s":6,"rest_s":2,"relaxation_s":0,
 "baseline_s":0,"countdown_s":0.5,"normalisation":"none"})";

struct StoredSessionFixture {
    QTemporaryDir dir;
    std::unique_ptr<StudioDatabase> db;
    qint64 sessionId = 0;
    qint64 trialId = 0;
    QList<qint64> runIds; // in the order of the scenarios

    static constexpr double kLiftEveryS = 6.0;
    static constexpr double kLiftS = 2.5;
    static constexpr int kRateHz = 1000;

    bool setUp(double runS, QString *error)
    {
        db = StudioDatabase::open(dir.filePath(QStringLiteral("studio.sqlite")), error);
        if (!db)
            return false;
        TrialStore store(*db);
        TrialSessionRecord session;
        session.operatorName = QStringLiteral("Operator A");
        session.kind = QStringLiteral("simulated");
        session.protocolName = QStringLiteral("stored test protocol");
        session.protocolJson = kStoredProtocol;
        session.subjects = QStringLiteral("S01");
        session.outDir = dir.path();
        const auto sid = store.addSession(session, error);
        if (!sid)
            return false;
        sessionId = *sid;
        StoredTrial trial;
        trial.sessionId = sessionId;
        trial.subject = QStringLiteral("S01");
        trial.order = {QStringLiteral("unloaded-unassisted"), QStringLiteral("loaded-unassisted"),
                       QStringLiteral("unloaded-assisted"), QStringLiteral("loaded-assisted")};
        const auto tid = store.addTrial(trial, error);
        if (!tid)
            return false;
        trialId = *tid;
        for (int i = 0; i < trial.order.size(); ++i) {
            const QString scenario = trial.order[i];
            StoredScenarioRun run;
            run.trialId = trialId;
            run.position = i;
            run.scenario = scenario;
            run.attempt = 1;
            run.recording = QStringLiteral("S01-%1-1").arg(scenario);
            const auto runId = store.startScenarioRun(run, error);
            if (!runId)
                return false;
            const QString path = dir.filePath(run.recording + QStringLiteral(".edf"));
            // Loaded lifts take more effort, assisted ones less: an efficiency to report.
            const double gain = (scenario.startsWith(QLatin1String("loaded")) ? 1.5 : 1.0) *
                                (scenario.endsWith(QLatin1String("-assisted")) ? 0.7 : 1.0);
            std::vector<StoredLift> lifts;
            if (!writeRun(path, runS, gain, &lifts, error))
                return false;
            StoredFile file;
            file.trialId = trialId;
            file.scenarioRunId = *runId;
            file.path = path;
            if (!store.addFile(file, true, error) ||
                !store.finishScenarioRun(*runId, ScenarioRunState::Done, lifts, {}, error))
                return false;
            runIds << *runId;
        }
        return store.setTrialState(trialId, TrialState::Complete, {}, error);
    }

    static bool writeRun(const QString &path, double runS, double gain, std::vector<StoredLift> *lifts,
                         QString *error)
    {
        EdfChannelSpec emg;
        emg.label = QStringLiteral("EMG 1");
        emg.physicalUnit = QStringLiteral("mV");
        emg.sampleRateHz = kRateHz;
        emg.physicalMin = -5;
        emg.physicalMax = 5;
        EdfRecordingInfo info;
        info.subjectCode = QStringLiteral("S01");
        EdfRecorderOptions options;
        options.syncToDisk = false;
        EdfRecorder recorder;
        if (!recorder.open(path, {emg}, info, options)) {
            *error = recorder.errorString();
            return false;
        }
        for (double start = 2.0; start + kLiftS < runS; start += kLiftEveryS)
            lifts->push_back({int(lifts->size()) + 1, start, start + kLiftS, 18.0, true, {}});
        std::vector<double> samples(std::size_t(runS * kRateHz));
        for (std::size_t k = 0; k < samples.size(); ++k) {
            const double t = double(k) / kRateHz;
            const double tone =
                std::sin(2 * std::numbers::pi * 97 * t) + 0.5 * std::sin(2 * std::numbers::pi * 143 * t);
            const double phase = std::fmod(t - 2.0 + kLiftEveryS, kLiftEveryS);
            const bool lifting = t >= 2.0 && phase < kLiftS;
            samples[k] = (lifting ? 0.8 * gain * std::sin(std::numbers::pi * phase / kLiftS) : 0.03) * tone;
        }
        if (!recorder.append(0, samples.data(), samples.size()) || !recorder.close()) {
            *error = recorder.errorString();
            return false;
        }
        return true;
    }
};

} // namespace sare::test
