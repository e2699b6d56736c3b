#pragma once
// Shared by the push tests (docs/multisite.md): site databases made by the real `sare trial run
// --simulate` on a short protocol, audit entries appended through the studio database, a study
// on a private PostgreSQL server (PostgresTestServer), raw SQL on either side, and the site's
// chain rewritten with its own key, as someone holding the laptop and its key file could.

#include "core/storage/AuditChainVerifier.h"
#include "core/storage/AuditKeyStore.h"
#include "core/storage/StudioDatabase.h"
#include "tests/app/SareCli.h"
#include "tests/storage/AuditTamperRig.h"
#include "tests/storage/PostgresTestServer.h"
#include "tests/trial/ShortProtocol.h"

#include <QJsonDocument>
#include <QJsonObject>
#include <QSqlQuery>
#include <QTemporaryDir>

namespace push_rig {

using sare::test::runSare;

// A site database with `sessions` one-subject sessions and `auditEntries` audit entries.
inline bool makeSite(const QTemporaryDir &dir, const QString &name, int sessions, int auditEntries,
                     QString *error, int seed = 1)
{
    const QString protocol = sare::test::writeShortProtocol(dir);
    const QString db = dir.filePath(name + QStringLiteral(".sqlite"));
    for (int i = 0; i < sessions; ++i) {
        const auto run = runSare(
            {QStringLiteral("trial"), QStringLiteral("run"), QStringLiteral("--simulate"),
             QStringLiteral("--subjects"), QStringLiteral("1"), QStringLiteral("--seed"),
             QString::number(seed + i), QStringLiteral("--protocol"), protocol, QStringLiteral("--db"), db,
             QStringLiteral("--out"), dir.filePath(QStringLiteral("%1-out-%2").arg(name).arg(i))});
        if (run.exitCode != 0) {
            *error = QString::fromUtf8(run.err);
            return false;
        }
    }
    const auto studio = sare::storage::StudioDatabase::open(db, error);
    if (!studio)
        return false;
    for (int i = 1; i <= auditEntries; ++i)
        if (!studio->appendAudit(audit_rig::entry(i), error))
            return false;
    return true;
}

inline QJsonObject json(const sare::test::CliRun &run)
{
    return QJsonDocument::fromJson(run.out).object();
}

inline sare::test::CliRun push(const QString &site, const QString &to, const QString &siteName = {})
{
    QStringList args{QStringLiteral("db"),    QStringLiteral("push"),
                     QStringLiteral("--db"),  site,
                     QStringLiteral("--to"),  to,
                     QStringLiteral("--json")};
    if (!siteName.isEmpty())
        args << QStringLiteral("--site") << siteName;
    return runSare(args);
}

// One number from the study database, through a studio database connection of the test's own.
inline qint64 count(const QString &url, const QString &sql)
{
    QString error;
    const auto db = sare::storage::StudioDatabase::openReadOnly(url, &error);
    if (!db)
        qFatal("%s", qPrintable(error));
    QSqlQuery q(db->connection());
    if (!q.exec(sql) || !q.next())
        qFatal("%s: %s", qPrintable(sql), qPrintable(q.lastError().text()));
    return q.value(0).toLongLong();
}

// Every pushed table holds each global id once.
inline bool oneCopyOfEach(const QString &url, QString *which)
{
    for (const char *t : {"workers", "fittings", "parameter_sets", "sessions", "trials", "scenario_runs",
                          "files", "results", "emg_attachments"}) {
        const QString table = QString::fromLatin1(t);
        if (count(url, QStringLiteral("SELECT count(*) - count(DISTINCT uid) FROM %1").arg(table)) != 0) {
            *which = table;
            return false;
        }
    }
    return true;
}

// The site's chain from entry `from` on rewritten with its key (content changed by `edit`), and
// the head sealed again: a chain that verifies at the site, as its holder can make one.
inline bool rewriteWithKey(const QString &sitePath, qint64 from, qint64 keepUpTo,
                           const std::function<void(sare::storage::AuditRecord &)> &edit, QString *error)
{
    using namespace sare::storage;
    QList<AuditRecord> rows;
    QString databaseId;
    qint64 keyedFrom = 1;
    {
        const auto db = StudioDatabase::open(sitePath, error);
        if (!db)
            return false;
        rows = db->auditTrail();
        QSqlDatabase c = db->connection();
        const auto id = readDatabaseId(c, error);
        if (!id)
            return false;
        databaseId = *id;
        QSqlQuery q(c);
        q.exec(QStringLiteral("SELECT keyed_from_seq FROM audit_head"));
        q.next();
        keyedFrom = q.value(0).toLongLong();
    }
    const auto key = loadAuditKey(databaseId, error);
    if (!key)
        return false;
    QStringList statements;
    for (const AuditTrigger &t : auditTriggers())
        statements << QStringLiteral("DROP TRIGGER %1").arg(t.name);
    statements << QStringLiteral("DELETE FROM audit_trail WHERE seq >= %1").arg(from);
    QString previous = from > 1 ? rows[from - 2].hash : QString();
    qint64 last = from - 1;
    for (AuditRecord r : rows) {
        if (r.seq < from || r.seq > keepUpTo)
            continue;
        edit(r);
        r.previousHash = previous;
        r.hash = auditRowMac(*key, previous, r);
        statements << QStringLiteral(
                          "INSERT INTO audit_trail VALUES (%1, %2, %3, %4, %5, %6, %7, %8, %9, %10, %11)")
                          .arg(r.seq)
                          .arg(audit_rig::quoted(r.whenUtc.toString(Qt::ISODateWithMs)),
                               audit_rig::quoted(r.who), audit_rig::quoted(r.role), audit_rig::quoted(r.key))
                          .arg(QString::number(r.oldValue, 'g', 17), QString::number(r.newValue, 'g', 17),
                               audit_rig::quoted(r.unit), audit_rig::quoted(r.context),
                               audit_rig::quoted(r.previousHash), audit_rig::quoted(r.hash));
        previous = r.hash;
        last = r.seq;
    }
    statements << QStringLiteral("UPDATE audit_head SET last_seq = %1, last_hash = %2, head_mac = %3")
                      .arg(last)
                      .arg(audit_rig::quoted(previous),
                           audit_rig::quoted(auditHeadMac(*key, databaseId, last, previous, keyedFrom)));
    for (const AuditTrigger &t : auditTriggers())
        statements << t.sql;
    return audit_rig::rawSql(sitePath, statements, error);
}

} // namespace push_rig
