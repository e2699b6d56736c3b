#include "core/study/PushedRows.h"

#include "core/storage/SqlSupport.h"

#include <QCoreApplication>
#include <QSqlField>
#include <QSqlQuery>

#include <stdexcept>

namespace sare::study {

namespace sql = storage::sql;

namespace {

QString tr(const char *text)
{
    return QCoreApplication::translate("sare::study::PushedRows", text);
}

// Columns a push sets itself, never copies.
bool ownColumn(const QString &name)
{
    return name == QLatin1String("id") || name == QLatin1String("uid") || name == QLatin1String("site_id");
}

// A statement the driver refuses to prepare says why, not the later "EXECUTE ()" of QPSQL.
bool prepare(QSqlQuery &q, const QString &statement, QString *error)
{
    if (q.prepare(statement))
        return true;
    *error = sql::errorText(q);
    return false;
}

// SQLite and PostgreSQL hand back a value as different QVariant types (qlonglong or int, a
// double's shortest text either way): the text compares them.
bool sameValue(const QVariant &a, const QVariant &b)
{
    if (a.isNull() || b.isNull())
        return a.isNull() == b.isNull();
    return a.toString() == b.toString();
}

} // namespace

const PushedTable &pushedTable(const QString &table)
{
    static const std::vector<PushedTable> all{
        {QStringLiteral("workers"), {}},
        {QStringLiteral("fittings"), {{QStringLiteral("worker_id"), QStringLiteral("workers")}}},
        {QStringLiteral("parameter_sets"), {{QStringLiteral("worker_id"), QStringLiteral("workers")}}},
        {QStringLiteral("sessions"), {}},
        {QStringLiteral("trials"),
         {{QStringLiteral("session_id"), QStringLiteral("sessions")},
          {QStringLiteral("worker_id"), QStringLiteral("workers")},
          {QStringLiteral("parameter_set_id"), QStringLiteral("parameter_sets")}}},
        {QStringLiteral("scenario_runs"), {{QStringLiteral("trial_id"), QStringLiteral("trials")}}},
        {QStringLiteral("files"),
         {{QStringLiteral("trial_id"), QStringLiteral("trials")},
          {QStringLiteral("scenario_run_id"), QStringLiteral("scenario_runs")}}},
        {QStringLiteral("emg_attachments"),
         {{QStringLiteral("scenario_run_id"), QStringLiteral("scenario_runs")},
          {QStringLiteral("file_id"), QStringLiteral("files")}}},
        {QStringLiteral("results"), {{QStringLiteral("session_id"), QStringLiteral("sessions")}}}};
    for (const PushedTable &t : all)
        if (t.table == table)
            return t;
    throw std::invalid_argument("not a pushed table");
}

PushedRows::PushedRows(QSqlDatabase &site, QSqlDatabase &server, QString siteDatabaseId, qint64 siteId)
    : m_site(site), m_server(server), m_databaseId(std::move(siteDatabaseId)), m_siteId(siteId)
{
}

QString PushedRows::uidOf(const QString &table, qint64 localId) const
{
    return QStringLiteral("%1/%2/%3").arg(m_databaseId, table).arg(localId);
}

std::optional<qint64> PushedRows::serverIdOf(const QString &table, qint64 localId, QString *error)
{
    const QString uid = uidOf(table, localId);
    if (const auto it = m_ids.constFind(uid); it != m_ids.constEnd())
        return *it;
    QSqlQuery q(m_server);
    q.prepare(QStringLiteral("SELECT id FROM %1 WHERE uid = ?").arg(table));
    q.addBindValue(uid);
    if (!sql::execPrepared(q, error))
        return std::nullopt;
    if (!q.next()) {
        *error = tr("the site's %1 row %2 is not in the study database").arg(table).arg(localId);
        return std::nullopt;
    }
    const qint64 id = q.value(0).toLongLong();
    m_ids.insert(uid, id);
    return id;
}

std::optional<std::vector<QSqlRecord>> PushedRows::siteRows(const QString &table, const QString &where,
                                                            const QVariantList &binds, QString *error) const
{
    QSqlQuery q(m_site);
    q.setForwardOnly(true);
    q.prepare(QStringLiteral("SELECT * FROM %1 WHERE %2 ORDER BY id").arg(table, where));
    for (const QVariant &b : binds)
        q.addBindValue(b);
    if (!sql::execPrepared(q, error))
        return std::nullopt;
    std::vector<QSqlRecord> rows;
    while (q.next())
        rows.push_back(q.record());
    return rows;
}

bool PushedRows::copy(const PushedTable &spec, const std::vector<QSqlRecord> &rows, RowCounts &counts,
                      QString *error, const Adjust &adjust)
{
    for (const QSqlRecord &row : rows) {
        const qint64 localId = row.value(QStringLiteral("id")).toLongLong();
        QSqlRecord values;
        for (int i = 0; i < row.count(); ++i)
            if (!ownColumn(row.fieldName(i)))
                values.append(row.field(i));
        for (const auto &[column, parent] : spec.references) {
            const QVariant local = values.value(column);
            if (local.isNull())
                continue;
            QString why;
            const std::optional<qint64> id = serverIdOf(parent, local.toLongLong(), &why);
            if (!id) {
                *error = tr("%1 row %2: %3").arg(spec.table).arg(localId).arg(why);
                return false;
            }
            values.setValue(column, *id);
        }
        if (adjust && !adjust(localId, values, error))
            return false;
        const QString uid = uidOf(spec.table, localId);
        QSqlQuery q(m_server);
        q.prepare(QStringLiteral("SELECT * FROM %1 WHERE uid = ?").arg(spec.table));
        q.addBindValue(uid);
        if (!sql::execPrepared(q, error))
            return false;
        QStringList columns;
        for (int i = 0; i < values.count(); ++i)
            columns << values.fieldName(i);
        if (q.next()) {
            const QSqlRecord held = q.record();
            const qint64 id = held.value(QStringLiteral("id")).toLongLong();
            m_ids.insert(uid, id);
            QStringList changed;
            for (const QString &c : columns)
                if (!sameValue(held.value(c), values.value(c)))
                    changed << c;
            q.finish();
            if (changed.isEmpty()) {
                ++counts.unchanged;
                continue;
            }
            QStringList sets;
            for (const QString &c : changed)
                sets << c + QStringLiteral(" = ?");
            if (!prepare(q, QStringLiteral("UPDATE %1 SET %2 WHERE id = ?").arg(spec.table, sets.join(", ")),
                         error))
                return false;
            for (const QString &c : changed)
                q.addBindValue(values.value(c));
            q.addBindValue(id);
            if (!sql::execPrepared(q, error)) {
                *error = tr("%1 row %2: %3").arg(spec.table).arg(localId).arg(*error);
                return false;
            }
            ++counts.updated;
            continue;
        }
        q.finish();
        QStringList marks;
        for (int i = 0; i < columns.size() + 2; ++i)
            marks << QStringLiteral("?");
        if (!prepare(q,
                     QStringLiteral("INSERT INTO %1 (%2, uid, site_id) VALUES (%3)")
                         .arg(spec.table, columns.join(", "), marks.join(", ")),
                     error))
            return false;
        for (int i = 0; i < values.count(); ++i)
            q.addBindValue(values.value(i));
        q.addBindValue(uid);
        q.addBindValue(m_siteId);
        if (!sql::execPrepared(q, error)) {
            *error = tr("%1 row %2: %3").arg(spec.table).arg(localId).arg(*error);
            return false;
        }
        m_ids.insert(uid, q.lastInsertId().toLongLong());
        ++counts.inserted;
    }
    return true;
}

} // namespace sare::study
