#include "core/trialdb/TrialSubject.h"

#include <QCoreApplication>

namespace sare::trialdb {

namespace {
QString tr(const char *text)
{
    return QCoreApplication::translate("sare::trialdb::TrialSubject", text);
}
} // namespace

std::optional<control::ParameterSet> parseStoredSet(const storage::ParameterSetRecord &record,
                                                    const control::ControllerParameters &metadata,
                                                    QString *error)
{
    QString why;
    std::optional<control::ParameterSet> set = control::parseParameterSetJson(record.json, metadata, &why);
    if (!set && error)
        *error = tr("parameter set %1 (\"%2\") cannot be read: %3").arg(record.id).arg(record.name, why);
    return set;
}

std::optional<TrialSubject> findTrialSubject(const storage::StudioDatabase &db, const QString &workerCode,
                                             std::optional<qint64> setId,
                                             const control::ControllerParameters &metadata, QString *error)
{
    const auto fail = [error](const QString &why) {
        if (error)
            *error = why;
        return std::optional<TrialSubject>();
    };
    TrialSubject out;
    bool found = false;
    for (const storage::WorkerRecord &w : db.workers())
        if (w.code == workerCode.trimmed()) {
            out.worker = w;
            found = true;
        }
    if (!found)
        return fail(tr("there is no worker %1 in %2").arg(workerCode, db.path()));
    if (setId) {
        const std::optional<storage::ParameterSetRecord> record = db.parameterSet(*setId);
        if (!record)
            return fail(tr("there is no parameter set %1 in %2").arg(*setId).arg(db.path()));
        if (record->workerId != out.worker.id)
            return fail(tr("parameter set %1 (\"%2\") is not one of worker %3's")
                            .arg(*setId)
                            .arg(record->name, out.worker.code));
        out.setRecord = *record;
    } else {
        const QList<storage::ParameterSetRecord> sets = db.parameterSets(out.worker.id);
        if (sets.isEmpty())
            return fail(
                tr("worker %1 has no parameter set: save one on the Thresholds screen").arg(out.worker.code));
        out.setRecord = sets.first(); // newest first
    }
    const std::optional<control::ParameterSet> set = parseStoredSet(out.setRecord, metadata, error);
    if (!set)
        return std::nullopt;
    out.set = *set;
    return out;
}

QStringList differencesFromSet(const control::ParameterValues &controller,
                               const control::ParameterValues &set,
                               const control::ControllerParameters &metadata)
{
    QStringList lines;
    for (const control::ParameterInfo &info : metadata.parameters()) {
        const auto wanted = set.constFind(info.key);
        if (wanted == set.cend())
            continue;
        const auto held = controller.constFind(info.key);
        if (held != controller.cend() && held.value() == wanted.value())
            continue;
        lines << tr("%1 (%2): the controller holds %3, the set %4")
                     .arg(info.name, info.key,
                          held == controller.cend() ? tr("no value")
                                                    : metadata.formatValue(info.key, held.value()),
                          metadata.formatValue(info.key, wanted.value()));
    }
    return lines;
}

QList<storage::AuditRecord> auditEntriesFor(const control::ParameterValues &before,
                                            const control::ParameterValues &after,
                                            const control::ControllerParameters &metadata, const QString &who,
                                            control::ParameterRole role, const QString &context)
{
    QList<storage::AuditRecord> out;
    const QDateTime now = QDateTime::currentDateTimeUtc();
    for (const control::ParameterInfo &info : metadata.parameters()) {
        const auto next = after.constFind(info.key);
        if (next == after.cend())
            continue;
        const double old = before.value(info.key, info.defaultValue);
        if (old == next.value())
            continue;
        storage::AuditRecord r;
        r.whenUtc = now;
        r.who = who;
        r.role = QLatin1String(control::toString(role));
        r.key = info.key;
        r.oldValue = old;
        r.newValue = next.value();
        r.unit = info.unit;
        r.context = context;
        out.append(r);
    }
    return out;
}

QString describeSet(const storage::ParameterSetRecord &set)
{
    return tr("parameter set %1 (\"%2\", %3)")
        .arg(set.id)
        .arg(set.name, set.savedUtc.toLocalTime().toString(QStringLiteral("yyyy-MM-dd HH:mm")));
}

} // namespace sare::trialdb
