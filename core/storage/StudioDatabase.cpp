#include "core/storage/StudioDatabase.h"

#include "core/storage/SqlSupport.h"
#include "core/storage/StudioRecords.h"
#include "core/storage/StudioSchema.h"

#include <QAtomicInteger>
#include <QCoreApplication>
#include <QDir>
#include <QElapsedTimer>
#include <QFile>
#include <QFileInfo>
#include <QSqlError>
#include <QSqlQuery>
#include <QStandardPaths>
#include <QThread>
#include <QUrl>

namespace sare::storage {

namespace {

QString tr(const char *text)
{
    return QCoreApplication::translate("sare::storage::StudioDatabase", text);
}

QString uniqueConnectionName()
{
    static QAtomicInteger<quint64> counter;
    return QStringLiteral("sare-studio-db-%1").arg(counter.fetchAndAddRelaxed(1) + 1);
}

constexpr int busyTimeoutMs = 5000;

// A file that exists and is not empty must start with SQLite's magic string.
bool looksLikeSqlite(const QString &path, QString *why)
{
    QFile f(path);
    if (!f.open(QIODevice::ReadOnly)) {
        *why = f.errorString();
        return false;
    }
    if (f.size() == 0)
        return true;
    const QByteArray head = f.read(16);
    if (head == QByteArrayLiteral("SQLite format 3\0"))
        return true;
    *why = tr("it is not an SQLite database file");
    return false;
}

std::optional<QString> checkLocation(const QString &path)
{
    const QFileInfo info(path);
    if (info.exists() && info.isDir())
        return tr("%1 is a folder, not a database file").arg(path);
    const QString folder = info.absolutePath();
    if (!QDir().mkpath(folder))
        return tr("cannot create the folder %1 (read-only location?)").arg(folder);
    const QFileInfo folderInfo(folder);
    // SQLite writes the -wal and -shm files beside the database, so the folder must be writable.
    if (!folderInfo.isWritable())
        return tr("the folder %1 is read-only; the database needs to write there").arg(folder);
    if (info.exists()) {
        if (!info.isWritable())
            return tr("%1 is read-only").arg(path);
        QString why;
        if (!looksLikeSqlite(path, &why))
            return tr("%1 is not a SARE Studio database: %2").arg(path, why);
    }
    return std::nullopt;
}

// A read-only open reads what is there and makes nothing.
std::optional<QString> checkReadableFile(const QString &path)
{
    const QFileInfo info(path);
    if (!info.exists())
        return tr("%1: no such database file").arg(path);
    if (info.isDir())
        return tr("%1 is a folder, not a database file").arg(path);
    QString why;
    if (!looksLikeSqlite(path, &why))
        return tr("%1 is not a SARE Studio database: %2").arg(path, why);
    return std::nullopt;
}

bool pragma(QSqlDatabase &db, const QString &statement, const QString &expect, QString *error)
{
    QSqlQuery q(db);
    if (!sql::exec(q, statement, error))
        return false;
    if (expect.isEmpty())
        return true;
    const QString got = q.next() ? q.value(0).toString() : QString();
    if (got.compare(expect, Qt::CaseInsensitive) == 0)
        return true;
    *error = tr("'%1' gave '%2', not '%3'").arg(statement, got, expect);
    return false;
}

// Two programs opening a new database file at once (tst_concurrenttrials): the switch to WAL
// needs the file to itself, and SQLite refuses it with "database is locked" (or leaves the old
// mode) without waiting in the busy handler. Ask again for up to the busy timeout.
bool enableWal(QSqlDatabase &db, QString *error)
{
    QElapsedTimer waited;
    waited.start();
    for (;;) {
        if (pragma(db, QStringLiteral("PRAGMA journal_mode = WAL"), QStringLiteral("wal"), error))
            return true;
        if (!error->contains(QLatin1String("locked")) || waited.elapsed() > busyTimeoutMs)
            return false;
        QThread::msleep(10);
    }
}

} // namespace

QString StudioDatabase::defaultPath()
{
    return QStandardPaths::writableLocation(QStandardPaths::AppDataLocation) +
           QStringLiteral("/studio.sqlite");
}

int StudioDatabase::latestSchemaVersion()
{
    return latestStudioSchemaVersion();
}

StudioDatabase::StudioDatabase(DatabaseLocation location, QString connectionName, bool readOnly)
    : m_path(location.display()), m_location(std::move(location)),
      m_connectionName(std::move(connectionName)), m_readOnly(readOnly)
{
}

std::unique_ptr<StudioDatabase> StudioDatabase::open(const QString &path, QString *error)
{
    return openFile(path, false, error);
}

std::unique_ptr<StudioDatabase> StudioDatabase::openReadOnly(const QString &path, QString *error)
{
    return openFile(path, true, error);
}

// What the file is, is read before anything is written (docs/architecture.md, "Studio database").
std::unique_ptr<StudioDatabase> StudioDatabase::openFile(const QString &path, bool readOnly, QString *error)
{
    QString why;
    const auto fail = [&](const QString &message) {
        if (error)
            *error = tr("Cannot open the studio database %1: %2").arg(path, message);
        return std::unique_ptr<StudioDatabase>();
    };
    if (path.trimmed().isEmpty())
        return fail(tr("no path given"));
    std::optional<DatabaseLocation> location = parseDatabaseLocation(path, &why);
    if (!location) {
        if (error)
            *error = tr("Cannot open the studio database: %1").arg(why);
        return nullptr;
    }
    std::unique_ptr<StudioDatabase> self;
    bool fresh = false;
    if (location->isPostgres()) {
        self.reset(new StudioDatabase(*location, uniqueConnectionName(), readOnly));
        if (!self->connectToServer(&why)) {
            if (error)
                *error = tr("Cannot open the studio database %1: %2").arg(self->m_path, why);
            return nullptr;
        }
    } else {
        if (const auto problem = readOnly ? checkReadableFile(path) : checkLocation(path))
            return fail(*problem);
        const QFileInfo info(path);
        fresh = !info.exists() || info.size() == 0;
        location->path = info.absoluteFilePath();
        self.reset(new StudioDatabase(*location, uniqueConnectionName(), readOnly));
        if (!self->connect(&why))
            return fail(why);
    }
    const std::optional<StudioFileIdentity> identity = identifyStudioFile(self->m_db, &why);
    if (!identity)
        return fail(why);
    if (identity->kind == StudioFileKind::Foreign)
        return fail(foreignDatabaseMessage(self->m_path, *identity));
    fresh = fresh || (location->isPostgres() && identity->kind == StudioFileKind::Empty);
    if (readOnly ? !self->checkReadable(*identity, &why) : !self->prepareForWriting(*identity, fresh, &why))
        return fail(why);
    self->m_auditAtOpen = storage::verifyAuditChain(self->m_db);
    return self;
}

// Only connection settings: none of these writes to the file.
bool StudioDatabase::connect(QString *error)
{
    m_db = QSqlDatabase::addDatabase(QStringLiteral("QSQLITE"), m_connectionName);
    if (!m_db.isValid()) {
        *error = tr("the Qt SQLite driver (QSQLITE) is not available");
        return false;
    }
    m_db.setDatabaseName(m_path);
    QString options = QStringLiteral("QSQLITE_BUSY_TIMEOUT=%1").arg(busyTimeoutMs);
    if (m_readOnly)
        options += QStringLiteral(";QSQLITE_OPEN_READONLY");
    // SQLite reads a WAL database through a -shm file, which it cannot create in a folder this
    // process cannot write. With no -wal beside the file, no writer is at work there: the file
    // is read as immutable (no locks, no -shm).
    if (m_readOnly && !QFileInfo(QFileInfo(m_path).absolutePath()).isWritable() &&
        !QFileInfo::exists(m_path + QStringLiteral("-wal"))) {
        m_db.setDatabaseName(QUrl::fromLocalFile(m_path).toString(QUrl::FullyEncoded) +
                             QStringLiteral("?immutable=1"));
        options += QStringLiteral(";QSQLITE_OPEN_URI");
    }
    m_db.setConnectOptions(options);
    if (!m_db.open()) {
        *error = m_db.lastError().text();
        return false;
    }
    return pragma(m_db, QStringLiteral("PRAGMA busy_timeout = %1").arg(busyTimeoutMs), {}, error) &&
           pragma(m_db, QStringLiteral("PRAGMA foreign_keys = ON"), {}, error) &&
           pragma(m_db, QStringLiteral("PRAGMA foreign_keys"), QStringLiteral("1"), error) &&
           pragma(m_db, QStringLiteral("PRAGMA synchronous = NORMAL"), {}, error) &&
           (!m_readOnly || pragma(m_db, QStringLiteral("PRAGMA query_only = ON"), {}, error));
}

// Over QPSQL: the password, when one is needed, comes from libpq's PGPASSWORD or ~/.pgpass.
bool StudioDatabase::connectToServer(QString *error)
{
    m_db = QSqlDatabase::addDatabase(QStringLiteral("QPSQL"), m_connectionName);
    if (!m_db.isValid()) {
        *error = tr("the Qt PostgreSQL driver (QPSQL) is not available: install libqt6sql6-psql");
        return false;
    }
    if (!m_location.host.isEmpty())
        m_db.setHostName(m_location.host);
    if (m_location.port > 0)
        m_db.setPort(m_location.port);
    if (!m_location.user.isEmpty())
        m_db.setUserName(m_location.user);
    m_db.setDatabaseName(m_location.database);
    m_db.setConnectOptions(m_location.options);
    if (!m_db.open()) {
        *error = m_db.lastError().databaseText().trimmed();
        if (error->isEmpty())
            *error = m_db.lastError().text();
        return false;
    }
    QSqlQuery q(m_db);
    // The migrations' notices ("… will create implicit sequence") are not the operator's concern.
    return sql::exec(q, QStringLiteral("SET client_min_messages = warning"), error) &&
           (!m_readOnly ||
            sql::exec(q, QStringLiteral("SET SESSION CHARACTERISTICS AS TRANSACTION READ ONLY"), error));
}

bool StudioDatabase::prepareForWriting(const StudioFileIdentity &identity, bool fresh, QString *error)
{
    if (m_location.isPostgres())
        return migrateStudioSchema(m_db, latestStudioSchemaVersion(), error);
    // A new file is switched to WAL first: two programs may be creating it at once (enableWal).
    // An existing one is migrated first, in the journal mode it has, so that a migration that
    // fails rolls back to the bytes that were there.
    if (fresh && !enableWal(m_db, error))
        return false;
    if (!migrateStudioSchema(m_db, latestStudioSchemaVersion(), error))
        return false;
    if (!fresh && !enableWal(m_db, error))
        return false;
    // A database of an earlier version (or one just created) gets its application_id now.
    if (identity.kind != StudioFileKind::Studio && !markAsStudioDatabase(m_db, error))
        return false;
    // Checks of a writable database at the latest schema (the audit chain) belong here.
    return true;
}

bool StudioDatabase::checkReadable(const StudioFileIdentity &identity, QString *error)
{
    if (identity.kind == StudioFileKind::Empty) {
        *error = tr("%1 is empty: it holds no studio database yet (sare fit, sare trial run --db or "
                    "sare-studio --database create one; sare db push creates a study server's)")
                     .arg(m_path);
        return false;
    }
    const std::optional<int> version = readStudioSchemaVersion(m_db, error);
    if (!version)
        return false;
    const int latest = latestStudioSchemaVersion();
    if (*version > latest) {
        *error = tr("the database has schema version %1, newer than the %2 this program knows; it was "
                    "written by a newer SARE Studio and is left untouched")
                     .arg(*version)
                     .arg(latest);
        return false;
    }
    if (*version < latest) {
        *error = tr("the database has schema version %1, older than the %2 this program reads; open it "
                    "once with a program that writes to it (sare-studio --database FILE, sare fit or "
                    "sare trial run --db FILE) to upgrade it, then try again")
                     .arg(*version)
                     .arg(latest);
        return false;
    }
    return true;
}

StudioDatabase::~StudioDatabase()
{
    m_db.close();
    m_db = QSqlDatabase();
    QSqlDatabase::removeDatabase(m_connectionName);
}

int StudioDatabase::schemaVersion() const
{
    QString error;
    return readStudioSchemaVersion(m_db, &error).value_or(0);
}

QList<WorkerRecord> StudioDatabase::workers() const
{
    return records::workers(m_db);
}

std::optional<qint64> StudioDatabase::addWorker(const WorkerRecord &worker, QString *error)
{
    return records::addWorker(m_db, worker, error);
}

std::optional<qint64> StudioDatabase::saveFitting(const FittingRecord &fitting, QString *error)
{
    return records::saveFitting(m_db, fitting, error);
}

std::optional<FittingRecord> StudioDatabase::latestFitting(qint64 workerId) const
{
    const QList<FittingRecord> all = records::fittings(m_db, workerId, 1);
    if (all.isEmpty())
        return std::nullopt;
    return all.first();
}

std::optional<WorkerRecord> StudioDatabase::worker(qint64 id) const
{
    return records::worker(m_db, id);
}

QList<FittingRecord> StudioDatabase::fittings(qint64 workerId) const
{
    return records::fittings(m_db, workerId, -1);
}

std::optional<qint64> StudioDatabase::saveParameterSet(const ParameterSetRecord &set, QString *error)
{
    return records::saveParameterSet(m_db, set, error);
}

QList<ParameterSetRecord> StudioDatabase::parameterSets(std::optional<qint64> workerId) const
{
    return records::parameterSets(m_db, workerId, std::nullopt);
}

std::optional<ParameterSetRecord> StudioDatabase::parameterSet(qint64 id) const
{
    const QList<ParameterSetRecord> found = records::parameterSets(m_db, std::nullopt, id);
    if (found.isEmpty())
        return std::nullopt;
    return found.first();
}

std::optional<qint64> StudioDatabase::appendAudit(const AuditRecord &record, QString *error)
{
    return appendAuditRecord(m_db, record, error);
}

QList<AuditRecord> StudioDatabase::auditTrail() const
{
    QString error;
    return readAuditTrail(m_db, &error);
}

AuditChainCheck StudioDatabase::verifyAuditChain() const
{
    return storage::verifyAuditChain(m_db);
}

} // namespace sare::storage
