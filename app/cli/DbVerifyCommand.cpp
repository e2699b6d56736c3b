// sare db verify (docs/architecture.md, "Audit trail"): the studio database's audit trail
// checked entry by entry with its key, read-only (the file, its -wal and its key are left as
// they were), and with --against that the trail still holds the head a results.json or an EDF+
// recording recorded, so a trail cut back below it shows; on a study database every site's
// chain too (docs/multisite.md). Exit 0 intact, 1 broken or not verifiable (first bad entry
// named), 2 usage.

#include "app/cli/CommandLine.h"
#include "app/cli/Commands.h"
#include "app/cli/Output.h"

#include "core/storage/AuditTrail.h"
#include "core/storage/DatabaseLocation.h"
#include "core/storage/EdfReader.h"
#include "core/storage/ImportError.h"
#include "core/storage/StudioDatabase.h"
#include "core/study/SiteAuditChain.h"

#include <QAtomicInteger>
#include <QFile>
#include <QFileInfo>
#include <QJsonArray>
#include <QJsonDocument>
#include <QSqlDatabase>
#include <QSqlError>
#include <QSqlQuery>

namespace sare::cli {

namespace {

const char *const kUsage =
    R"(usage: sare db verify --db FILE|URL [--against results.json|recording.edf]... [--json]

Verifies the studio database's audit trail: every entry's HMAC-SHA-256 with the database's
key (kept outside the file, in the user's data folder under audit-keys/), the head and its
MAC, and the triggers that keep the trail append-only. The file is opened read-only.
On a study database (a postgresql:// URL, or a file sites pushed to), every site's audit
chain as it arrived is checked too, each with the key its site's first push brought; a
server's own trail that holds no entry and whose key is not on this machine is reported,
not counted as broken.

  --db FILE|URL   the studio database: a file, or postgresql://USER@HOST/DBNAME (the password
                  from ~/.pgpass or PGPASSWORD, never in the URL)
  --against FILE  a results.json or an EDF+ recording made with this database: the trail must
                  still hold the audit trail head it recorded (a trail truncated below it, or
                  rewritten up to it, is broken); may be given several times
  --json          one JSON object: intact, verifiable, entries, head_seq, first_bad_seq,
                  message, against[]

Exit status: 0 intact, 1 broken or not verifiable (the first bad entry named), 2 usage error.
  --json adds sites[]: site, intact, entries, head_seq, first_bad_seq, message.)";

// The head a file recorded, or why there is none.
std::optional<storage::AuditHeadStamp> stampOf(const QString &path, QString *why)
{
    QFile f(path);
    if (!f.open(QIODevice::ReadOnly)) {
        *why = QStringLiteral("%1 cannot be read: %2").arg(path, f.errorString());
        return std::nullopt;
    }
    const QByteArray head = f.peek(256);
    if (storage::EdfReader::looksLikeEdf(std::string_view(head.constData(), size_t(head.size())))) {
        f.close();
        try {
            const storage::Recording r = storage::EdfReader().read(path);
            QStringList texts;
            for (const storage::Event &e : r.events)
                if (e.timeS == 0.0)
                    texts << e.text;
            if (const auto stamp = storage::auditHeadFromAnnotations(texts))
                return stamp;
            *why = QStringLiteral("%1 has no audit head annotations at its start (made without a studio "
                                  "database, or before schema 8)")
                       .arg(path);
        } catch (const storage::ImportError &e) {
            *why = QStringLiteral("%1: %2").arg(path, e.message());
        }
        return std::nullopt;
    }
    QJsonParseError error{};
    const QJsonDocument doc = QJsonDocument::fromJson(f.readAll(), &error);
    if (error.error != QJsonParseError::NoError || !doc.isObject()) {
        *why = QStringLiteral("%1 is neither an EDF+ recording nor a results.json").arg(path);
        return std::nullopt;
    }
    const QJsonValue h = doc.object().value(QStringLiteral("audit_head"));
    if (!h.isObject()) {
        *why = QStringLiteral("%1 has no audit_head (made without a studio database, or before schema 8)")
                   .arg(path);
        return std::nullopt;
    }
    const QJsonObject o = h.toObject();
    const QJsonValue seq = o.value(QStringLiteral("seq"));
    const QJsonValue mac = o.value(QStringLiteral("mac"));
    if (!seq.isDouble() || seq.toDouble() < 0 || seq.toDouble() != double(qint64(seq.toDouble())) ||
        !mac.isString() || !o.value(QStringLiteral("database_id")).isString()) {
        *why = QStringLiteral(
                   "%1: audit_head needs database_id (text), seq (a whole number >= 0) and mac (text)")
                   .arg(path);
        return std::nullopt;
    }
    return storage::AuditHeadStamp{o.value(QStringLiteral("database_id")).toString(), qint64(seq.toDouble()),
                                   mac.toString()};
}

QString connectionName()
{
    static QAtomicInteger<quint64> counter;
    return QStringLiteral("sare-db-verify-%1").arg(counter.fetchAndAddRelaxed(1) + 1);
}

QJsonObject checkJson(const storage::AuditChainCheck &c)
{
    return {{"intact", c.intact},
            {"verifiable", c.verifiable},
            {"entries", c.rowsChecked},
            {"head_seq", double(c.headSeq)},
            {"first_bad_seq", c.intact ? QJsonValue() : QJsonValue(double(c.firstBadSeq))},
            {"message", c.message}};
}

// The site chains a study database holds (none on a site's own database).
bool verifySites(QSqlDatabase &db, QStringList &lines, QJsonArray &out)
{
    QString error;
    const auto checks = study::verifySiteChains(db, &error);
    if (!checks) {
        lines << QStringLiteral("site audit chains cannot be read: %1").arg(error);
        return false;
    }
    bool ok = true;
    for (const study::SiteChainCheck &c : *checks) {
        ok = ok && c.check.intact;
        QJsonObject entry = checkJson(c.check);
        entry.insert("site", c.site);
        out.append(entry);
        lines << QStringLiteral("site %1: audit chain %2: %3")
                     .arg(c.site, c.check.intact ? QStringLiteral("intact") : QStringLiteral("BROKEN"),
                          c.check.message);
    }
    return ok;
}

bool hasSitesTable(QSqlDatabase &db)
{
    QSqlQuery q(db);
    return q.exec(QStringLiteral("SELECT count(*) FROM sites"));
}

// What one verification found, file or server: the lines, the --against and site checks.
struct Findings {
    bool ok = true;
    QStringList lines;
    QJsonArray against;
    QJsonArray sites;
};

// Each file's recorded head against the trail.
void checkAgainst(QSqlDatabase &db, const QStringList &files, Findings &f)
{
    for (const QString &file : files) {
        QString why;
        const auto stamp = stampOf(file, &why);
        QJsonObject entry{{"file", file}};
        if (!stamp) {
            f.ok = false;
            entry.insert("intact", false);
            entry.insert("message", why);
            f.lines << QStringLiteral("against %1: cannot check: %2").arg(file, why);
        } else {
            const storage::AuditChainCheck c =
                storage::verifyAuditChainAgainst(db, *stamp, QFileInfo(file).fileName());
            f.ok = f.ok && c.intact;
            entry = checkJson(c);
            entry.insert("file", file);
            entry.insert("recorded_seq", double(stamp->seq));
            f.lines << QStringLiteral("against %1: %2: %3")
                           .arg(file, c.intact ? QStringLiteral("holds its head") : QStringLiteral("BROKEN"),
                                c.message);
        }
        f.against.append(entry);
    }
}

// The --against files and, on a study database, the site chains; then the report and its status.
int finish(QSqlDatabase &db, const QString &database, const storage::AuditChainCheck &chain,
           const QStringList &against, bool json, Findings &f)
{
    checkAgainst(db, against, f);
    if (hasSitesTable(db))
        f.ok = verifySites(db, f.lines, f.sites) && f.ok;
    if (json) {
        QJsonObject out = checkJson(chain);
        out.insert("database", database);
        out.insert("intact", f.ok);
        out.insert("chain_intact", chain.intact);
        out.insert("sites", f.sites);
        out.insert("against", f.against);
        printJson(out);
    } else {
        printText(f.lines.join(QLatin1Char('\n')));
    }
    return f.ok ? ExitOk : ExitFailure;
}

int verifyServer(const QString &url, const QStringList &against, bool json)
{
    QString error;
    const auto studio = storage::StudioDatabase::openReadOnly(url, &error);
    if (!studio)
        return runtimeFailure(error);
    QSqlDatabase db = studio->connection();
    const storage::AuditChainCheck chain = studio->verifyAuditChain();
    QSqlQuery q(db);
    const bool empty = q.exec(QStringLiteral("SELECT count(*) FROM audit_trail")) && q.next() &&
                       q.value(0).toLongLong() == 0;
    // A study server made by a push holds no entry of its own; its key stayed on the machine
    // that created the schema, so elsewhere it cannot be verified, and need not be.
    Findings f;
    f.ok = chain.intact || (empty && !chain.verifiable);
    f.lines << QStringLiteral("%1: own audit trail %2: %3")
                   .arg(studio->path(),
                        chain.intact ? QStringLiteral("intact")
                                     : (chain.verifiable ? QStringLiteral("BROKEN")
                                                         : QStringLiteral("not verifiable here")),
                        chain.message);
    return finish(db, studio->path(), chain, against, json, f);
}

int verify(const QString &dbPath, const QStringList &against, bool json)
{
    if (storage::isDatabaseUrl(dbPath))
        return verifyServer(dbPath, against, json);
    const QFileInfo info(dbPath);
    if (!info.exists())
        return runtimeFailure(QStringLiteral("%1: no such file").arg(dbPath));
    if (!info.isFile())
        return runtimeFailure(QStringLiteral("%1 is not a file").arg(dbPath));
    QFile f(dbPath);
    if (!f.open(QIODevice::ReadOnly))
        return runtimeFailure(QStringLiteral("%1 cannot be read: %2").arg(dbPath, f.errorString()));
    if (f.read(16) != QByteArrayLiteral("SQLite format 3\0"))
        return runtimeFailure(
            QStringLiteral("%1 is not a studio database: it is not an SQLite file").arg(dbPath));
    f.close();

    const QString name = connectionName();
    int code = ExitOk;
    {
        QSqlDatabase db = QSqlDatabase::addDatabase(QStringLiteral("QSQLITE"), name);
        db.setDatabaseName(info.absoluteFilePath());
        db.setConnectOptions(QStringLiteral("QSQLITE_OPEN_READONLY;QSQLITE_BUSY_TIMEOUT=5000"));
        if (!db.open()) {
            const QString why = db.lastError().text();
            db = QSqlDatabase();
            QSqlDatabase::removeDatabase(name);
            return runtimeFailure(QStringLiteral("%1 cannot be opened: %2").arg(dbPath, why));
        }
        const storage::AuditChainCheck chain = storage::verifyAuditChain(db);
        Findings f;
        f.ok = chain.intact;
        f.lines << (chain.intact ? QStringLiteral("%1: audit trail intact: %2").arg(dbPath, chain.message)
                                 : QStringLiteral("%1: audit trail %2: %3")
                                       .arg(dbPath,
                                            chain.verifiable ? QStringLiteral("BROKEN")
                                                             : QStringLiteral("NOT VERIFIABLE"),
                                            chain.message));
        code = finish(db, info.absoluteFilePath(), chain, against, json, f);
        db.close();
    }
    QSqlDatabase::removeDatabase(name);
    return code;
}

} // namespace

int runDbVerify(const QStringList &args)
{
    const QString usage = QString::fromUtf8(kUsage);
    struct Options {
        QString db;
        QStringList against;
        bool json = false;
    } o;
    const auto parse = [](const QStringList &rest, bool *help) {
        const CommandLine cl(rest, {QStringLiteral("db"), QStringLiteral("against")},
                             {QStringLiteral("json"), QStringLiteral("help")});
        Options out;
        *help = cl.flag(QStringLiteral("help"));
        if (*help)
            return out;
        if (!cl.positional().isEmpty())
            throw UsageError(QStringLiteral("unexpected argument '%1'").arg(cl.positional().first()));
        out.db = cl.requiredText(QStringLiteral("db"));
        if (out.db.trimmed().isEmpty())
            throw UsageError(QStringLiteral("--db needs a database file or URL"));
        out.against = cl.values(QStringLiteral("against"));
        for (const QString &a : out.against)
            if (a.trimmed().isEmpty())
                throw UsageError(QStringLiteral("--against needs a results.json or EDF+ file"));
        out.json = cl.flag(QStringLiteral("json"));
        return out;
    };
    if (const auto done = parseCommand(parse, args, usage, o))
        return *done;
    return verify(o.db, o.against, o.json);
}

} // namespace sare::cli
