#pragma once
// A lift of a stored (finished) trial excluded afterwards, on the Reports screen: the Trials
// screen is read-only once a trial has ended, so a change to what counts is made here, with who
// made it, why and when, and the session's result is built again (SessionReanalysis).
//
// Kept without a schema change: the lift's entry in scenario_runs.lifts_json becomes invalid
// with the reason and gains "excluded_by" and "excluded_utc"; the run's note gains a line that
// says the same, and valid_lifts is counted again. The run's other columns (its end time, its
// state) stay as the trial left them.

#include <QDateTime>
#include <QString>

namespace sare::storage {
class StudioDatabase;
}

namespace sare::trialdb {

struct LiftExclusion {
    qint64 runId = 0; // scenario_runs.id
    int lift = 0;     // the lift's index in its run (1-based)
    QString reason;   // why; required
    QString who;      // the operator; required
    QDateTime whenUtc = QDateTime::currentDateTimeUtc();
};

// False with *error when the run or its lift does not exist, the lift is already excluded, the
// reason or the operator is empty, or the row cannot be written.
bool excludeStoredLift(storage::StudioDatabase &database, const LiftExclusion &exclusion, QString *error);

} // namespace sare::trialdb
