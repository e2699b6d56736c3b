#pragma once
// The studio's one SQLite database (DESIGN §9): workers, fittings, parameter
// sets and the audit trail, in WAL mode with foreign keys on and a busy
// timeout, so the GUI and the CLI (two processes) and two instances in one
// process can share a file. Each instance has its own Qt Sql connection and
// must be used from the thread that opened it. The schema is versioned and
// migrated on a writable open (StudioSchema.h); the trials issue extends it.
// Another program's SQLite file is refused untouched (StudioFileIdentity.h). The same schema
// runs on a PostgreSQL server, opened by a postgresql:// URL wherever a file is taken
// (DatabaseLocation.h, SqlDialect.h; docs/architecture.md "Studio database on PostgreSQL").

#include "core/storage/AuditTrail.h"
#include "core/storage/DatabaseLocation.h"
#include "core/storage/StudioFileIdentity.h"
#include "core/storage/WorkerRegistry.h"

#include <QSqlDatabase>
#include <memory>

namespace sare::storage {

// A named set of controller parameter values, stored as the JSON of
// control::ParameterSetJson with that format's schema version.
struct ParameterSetRecord {
    qint64 id = 0;                  // 0 until stored
    std::optional<qint64> workerId; // none: a set not tied to a worker
    QString name;
    QDateTime savedUtc;
    QString savedBy;
    int schemaVersion = 1;
    QByteArray json;
};

class StudioDatabase : public WorkerRegistry {
public:
    // QStandardPaths::AppDataLocation + "/studio.sqlite" (the folder is created on open).
    static QString defaultPath();
    static int latestSchemaVersion();

    // `path`: an SQLite file, or a postgresql:// URL (DatabaseLocation.h), for both opens.
    // Opens for reading and writing: creates the schema in a new or empty file, migrates a studio
    // database to the latest schema and marks it with its application_id (StudioFileIdentity.h).
    // nullptr with *error, the file unchanged, for a file that is not a database, another
    // program's database, a database newer than this program, a read-only location.
    static std::unique_ptr<StudioDatabase> open(const QString &path, QString *error);
    // Opens an existing studio database of this program's schema and never writes to it:
    // SQLite's read-only mode, no migration, no journal-mode switch. nullptr with *error for
    // what open() refuses, an empty file, and an older schema (the words say how to upgrade).
    static std::unique_ptr<StudioDatabase> openReadOnly(const QString &path, QString *error);
    ~StudioDatabase() override;
    StudioDatabase(const StudioDatabase &) = delete;
    StudioDatabase &operator=(const StudioDatabase &) = delete;

    // The file, or the server URL without secrets (DatabaseLocation::display()).
    QString path() const { return m_path; }
    bool isServer() const { return m_location.isPostgres(); }
    bool isReadOnly() const { return m_readOnly; }
    int schemaVersion() const;
    // This instance's connection, for the later issues' tables (same thread only).
    QSqlDatabase connection() const { return m_db; }

    // WorkerRegistry
    QList<WorkerRecord> workers() const override;
    std::optional<qint64> addWorker(const WorkerRecord &worker, QString *error) override;
    std::optional<qint64> saveFitting(const FittingRecord &fitting, QString *error) override;
    std::optional<FittingRecord> latestFitting(qint64 workerId) const override;
    std::optional<WorkerRecord> worker(qint64 id) const;
    QList<FittingRecord> fittings(qint64 workerId) const;

    std::optional<qint64> saveParameterSet(const ParameterSetRecord &set, QString *error);
    // Newest first; all sets when workerId is nullopt.
    QList<ParameterSetRecord> parameterSets(std::optional<qint64> workerId) const;
    std::optional<ParameterSetRecord> parameterSet(qint64 id) const;

    std::optional<qint64> appendAudit(const AuditRecord &record, QString *error);
    QList<AuditRecord> auditTrail() const;
    AuditChainCheck verifyAuditChain() const;
    // The chain as verified when this instance opened the file (docs/architecture.md, "Audit
    // trail"): a broken or unverifiable trail refuses new entries, and the GUI says so.
    const AuditChainCheck &auditChainAtOpen() const { return m_auditAtOpen; }

private:
    StudioDatabase(DatabaseLocation location, QString connectionName, bool readOnly);
    static std::unique_ptr<StudioDatabase> openFile(const QString &path, bool readOnly, QString *error);
    bool connect(QString *error);
    bool connectToServer(QString *error);
    bool prepareForWriting(const StudioFileIdentity &identity, bool fresh, QString *error);
    bool checkReadable(const StudioFileIdentity &identity, QString *error);

    QString m_path;
    DatabaseLocation m_location;
    QString m_connectionName;
    bool m_readOnly = false;
    mutable QSqlDatabase m_db;
    AuditChainCheck m_auditAtOpen;
};

} // namespace sare::storage
