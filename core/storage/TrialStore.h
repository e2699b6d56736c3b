#pragma once
// The trial tables of the studio database (schema v3-v6, docs/trials.md): a
// trial is registered as it starts, each scenario run before its recording
// starts and again when it ends, each file as it is opened (a suit recording
// with what it was made with, v5) and when it is complete (size, SHA-256),
// and the session's result. Every call is one short IMMEDIATE transaction
// on the WAL database, so a crash at any point leaves the rows true up to
// the last call: a trial of a dead process stays 'running' until someone
// marks it interrupted (markInterrupted).

#include "core/storage/StudioDatabase.h"
#include "core/storage/TrialStoreRecords.h"

#include <QList>

namespace sare::storage {

class TrialStore {
public:
    explicit TrialStore(StudioDatabase &db) : m_db(db.connection()) {}

    std::optional<qint64> addSession(const TrialSessionRecord &session, QString *error);
    std::optional<qint64> addTrial(const StoredTrial &trial, QString *error);
    // Sets the state, the owner (while Running) and ended_utc (any other state).
    bool setTrialState(qint64 trialId, TrialState state, const QString &note, QString *error);
    // A Running trial and its running scenario runs become Interrupted, in one transaction.
    bool markInterrupted(qint64 trialId, const QString &note, QString *error);

    std::optional<qint64> startScenarioRun(const StoredScenarioRun &run, QString *error);
    bool finishScenarioRun(qint64 runId, ScenarioRunState state, const std::vector<StoredLift> &lifts,
                           const QString &note, QString *error);

    // Registers a file (and its sensor setup); its size and hash when it exists and complete is set.
    std::optional<qint64> addFile(const StoredFile &file, bool complete, QString *error);
    // Reads the file now: its size and SHA-256 into the row.
    bool completeFile(qint64 fileId, QString *error);

    std::optional<qint64> addResult(const StoredResult &result, QString *error);

    // Registers the file and the attachment in one transaction; returns the attachment's id.
    std::optional<qint64> attachEmg(const StoredFile &file, const StoredEmgAttachment &attachment,
                                    QString *error);
    // The newest attachment of a scenario run, with its file; none when the run has none.
    std::optional<std::pair<StoredEmgAttachment, StoredFile>> emgAttachment(qint64 scenarioRunId) const;

    QList<TrialSessionRecord> sessions() const;
    std::optional<TrialSessionRecord> session(qint64 id) const;
    QList<StoredTrial> trials(std::optional<qint64> sessionId) const;
    std::optional<StoredTrial> trial(qint64 id) const;
    QList<StoredScenarioRun> scenarioRuns(qint64 trialId) const; // in the order they started
    QList<StoredFile> files(qint64 trialId) const;
    QList<StoredResult> results(qint64 sessionId) const; // oldest first

    // The audit trail's head seq now (0 for an empty trail): a trial stores it as it starts.
    std::optional<qint64> auditHeadSeq(QString *error) const;

    // Size and SHA-256 (hex) of a file on disk; false with *error when it cannot be read.
    static bool digestFile(const QString &path, qint64 *size, QString *sha256, QString *error);

private:
    mutable QSqlDatabase m_db;
};

} // namespace sare::storage
