#pragma once
// Registers a trial in the studio database as it happens (`sare trial
// run|resume --db`, and the Trials screen) (storage::TrialStore): the session, each subject's
// trial, each scenario run before its recording starts and again when its
// file is final, each file with its size and SHA-256, and the result. Also
// rebuilds a session's report inputs from what the database holds, for a
// resumed trial whose earlier runs were recorded by another process.
// Every failure to write throws std::runtime_error: a trial the database
// cannot follow is stopped, not run unrecorded.

#include "core/report/TrialResult.h"
#include "core/report/TrialResultBuilder.h"
#include "core/storage/TrialStore.h"
#include "core/trial/TrialProtocol.h"
#include "core/trial/TrialRecord.h"

#include <QJsonObject>

namespace sare::trialdb {

// Who and what a new trial runs with (schema v6): the stored worker and parameter set, none for
// an anonymous subject, and the operator. The audit trail's head seq is read as the trial starts.
struct TrialProvenance {
    std::optional<qint64> workerId;
    std::optional<qint64> parameterSetId;
    QString operatorName;
};

class TrialRegistration {
public:
    explicit TrialRegistration(storage::StudioDatabase &db) : m_store(db) {}

    qint64 beginSession(const storage::TrialSessionRecord &session);
    void beginTrial(const QString &subject, int subjectNumber, const std::vector<trial::TrialScenario> &order,
                    const TrialProvenance &provenance = {});
    // Continue a stored trial (resume): this process owns it again.
    void continueTrial(const storage::StoredTrial &trial);
    // What the recordings registered from now on are made with (the suit session's geometry and
    // strain calibration), stored on each one's file row; never set: stored as not known.
    void setSensorSetup(const storage::StoredSensorSetup &setup) { m_sensor = setup; }
    void recordingStarting(const QString &path, std::optional<trial::TrialScenario> scenario, int position,
                           int attempt);
    void recordingFinished(const QString &path, const trial::ScenarioRun *run, bool interrupted);
    void endTrial(const trial::TrialRecord &record, bool interrupted);
    void addResult(const report::TrialResult &result, const QJsonObject &json);
    // After a failure: the trial under way and its run in progress become interrupted. Never
    // throws; returns false with *error when even that cannot be written (the caller says so).
    bool abandon(const QString &why, QString *error);

    qint64 sessionId() const { return m_sessionId; }
    qint64 trialId() const { return m_trialId; }
    const storage::TrialStore &store() const { return m_store; }

private:
    storage::TrialStore m_store;
    qint64 m_sessionId = 0;
    qint64 m_trialId = 0;
    qint64 m_runId = 0;  // the scenario run being recorded; 0 for the baseline
    qint64 m_fileId = 0; // its file
    storage::StoredSensorSetup m_sensor;
};

// A run's counted lifts as the database stores them: times in the run's recording.
std::vector<storage::StoredLift> storedLifts(const trial::ScenarioRun &run);

// A stored scenario run's state from the runner's outcome.
storage::ScenarioRunState storedRunState(trial::RunOutcome outcome);

// The runs of a stored trial that count (done or invalid, the last one of each scenario).
std::vector<storage::StoredScenarioRun> countingRuns(const storage::TrialStore &store,
                                                     const storage::StoredTrial &trial);

// Every trial of a session with runs that count, read back from their EDF+ files.
// A run with an external EMG file attached (ExternalEmg.h) is measured on that file's channel,
// shifted by its offset. Throws std::runtime_error when a recorded file is missing or has no
// EMG 1 channel, or an attached file is missing, changed since attaching or lacks its channel.
std::vector<report::SubjectInput> storedSubjectInputs(const storage::TrialStore &store, qint64 sessionId);

// A Running trial whose process is gone (same host, pid no longer alive).
bool ownerIsGone(const storage::StoredTrial &trial);

} // namespace sare::trialdb
