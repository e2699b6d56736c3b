#pragma once
// Where a studio database is (docs/architecture.md, "Studio database on PostgreSQL"): an SQLite
// file (the embedded default), or a PostgreSQL database named by a libpq-style URL,
//   postgresql://[USER@][HOST][:PORT]/DBNAME[?host=/socket/dir&port=N&sslmode=M&connect_timeout=S]
// The password never appears in it: libpq takes it from PGPASSWORD or ~/.pgpass, so it is not
// on a command line (visible to every user in the process list) or in a log. A URL that holds
// one is refused, in words that say where it goes instead.

#include <QString>
#include <optional>

namespace sare::storage {

struct DatabaseLocation {
    enum class Kind { SqliteFile, Postgres };
    Kind kind = Kind::SqliteFile;
    QString path;  // SqliteFile: the file as given
    QString host;  // Postgres: a host name, or a socket directory (starts with '/'); empty: libpq's default
    int port = -1; // -1: libpq's default (PGPORT or 5432)
    QString user;  // empty: libpq's default (PGUSER or the login name)
    QString database; // Postgres: the database name
    QString options;  // Postgres: QPSQL connect options (sslmode, connect_timeout), ';'-separated

    bool isPostgres() const { return kind == Kind::Postgres; }
    // What messages and logs say: the file, or the URL without anything secret.
    QString display() const;
};

// True for text that is meant as a server URL (postgresql:// or postgres://).
bool isDatabaseUrl(const QString &text);

// nullopt with *error for an empty path, a URL with a password, an unknown parameter, no
// database name, a port that is not a number.
std::optional<DatabaseLocation> parseDatabaseLocation(const QString &text, QString *error);

} // namespace sare::storage

namespace sare::storage {

// For messages: a file's absolute path, a URL's display(); the text as given when it does not parse.
QString databaseDisplayName(const QString &text);
// A URL (whether its server has the database is learnt when it is opened), or a file that exists.
bool databaseExists(const QString &text);

} // namespace sare::storage
