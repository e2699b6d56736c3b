#pragma once
// A trial's subject as the studio database knows them (docs/trials.md, "One thread"): the worker
// fitted on the Fitting screen and one of their stored parameter sets, newest first, which the
// controller must hold when the trial starts. One place for `sare trial run --worker` and the
// Trials screen: finding the worker and the set, and naming every value the controller holds
// differently from the set (bit-exact, as ParameterChangeSet::diff compares: a value saved and
// applied unchanged is equal).

#include "core/control/ParameterSetJson.h"
#include "core/storage/StudioDatabase.h"

#include <QStringList>
#include <optional>

namespace sare::trialdb {

struct TrialSubject {
    storage::WorkerRecord worker;
    storage::ParameterSetRecord setRecord;
    control::ParameterSet set; // its values, parsed against the controller's metadata
};

// The worker with this code and their parameter set setId, or their newest when none is given.
// None with *error naming what is missing: an unknown worker, a worker without a set, a set that
// is not there or is another worker's, a set that does not parse.
std::optional<TrialSubject> findTrialSubject(const storage::StudioDatabase &db, const QString &workerCode,
                                             std::optional<qint64> setId,
                                             const control::ControllerParameters &metadata, QString *error);

// The stored set's values, parsed; none with *error.
std::optional<control::ParameterSet> parseStoredSet(const storage::ParameterSetRecord &record,
                                                    const control::ControllerParameters &metadata,
                                                    QString *error);

// One line per value of the set the controller holds otherwise ("Activation pressure
// (activation_pressure_kpa): the controller holds 280 kPa, the set 290 kPa"), in metadata order;
// empty when the controller holds the set.
QStringList differencesFromSet(const control::ParameterValues &controller,
                               const control::ParameterValues &set,
                               const control::ControllerParameters &metadata);

// One audit entry per value that differs between before and after (metadata order), as the
// Thresholds screen records an applied change: who, role, key, old and new value, unit, context.
QList<storage::AuditRecord> auditEntriesFor(const control::ParameterValues &before,
                                            const control::ParameterValues &after,
                                            const control::ControllerParameters &metadata, const QString &who,
                                            control::ParameterRole role, const QString &context);

// "parameter set 3 (\"fitted\", 2026-12-01 09:30)" for messages.
QString describeSet(const storage::ParameterSetRecord &set);

} // namespace sare::trialdb
