#include "core/storage/TrialStore.h"

#include "core/storage/SqlSupport.h"
#include "core/storage/TrialStoreSensor.h"

#include <QCoreApplication>
#include <QSqlQuery>
#include <QSysInfo>
#include <QVariant>

#include <algorithm>

namespace sare::storage {

namespace {

QString tr(const char *text)
{
    return QCoreApplication::translate("sare::storage::TrialStore", text);
}

QString utcText(const QDateTime &when)
{
    return (when.isValid() ? when : QDateTime::currentDateTimeUtc()).toUTC().toString(Qt::ISODateWithMs);
}

QDateTime utcOf(const QVariant &v)
{
    return QDateTime::fromString(v.toString(), Qt::ISODateWithMs).toUTC();
}

std::optional<QDateTime> optionalUtc(const QVariant &v)
{
    if (v.isNull())
        return std::nullopt;
    return utcOf(v);
}

QVariant optionalValue(const std::optional<double> &v)
{
    return v ? QVariant(*v) : QVariant(QMetaType(QMetaType::Double));
}

QVariant optionalId(const std::optional<qint64> &v)
{
    return v ? QVariant(*v) : QVariant(QMetaType(QMetaType::LongLong));
}

// One statement in its own IMMEDIATE transaction; the new row's id for an INSERT.
std::optional<qint64> write(QSqlDatabase &db, const QString &statement, const QVariantList &binds,
                            QString *error, bool expectRow = false)
{
    sql::ImmediateTransaction transaction(db);
    if (!transaction.begin(error))
        return std::nullopt;
    QSqlQuery q(db);
    if (!q.prepare(statement)) {
        if (error)
            *error = sql::errorText(q);
        return std::nullopt;
    }
    for (const QVariant &b : binds)
        q.addBindValue(b);
    if (!sql::execPrepared(q, error))
        return std::nullopt;
    if (expectRow && q.numRowsAffected() != 1) {
        if (error)
            *error = tr("no such row");
        return std::nullopt;
    }
    const qint64 id = q.lastInsertId().toLongLong();
    if (!transaction.commit(error))
        return std::nullopt;
    return id;
}

QSqlQuery read(QSqlDatabase &db, const QString &statement, const QVariantList &binds)
{
    QSqlQuery q(db);
    q.setForwardOnly(true);
    q.prepare(statement);
    for (const QVariant &b : binds)
        q.addBindValue(b);
    q.exec();
    return q;
}

const QString kSessionColumns = QStringLiteral(
    "id, started_utc, operator_name, kind, protocol_name, protocol_json, subjects, seed, skip_relaxation, "
    "out_dir, notes");
TrialSessionRecord sessionOf(const QSqlQuery &q)
{
    TrialSessionRecord s;
    s.id = q.value(0).toLongLong();
    s.startedUtc = utcOf(q.value(1));
    s.operatorName = q.value(2).toString();
    s.kind = q.value(3).toString();
    s.protocolName = q.value(4).toString();
    s.protocolJson = q.value(5).toString().toUtf8();
    s.subjects = q.value(6).toString();
    s.seed = q.value(7).toLongLong();
    s.skipRelaxation = q.value(8).toInt() != 0;
    s.outDir = q.value(9).toString();
    s.notes = q.value(10).toString();
    return s;
}

const QString kTrialColumns = QStringLiteral(
    "id, session_id, worker_id, subject, subject_number, scenario_order, state, owner_pid, owner_host, "
    "started_utc, ended_utc, note, parameter_set_id, audit_seq, operator_name");
StoredTrial trialOf(const QSqlQuery &q)
{
    StoredTrial t;
    t.id = q.value(0).toLongLong();
    t.sessionId = q.value(1).toLongLong();
    if (!q.value(2).isNull())
        t.workerId = q.value(2).toLongLong();
    t.subject = q.value(3).toString();
    t.subjectNumber = q.value(4).toInt();
    t.order = q.value(5).toString().split(QLatin1Char(','), Qt::SkipEmptyParts);
    t.state = parseTrialState(q.value(6).toString()).value_or(TrialState::Interrupted);
    t.ownerPid = q.value(7).toLongLong();
    t.ownerHost = q.value(8).toString();
    t.startedUtc = utcOf(q.value(9));
    t.endedUtc = optionalUtc(q.value(10));
    t.note = q.value(11).toString();
    if (!q.value(12).isNull())
        t.parameterSetId = q.value(12).toLongLong();
    if (!q.value(13).isNull())
        t.auditSeq = q.value(13).toLongLong();
    t.operatorName = q.value(14).toString();
    return t;
}

} // namespace

std::optional<qint64> TrialStore::addSession(const TrialSessionRecord &s, QString *error)
{
    return write(m_db,
                 QStringLiteral("INSERT INTO sessions (started_utc, operator_name, kind, protocol_name, "
                                "protocol_json, subjects, seed, skip_relaxation, out_dir, notes) "
                                "VALUES (?, ?, ?, ?, ?, ?, ?, ?, ?, ?)"),
                 {utcText(s.startedUtc), sql::notNull(s.operatorName), s.kind, sql::notNull(s.protocolName),
                  sql::notNull(QString::fromUtf8(s.protocolJson)), sql::notNull(s.subjects), s.seed,
                  s.skipRelaxation ? 1 : 0, sql::notNull(s.outDir), sql::notNull(s.notes)},
                 error);
}

std::optional<qint64> TrialStore::addTrial(const StoredTrial &t, QString *error)
{
    return write(m_db,
                 QStringLiteral("INSERT INTO trials (session_id, worker_id, subject, subject_number, "
                                "scenario_order, state, owner_pid, owner_host, started_utc, note, "
                                "parameter_set_id, audit_seq, operator_name) "
                                "VALUES (?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?)"),
                 {t.sessionId, optionalId(t.workerId), sql::notNull(t.subject), t.subjectNumber,
                  t.order.join(QLatin1Char(',')), trialStateName(t.state), t.ownerPid,
                  sql::notNull(t.ownerHost), utcText(t.startedUtc), sql::notNull(t.note),
                  optionalId(t.parameterSetId), optionalId(t.auditSeq),
                  t.operatorName.trimmed().isEmpty() ? QVariant(QMetaType(QMetaType::QString))
                                                     : QVariant(t.operatorName)},
                 error);
}

bool TrialStore::setTrialState(qint64 trialId, TrialState state, const QString &note, QString *error)
{
    const bool running = state == TrialState::Running;
    return write(m_db,
                 QStringLiteral("UPDATE trials SET state = ?, owner_pid = ?, owner_host = ?, ended_utc = ?, "
                                "note = ? WHERE id = ?"),
                 {trialStateName(state), running ? QCoreApplication::applicationPid() : 0,
                  running ? QSysInfo::machineHostName() : QString(""),
                  running ? QVariant(QMetaType(QMetaType::QString)) : QVariant(utcText({})),
                  sql::notNull(note), trialId},
                 error, true)
        .has_value();
}

bool TrialStore::markInterrupted(qint64 trialId, const QString &note, QString *error)
{
    sql::ImmediateTransaction transaction(m_db);
    if (!transaction.begin(error))
        return false;
    QSqlQuery q(m_db);
    q.prepare(QStringLiteral("UPDATE scenario_runs SET state = 'interrupted', ended_utc = ?, note = ? "
                             "WHERE trial_id = ? AND state = 'running'"));
    q.addBindValue(utcText({}));
    q.addBindValue(sql::notNull(note));
    q.addBindValue(trialId);
    if (!sql::execPrepared(q, error))
        return false;
    q.prepare(
        QStringLiteral("UPDATE trials SET state = 'interrupted', owner_pid = 0, ended_utc = ?, note = ? "
                       "WHERE id = ? AND state = 'running'"));
    q.addBindValue(utcText({}));
    q.addBindValue(sql::notNull(note));
    q.addBindValue(trialId);
    if (!sql::execPrepared(q, error))
        return false;
    return transaction.commit(error);
}

std::optional<qint64> TrialStore::startScenarioRun(const StoredScenarioRun &r, QString *error)
{
    return write(
        m_db,
        QStringLiteral("INSERT INTO scenario_runs (trial_id, position, scenario, attempt, recording, "
                       "state, started_utc, note) VALUES (?, ?, ?, ?, ?, 'running', ?, ?)"),
        {r.trialId, r.position, r.scenario, r.attempt, sql::notNull(r.recording), utcText(r.startedUtc),
         sql::notNull(r.note)},
        error);
}

bool TrialStore::finishScenarioRun(qint64 runId, ScenarioRunState state, const std::vector<StoredLift> &lifts,
                                   const QString &note, QString *error)
{
    const auto valid = std::count_if(lifts.begin(), lifts.end(), [](const StoredLift &l) { return l.valid; });
    return write(m_db,
                 QStringLiteral("UPDATE scenario_runs SET state = ?, ended_utc = ?, valid_lifts = ?, "
                                "lifts_json = ?, note = ? WHERE id = ?"),
                 {scenarioRunStateName(state), utcText({}), qint64(valid),
                  QString::fromUtf8(liftsToJson(lifts)), sql::notNull(note), runId},
                 error, true)
        .has_value();
}

std::optional<qint64> TrialStore::addFile(const StoredFile &f, bool complete, QString *error)
{
    QVariant size{QMetaType::fromType<qlonglong>()}, hash{QMetaType::fromType<QString>()};
    if (complete) {
        qint64 bytes = 0;
        QString sha;
        if (!digestFile(f.path, &bytes, &sha, error))
            return std::nullopt;
        size = bytes;
        hash = sha;
    }
    return write(
        m_db,
        QStringLiteral("INSERT INTO files (trial_id, scenario_run_id, path, kind, size_bytes, sha256, "
                       "registered_utc, %1) VALUES (?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?)")
            .arg(sensorcolumns::names()),
        QVariantList{f.trialId, optionalId(f.scenarioRunId), sql::notNull(f.path), trialFileKindName(f.kind),
                     size, hash, utcText(f.registeredUtc)} +
            sensorcolumns::values(f.sensor),
        error);
}

bool TrialStore::completeFile(qint64 fileId, QString *error)
{
    QSqlQuery q = read(m_db, QStringLiteral("SELECT path FROM files WHERE id = ?"), {fileId});
    if (!q.next()) {
        if (error)
            *error = tr("no file %1 in the database").arg(fileId);
        return false;
    }
    const QString path = q.value(0).toString();
    // An active SELECT pins this connection's WAL snapshot: the write below would then get
    // SQLITE_BUSY at once, without the busy timeout, whenever another process wrote meanwhile.
    q.finish();
    qint64 size = 0;
    QString sha;
    if (!digestFile(path, &size, &sha, error))
        return false;
    return write(m_db, QStringLiteral("UPDATE files SET size_bytes = ?, sha256 = ? WHERE id = ?"),
                 {size, sha, fileId}, error, true)
        .has_value();
}

std::optional<qint64> TrialStore::addResult(const StoredResult &r, QString *error)
{
    return write(
        m_db,
        QStringLiteral("INSERT INTO results (session_id, computed_utc, format_version, json, subjects, "
                       "peak_loaded, peak_unloaded, iemg_loaded, iemg_unloaded) "
                       "VALUES (?, ?, ?, ?, ?, ?, ?, ?, ?)"),
        {r.sessionId, utcText(r.computedUtc), r.formatVersion, sql::notNull(QString::fromUtf8(r.json)),
         r.subjects, optionalValue(r.peakLoaded), optionalValue(r.peakUnloaded), optionalValue(r.iemgLoaded),
         optionalValue(r.iemgUnloaded)},
        error);
}

QList<TrialSessionRecord> TrialStore::sessions() const
{
    QList<TrialSessionRecord> out;
    QSqlQuery q = read(m_db, QStringLiteral("SELECT %1 FROM sessions ORDER BY id").arg(kSessionColumns), {});
    while (q.next())
        out.append(sessionOf(q));
    return out;
}

std::optional<TrialSessionRecord> TrialStore::session(qint64 id) const
{
    QSqlQuery q =
        read(m_db, QStringLiteral("SELECT %1 FROM sessions WHERE id = ?").arg(kSessionColumns), {id});
    if (!q.next())
        return std::nullopt;
    return sessionOf(q);
}

QList<StoredTrial> TrialStore::trials(std::optional<qint64> sessionId) const
{
    QList<StoredTrial> out;
    QSqlQuery q =
        sessionId
            ? read(
                  m_db,
                  QStringLiteral("SELECT %1 FROM trials WHERE session_id = ? ORDER BY id").arg(kTrialColumns),
                  {*sessionId})
            : read(m_db, QStringLiteral("SELECT %1 FROM trials ORDER BY id").arg(kTrialColumns), {});
    while (q.next())
        out.append(trialOf(q));
    return out;
}

std::optional<StoredTrial> TrialStore::trial(qint64 id) const
{
    QSqlQuery q = read(m_db, QStringLiteral("SELECT %1 FROM trials WHERE id = ?").arg(kTrialColumns), {id});
    if (!q.next())
        return std::nullopt;
    return trialOf(q);
}

QList<StoredScenarioRun> TrialStore::scenarioRuns(qint64 trialId) const
{
    QList<StoredScenarioRun> out;
    QSqlQuery q =
        read(m_db,
             QStringLiteral("SELECT id, trial_id, position, scenario, attempt, recording, state, "
                            "started_utc, ended_utc, valid_lifts, lifts_json, note FROM scenario_runs "
                            "WHERE trial_id = ? ORDER BY id"),
             {trialId});
    while (q.next()) {
        StoredScenarioRun r;
        r.id = q.value(0).toLongLong();
        r.trialId = q.value(1).toLongLong();
        r.position = q.value(2).toInt();
        r.scenario = q.value(3).toString();
        r.attempt = q.value(4).toInt();
        r.recording = q.value(5).toString();
        r.state = parseScenarioRunState(q.value(6).toString()).value_or(ScenarioRunState::Interrupted);
        r.startedUtc = utcOf(q.value(7));
        r.endedUtc = optionalUtc(q.value(8));
        r.validLifts = q.value(9).toInt();
        r.lifts = liftsFromJson(q.value(10).toString().toUtf8());
        r.note = q.value(11).toString();
        out.append(r);
    }
    return out;
}

QList<StoredFile> TrialStore::files(qint64 trialId) const
{
    QList<StoredFile> out;
    QSqlQuery q = read(m_db,
                       QStringLiteral("SELECT id, trial_id, scenario_run_id, path, kind, size_bytes, sha256, "
                                      "registered_utc, %1 FROM files WHERE trial_id = ? ORDER BY id")
                           .arg(sensorcolumns::names()),
                       {trialId});
    while (q.next()) {
        StoredFile f;
        f.id = q.value(0).toLongLong();
        f.trialId = q.value(1).toLongLong();
        if (!q.value(2).isNull())
            f.scenarioRunId = q.value(2).toLongLong();
        f.path = q.value(3).toString();
        f.kind = parseTrialFileKind(q.value(4).toString()).value_or(TrialFileKind::Edf);
        if (!q.value(5).isNull())
            f.sizeBytes = q.value(5).toLongLong();
        f.sha256 = q.value(6).toString();
        f.registeredUtc = utcOf(q.value(7));
        f.sensor = sensorcolumns::read(q, 8);
        out.append(f);
    }
    return out;
}

QList<StoredResult> TrialStore::results(qint64 sessionId) const
{
    QList<StoredResult> out;
    QSqlQuery q = read(m_db,
                       QStringLiteral("SELECT id, session_id, computed_utc, format_version, json, subjects, "
                                      "peak_loaded, peak_unloaded, iemg_loaded, iemg_unloaded FROM results "
                                      "WHERE session_id = ? ORDER BY id"),
                       {sessionId});
    const auto value = [&q](int i) {
        return q.value(i).isNull() ? std::nullopt : std::optional(q.value(i).toDouble());
    };
    while (q.next()) {
        StoredResult r;
        r.id = q.value(0).toLongLong();
        r.sessionId = q.value(1).toLongLong();
        r.computedUtc = utcOf(q.value(2));
        r.formatVersion = q.value(3).toInt();
        r.json = q.value(4).toString().toUtf8();
        r.subjects = q.value(5).toInt();
        r.peakLoaded = value(6);
        r.peakUnloaded = value(7);
        r.iemgLoaded = value(8);
        r.iemgUnloaded = value(9);
        out.append(r);
    }
    return out;
}

} // namespace sare::storage
