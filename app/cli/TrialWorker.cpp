#include "app/cli/TrialWorker.h"

#include "core/storage/DatabaseLocation.h"
#include "core/storage/StudioDatabase.h"
#include "core/trialdb/TrialDatabaseLink.h"

#include <QFileInfo>
#include <QJsonArray>
#include <stdexcept>

namespace sare::cli {

namespace {

// The set's values over the session's start, checked as the Thresholds screen checks staged
// ones, against the worker's fitted baseline when there is one.
std::optional<TrialWorkerPlan> completePlan(storage::StudioDatabase &db, const trialdb::TrialSubject &subject,
                                            const control::ControllerParameters &metadata,
                                            const control::ControllerSettings &start, QString *error)
{
    TrialWorkerPlan plan;
    plan.subject = subject;
    plan.before = control::ControllerParameters::fromSettings(start);
    plan.after = plan.before;
    for (auto it = subject.set.values.cbegin(); it != subject.set.values.cend(); ++it)
        plan.after.insert(it.key(), it.value());
    control::SubjectContext context;
    if (const auto fitting = db.latestFitting(subject.worker.id))
        context.baselinePressureKpa = fitting->baselineMeanKpa;
    const QStringList problems = metadata.validate(plan.after, context);
    if (!problems.isEmpty()) {
        *error = QStringLiteral("%1 of worker %2 cannot be applied: %3")
                     .arg(trialdb::describeSet(subject.setRecord), subject.worker.code,
                          problems.join(QStringLiteral("; ")));
        return std::nullopt;
    }
    plan.settings = control::ControllerParameters::toSettings(plan.after);
    return plan;
}

} // namespace

std::optional<TrialWorkerPlan> planTrialWorker(const QString &dbPath, const QString &workerCode,
                                               std::optional<qint64> setId,
                                               const control::ControllerSettings &start, QString *error)
{
    // Opening creates a missing file: an unknown worker must leave nothing behind.
    if (!storage::databaseExists(dbPath)) {
        *error = QStringLiteral("there is no worker %1 in %2 (no such database)").arg(workerCode, dbPath);
        return std::nullopt;
    }
    const std::unique_ptr<storage::StudioDatabase> db = storage::StudioDatabase::open(dbPath, error);
    if (!db)
        return std::nullopt;
    const control::ControllerParameters metadata = control::ControllerParameters::loadBuiltIn();
    const std::optional<trialdb::TrialSubject> subject =
        trialdb::findTrialSubject(*db, workerCode, setId, metadata, error);
    if (!subject)
        return std::nullopt;
    return completePlan(*db, *subject, metadata, start, error);
}

std::optional<TrialWorkerPlan> planResumedTrial(storage::StudioDatabase &db,
                                                const storage::StoredTrial &trial,
                                                const control::ControllerSettings &start, QString *error)
{
    const auto worker = trial.workerId ? db.worker(*trial.workerId) : std::nullopt;
    const auto set = trial.parameterSetId ? db.parameterSet(*trial.parameterSetId) : std::nullopt;
    if (!worker || !set)
        return std::nullopt;
    const control::ControllerParameters metadata = control::ControllerParameters::loadBuiltIn();
    trialdb::TrialSubject subject;
    subject.worker = *worker;
    subject.setRecord = *set;
    const auto values = trialdb::parseStoredSet(*set, metadata, error);
    if (!values)
        return std::nullopt;
    subject.set = *values;
    return completePlan(db, subject, metadata, start, error);
}

int applyTrialWorker(storage::StudioDatabase &db, trialdb::TrialDatabaseLink &link,
                     const TrialWorkerPlan &plan, const QString &operatorName, const QString &command)
{
    const control::ControllerParameters metadata = control::ControllerParameters::loadBuiltIn();
    const QString context = QStringLiteral("%1, parameter set %2, worker %3")
                                .arg(command)
                                .arg(plan.subject.setRecord.id)
                                .arg(plan.subject.worker.code);
    const QList<storage::AuditRecord> entries = trialdb::auditEntriesFor(
        plan.before, plan.after, metadata, operatorName, control::ParameterRole::Operator, context);
    for (const storage::AuditRecord &entry : entries) {
        QString error;
        if (!db.appendAudit(entry, &error))
            throw std::runtime_error(
                QStringLiteral("studio database: audit trail: %1: %2").arg(entry.key, error).toStdString());
    }
    link.setTrialSubject(plan.subject.worker.id, plan.subject.setRecord.id);
    return int(entries.size());
}

QJsonObject trialWorkerJson(const TrialWorkerPlan &plan, const control::ControllerSettings &used)
{
    QJsonObject applied, controller;
    for (auto it = plan.subject.set.values.cbegin(); it != plan.subject.set.values.cend(); ++it)
        applied.insert(it.key(), it.value());
    const control::ParameterValues held = control::ControllerParameters::fromSettings(used);
    for (auto it = held.cbegin(); it != held.cend(); ++it)
        controller.insert(it.key(), it.value());
    return QJsonObject{{QStringLiteral("code"), plan.subject.worker.code},
                       {QStringLiteral("worker_id"), double(plan.subject.worker.id)},
                       {QStringLiteral("parameter_set"), double(plan.subject.setRecord.id)},
                       {QStringLiteral("parameter_set_name"), plan.subject.setRecord.name},
                       {QStringLiteral("values"), applied},
                       {QStringLiteral("controller"), controller}};
}

QString trialOperatorName(const QString &given)
{
    QString name = given.trimmed();
    if (name.isEmpty())
        name = qEnvironmentVariable("USER").trimmed();
    return name.isEmpty() ? QStringLiteral("unnamed operator") : name;
}

} // namespace sare::cli
