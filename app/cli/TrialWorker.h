#pragma once
// `sare trial run --worker CODE --db FILE [--parameter-set ID]` (docs/trials.md, "One thread"):
// the stored worker and their parameter set (the newest unless named) are looked up before
// anything is written; the session then starts with the set's values over the controller's
// settings, each changed value goes into the audit trail (context "sare trial run, parameter set
// N, worker CODE"), and the trial row names the worker, the set, the audit trail's head and the
// operator. Both `--simulate` and `--connect` use it.

#include "core/control/ControllerSettings.h"
#include "core/storage/TrialStoreRecords.h"
#include "core/trialdb/TrialSubject.h"

#include <QJsonObject>
#include <optional>

namespace sare::trialdb {
class TrialDatabaseLink;
}

namespace sare::cli {

struct TrialWorkerPlan {
    trialdb::TrialSubject subject;
    control::ParameterValues before; // what the session would have started with
    control::ParameterValues after;  // the same with the set's values
    control::ControllerSettings settings;
};

// The worker and set, or none with *error naming what is missing (nothing is written). A
// database file that does not exist holds no worker, and is not created.
std::optional<TrialWorkerPlan> planTrialWorker(const QString &dbPath, const QString &workerCode,
                                               std::optional<qint64> setId,
                                               const control::ControllerSettings &start, QString *error);

// A resumed trial's own worker and set (`sare trial resume`): it goes on with the values it began
// with. None without a set (nothing to apply), or with *error when the set no longer reads.
std::optional<TrialWorkerPlan> planResumedTrial(storage::StudioDatabase &db,
                                                const storage::StoredTrial &trial,
                                                const control::ControllerSettings &start, QString *error);

// Appends the audit entries of the values the set changes (context "<command>, parameter set N,
// worker CODE") and tells the link the trial's worker and set. Returns the number of entries;
// throws std::runtime_error when the trail refuses one.
int applyTrialWorker(storage::StudioDatabase &db, trialdb::TrialDatabaseLink &link,
                     const TrialWorkerPlan &plan, const QString &operatorName,
                     const QString &command = QStringLiteral("sare trial run"));

// --json's "worker": code, parameter set id and name, the values applied and the controller's own
// settings at the trial's end (what the run used).
QJsonObject trialWorkerJson(const TrialWorkerPlan &plan, const control::ControllerSettings &used);

// The operator the trial and the audit trail name: NAME, else $USER, else "unnamed operator".
QString trialOperatorName(const QString &given);

} // namespace sare::cli
