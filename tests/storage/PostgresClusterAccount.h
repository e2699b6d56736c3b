#pragma once
// The account a test's PostgreSQL cluster runs as (docs/building.md, "PostgreSQL tests"): the
// test's own, or, when the test runs as root (CI does; initdb and postgres refuse root), the
// unprivileged "postgres" account of postgresql-common, else "nobody". Every server process it
// prepares dies with the test: SIGQUIT (PostgreSQL's immediate shutdown) when the test exits.

#include <QString>
#include <sys/types.h>

class QProcess;

namespace sare::storage::test {

class PostgresClusterAccount {
public:
    // The account for this process; false with *error when root finds neither account.
    bool resolve(QString *error);

    QString name() const { return m_name; }
    bool switchesUser() const { return m_switch; }

    // Hands PATH (a folder or file this process made) to the account; true when nothing to do.
    bool give(const QString &path, QString *error) const;
    // Makes PROCESS start as the account, with the parent-death signal set.
    void prepare(QProcess &process) const;

private:
    QString m_name;
    bool m_switch = false;
    uid_t m_uid = 0;
    gid_t m_gid = 0;
};

} // namespace sare::storage::test
