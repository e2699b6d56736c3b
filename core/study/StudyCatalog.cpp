#include "core/study/StudyCatalog.h"

#include "core/storage/SqlSupport.h"

#include <QCoreApplication>
#include <QDir>
#include <QFileInfo>
#include <QSqlQuery>
#include <QTimeZone>

namespace sare::study {

namespace {

QString tr(const char *text)
{
    return QCoreApplication::translate("sare::study::StudyCatalog", text);
}

QDateTime utc(const QVariant &v)
{
    QDateTime t = QDateTime::fromString(v.toString(), Qt::ISODateWithMs);
    t.setTimeZone(QTimeZone::utc());
    return t;
}

} // namespace

std::optional<qint64> createStudy(QSqlDatabase &db, const QString &name, const QString &fileStore,
                                  const QString &createdBy, QString *error)
{
    const QString n = name.trimmed();
    if (n.isEmpty()) {
        *error = tr("a study needs a name");
        return std::nullopt;
    }
    const QFileInfo store(fileStore);
    if (!store.isAbsolute() || !store.isDir() || !store.isWritable()) {
        *error = tr("the file store %1 must be an existing folder, given as an absolute path, that this "
                    "user can write (the study's recordings are kept there by content hash)")
                     .arg(fileStore);
        return std::nullopt;
    }
    storage::sql::ImmediateTransaction transaction(db);
    if (!transaction.begin(error))
        return std::nullopt;
    QSqlQuery q(db);
    q.prepare(QStringLiteral("SELECT count(*) FROM studies WHERE name = ?"));
    q.addBindValue(n);
    if (!storage::sql::execPrepared(q, error))
        return std::nullopt;
    if (q.next() && q.value(0).toLongLong() > 0) {
        *error = tr("there is already a study called %1").arg(n);
        return std::nullopt;
    }
    q.prepare(QStringLiteral(
        "INSERT INTO studies (name, file_store, created_utc, created_by) VALUES (?, ?, ?, ?)"));
    q.addBindValue(n);
    q.addBindValue(QDir::cleanPath(store.absoluteFilePath()));
    q.addBindValue(QDateTime::currentDateTimeUtc().toString(Qt::ISODateWithMs));
    q.addBindValue(storage::sql::notNull(createdBy));
    if (!storage::sql::execPrepared(q, error))
        return std::nullopt;
    const qint64 id = q.lastInsertId().toLongLong();
    if (!transaction.commit(error))
        return std::nullopt;
    return id;
}

QList<StudyRecord> studies(QSqlDatabase &db, QString *error)
{
    QList<StudyRecord> list;
    QSqlQuery q(db);
    if (!storage::sql::exec(
            q,
            QStringLiteral("SELECT id, name, file_store, created_utc, created_by FROM studies "
                           "ORDER BY name"),
            error))
        return list;
    while (q.next())
        list.append({q.value(0).toLongLong(), q.value(1).toString(), q.value(2).toString(), utc(q.value(3)),
                     q.value(4).toString()});
    return list;
}

std::optional<StudyRecord> resolveStudy(QSqlDatabase &db, const QString &name, QString *error)
{
    QString why;
    const QList<StudyRecord> all = studies(db, &why);
    if (!why.isEmpty()) {
        *error = why;
        return std::nullopt;
    }
    QStringList names;
    for (const StudyRecord &s : all) {
        if (!name.isEmpty() && s.name == name.trimmed())
            return s;
        names << s.name;
    }
    if (name.isEmpty() && all.size() == 1)
        return all.first();
    if (all.isEmpty())
        *error = tr("the database holds no study yet (sare db study --db URL --create NAME --file-store DIR "
                    "makes one)");
    else if (name.isEmpty())
        *error = tr("the database holds %1 studies (%2): name one with --study")
                     .arg(all.size())
                     .arg(names.join(", "));
    else
        *error = tr("the database holds no study called %1 (it holds: %2)").arg(name, names.join(", "));
    return std::nullopt;
}

QList<SiteRecord> sites(QSqlDatabase &db, QString *error)
{
    QList<SiteRecord> list;
    QSqlQuery q(db);
    if (!storage::sql::exec(
            q, QStringLiteral("SELECT id, name, database_id, first_push_utc FROM sites ORDER BY name"),
            error))
        return list;
    while (q.next())
        list.append({q.value(0).toLongLong(), q.value(1).toString(), q.value(2).toString(), utc(q.value(3))});
    return list;
}

std::optional<QList<StudySessionRef>> studySessions(QSqlDatabase &db, qint64 studyId,
                                                    const QStringList &siteNames, QString *error)
{
    QString why;
    const QList<SiteRecord> known = sites(db, &why);
    if (!why.isEmpty()) {
        *error = why;
        return std::nullopt;
    }
    QStringList knownNames;
    for (const SiteRecord &s : known)
        knownNames << s.name;
    for (const QString &s : siteNames)
        if (!knownNames.contains(s)) {
            *error = tr("no site called %1 has pushed to this database (sites: %2)")
                         .arg(s, knownNames.isEmpty() ? tr("none yet") : knownNames.join(", "));
            return std::nullopt;
        }
    QSqlQuery q(db);
    q.prepare(QStringLiteral(
        "SELECT s.id, s.site_id, t.name, s.uid, s.protocol_name, s.started_utc FROM sessions s"
        " JOIN sites t ON t.id = s.site_id WHERE s.study_id = ? ORDER BY t.name, s.started_utc, s.id"));
    q.addBindValue(studyId);
    if (!storage::sql::execPrepared(q, error))
        return std::nullopt;
    QList<StudySessionRef> list;
    while (q.next()) {
        StudySessionRef r{q.value(0).toLongLong(), q.value(1).toLongLong(), q.value(2).toString(),
                          q.value(3).toString(),   q.value(4).toString(),   utc(q.value(5))};
        if (siteNames.isEmpty() || siteNames.contains(r.site))
            list.append(r);
    }
    return list;
}

} // namespace sare::study
