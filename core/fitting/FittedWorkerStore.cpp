#include "core/fitting/FittedWorkerStore.h"

#include "core/control/ParameterSetJson.h"
#include "core/storage/SqlSupport.h"

namespace sare::fitting {

QString fittedSetName(const QDateTime &whenUtc)
{
    return QStringLiteral("fitted %1")
        .arg(whenUtc.toLocalTime().toString(QStringLiteral("yyyy-MM-dd HH:mm")));
}

std::optional<StoredFitting> storeFitting(storage::StudioDatabase &db, const storage::WorkerRecord &worker,
                                          FittingProcedure &procedure, const QString &operatorName,
                                          const QDateTime &whenUtc, QString *error)
{
    const auto &suggestion = procedure.suggestion();
    if (procedure.step() != FittingStep::Review || !suggestion || !suggestion->valid()) {
        *error = QStringLiteral("the fitting is not ready to be stored");
        return std::nullopt;
    }
    QSqlDatabase connection = db.connection();
    storage::sql::ImmediateTransaction transaction(connection);
    if (!transaction.begin(error))
        return std::nullopt;
    StoredFitting out;
    out.worker = worker;
    if (worker.id <= 0) {
        storage::WorkerRecord fresh = worker;
        fresh.createdUtc = whenUtc;
        const auto id = db.addWorker(fresh, error);
        if (!id)
            return std::nullopt;
        out.worker = fresh;
        out.worker.id = *id;
        out.workerCreated = true;
    }
    storage::FittingRecord record = procedure.record(operatorName, whenUtc);
    record.workerId = out.worker.id;
    const auto fittingId = db.saveFitting(record, error);
    if (!fittingId)
        return std::nullopt;

    // The whole controller set with the suggestions applied: loading it gives the controller
    // exactly what this fitting reviewed, not a few keys over whatever happens to be active.
    control::ParameterSet set;
    set.name = fittedSetName(whenUtc);
    set.workerCode = out.worker.code;
    set.savedUtc = whenUtc;
    set.savedBy = operatorName;
    set.values = suggestion->values;
    storage::ParameterSetRecord setRecord;
    setRecord.workerId = out.worker.id;
    setRecord.name = set.name;
    setRecord.savedUtc = whenUtc;
    setRecord.savedBy = operatorName;
    setRecord.schemaVersion = control::parameterSetSchemaVersion;
    setRecord.json = control::toParameterSetJson(set);
    const auto setId = db.saveParameterSet(setRecord, error);
    if (!setId || !transaction.commit(error))
        return std::nullopt;
    out.fittingId = *fittingId;
    out.parameterSetId = *setId;
    out.parameterSetName = set.name;
    out.parameterSetValues = set.values;
    procedure.markSaved(*fittingId);
    return out;
}

} // namespace sare::fitting
