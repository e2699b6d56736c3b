#pragma once
// Small helpers over Qt Sql for the studio database: run a statement and turn
// a failure into one line of text, and an IMMEDIATE transaction (it takes the
// write lock at once, so two processes never both read then write) that rolls
// back unless committed. Both work on SQLite and on PostgreSQL (SqlDialect.h).

#include <QSqlDatabase>
#include <QSqlQuery>
#include <QString>

namespace sare::storage::sql {

// The driver's words for the last failure of q (or of db), e.g. "file is not a database".
QString errorText(const QSqlQuery &q);

// Qt binds a null QString as SQL NULL; the NOT NULL text columns want ''.
inline QString notNull(const QString &text)
{
    return text.isNull() ? QStringLiteral("") : text;
}

bool exec(QSqlQuery &q, const QString &statement, QString *error);
// BEGIN of a transaction that only reads but must see one state throughout (the audit chain
// and its head): SQLite's deferred BEGIN already does; PostgreSQL needs REPEATABLE READ.
QString beginReadStatement(const QSqlDatabase &db);
bool execPrepared(QSqlQuery &q, QString *error);

// The advisory lock key every studio writer takes on PostgreSQL ('SARE' in ASCII).
inline constexpr qint64 kStudioWriterLock = 0x53415245;

// On PostgreSQL: BEGIN and the studio's advisory writer lock (kStudioWriterLock).
class ImmediateTransaction {
public:
    explicit ImmediateTransaction(QSqlDatabase &db) : m_db(db) {}
    ~ImmediateTransaction();
    ImmediateTransaction(const ImmediateTransaction &) = delete;
    ImmediateTransaction &operator=(const ImmediateTransaction &) = delete;

    bool begin(QString *error);
    bool commit(QString *error);

private:
    QSqlDatabase &m_db;
    bool m_open = false;
};

} // namespace sare::storage::sql
