#include "core/storage/TrialStoreRecords.h"

#include "core/storage/TrialStore.h"

#include "core/storage/SqlSupport.h"

#include <QCoreApplication>
#include <QCryptographicHash>
#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QSqlQuery>

namespace sare::storage {

namespace {

QString tr(const char *text)
{
    return QCoreApplication::translate("sare::storage::TrialStore", text);
}

const QStringList kTrialStates = {"running", "complete", "interrupted", "aborted"};
const QStringList kRunStates = {"running", "done", "repeated", "invalid", "interrupted"};
const QStringList kFileKinds = {"edf", "labchart", "csv", "frame-log"};

} // namespace

QString trialStateName(TrialState state)
{
    return kTrialStates.value(int(state));
}

std::optional<TrialState> parseTrialState(const QString &name)
{
    const qsizetype i = kTrialStates.indexOf(name);
    return i < 0 ? std::nullopt : std::optional<TrialState>(TrialState(i));
}

QString scenarioRunStateName(ScenarioRunState state)
{
    return kRunStates.value(int(state));
}

std::optional<ScenarioRunState> parseScenarioRunState(const QString &name)
{
    const qsizetype i = kRunStates.indexOf(name);
    return i < 0 ? std::nullopt : std::optional<ScenarioRunState>(ScenarioRunState(i));
}

QString trialFileKindName(TrialFileKind kind)
{
    return kFileKinds.value(int(kind));
}

std::optional<TrialFileKind> parseTrialFileKind(const QString &name)
{
    const qsizetype i = kFileKinds.indexOf(name);
    return i < 0 ? std::nullopt : std::optional<TrialFileKind>(TrialFileKind(i));
}

QByteArray liftsToJson(const std::vector<StoredLift> &lifts)
{
    QJsonArray a;
    for (const StoredLift &l : lifts)
        a.append(QJsonObject{{"index", l.index},
                             {"start_s", l.startS},
                             {"end_s", l.endS},
                             {"peak_strain_pct", l.peakStrainPct},
                             {"valid", l.valid},
                             {"invalid_reason", l.invalidReason}});
    return QJsonDocument(a).toJson(QJsonDocument::Compact);
}

std::vector<StoredLift> liftsFromJson(const QByteArray &json)
{
    std::vector<StoredLift> out;
    for (const QJsonValue &v : QJsonDocument::fromJson(json).array()) {
        const QJsonObject o = v.toObject();
        out.push_back({o["index"].toInt(), o["start_s"].toDouble(), o["end_s"].toDouble(),
                       o["peak_strain_pct"].toDouble(), o["valid"].toBool(true),
                       o["invalid_reason"].toString()});
    }
    return out;
}

// audit_head holds the chain's newest seq (AuditTrail.h); no row yet: nothing applied.
std::optional<qint64> TrialStore::auditHeadSeq(QString *error) const
{
    QSqlQuery q(m_db);
    if (!sql::exec(q, QStringLiteral("SELECT coalesce(max(last_seq), 0) FROM audit_head"), error))
        return std::nullopt;
    return q.next() ? q.value(0).toLongLong() : 0;
}

bool TrialStore::digestFile(const QString &path, qint64 *size, QString *sha256, QString *error)
{
    QFile f(path);
    if (!f.open(QIODevice::ReadOnly)) {
        if (error)
            *error = tr("cannot read %1: %2").arg(path, f.errorString());
        return false;
    }
    QCryptographicHash hash(QCryptographicHash::Sha256);
    if (!hash.addData(&f)) {
        if (error)
            *error = tr("cannot read %1: %2").arg(path, f.errorString());
        return false;
    }
    *size = f.size();
    *sha256 = QString::fromLatin1(hash.result().toHex());
    return true;
}

} // namespace sare::storage
