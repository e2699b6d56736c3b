#include "tests/storage/PostgresClusterAccount.h"

#include <QFile>
#include <QProcess>

#include <cerrno>
#include <csignal>
#include <cstring>
#include <grp.h>
#include <pwd.h>
#include <sys/prctl.h>
#include <unistd.h>

namespace sare::storage::test {

bool PostgresClusterAccount::resolve(QString *error)
{
    if (::geteuid() != 0) {
        const passwd *self = ::getpwuid(::geteuid());
        m_name = self ? QString::fromLocal8Bit(self->pw_name) : QString::number(::geteuid());
        m_switch = false;
        return true;
    }
    for (const char *candidate : {"postgres", "nobody"}) {
        if (const passwd *pw = ::getpwnam(candidate)) {
            m_name = QString::fromLatin1(candidate);
            m_uid = pw->pw_uid;
            m_gid = pw->pw_gid;
            m_switch = true;
            return true;
        }
    }
    *error = QStringLiteral("running as root, but neither the account \"postgres\" (package "
                            "postgresql-common) nor \"nobody\" exists to run PostgreSQL as");
    return false;
}

bool PostgresClusterAccount::give(const QString &path, QString *error) const
{
    if (!m_switch)
        return true;
    if (::chown(QFile::encodeName(path).constData(), m_uid, m_gid) != 0) {
        *error = QStringLiteral("cannot hand %1 to the account %2: %3")
                     .arg(path, m_name, QString::fromLocal8Bit(std::strerror(errno)));
        return false;
    }
    return true;
}

namespace {

// Runs in the forked child before exec: async-signal-safe calls only.
void failInChild(const char *what)
{
    const char prefix[] = "PostgresClusterAccount: cannot ";
    ssize_t ignored = ::write(STDERR_FILENO, prefix, sizeof prefix - 1);
    ignored = ::write(STDERR_FILENO, what, std::strlen(what));
    ignored = ::write(STDERR_FILENO, "\n", 1);
    (void)ignored;
    ::_exit(127);
}

} // namespace

void PostgresClusterAccount::prepare(QProcess &process) const
{
    const bool switchUser = m_switch;
    const uid_t uid = m_uid;
    const gid_t gid = m_gid;
    const pid_t parent = ::getpid();
    process.setChildProcessModifier([switchUser, uid, gid, parent] {
        if (switchUser) {
            if (::setgroups(1, &gid) != 0)
                failInChild("set the groups");
            if (::setgid(gid) != 0)
                failInChild("set the group id");
            if (::setuid(uid) != 0)
                failInChild("set the user id");
        }
        // After the user switch: the kernel clears the parent-death signal on a credential change.
        if (::prctl(PR_SET_PDEATHSIG, SIGQUIT) != 0)
            failInChild("set the parent-death signal");
        if (::getppid() != parent) // the test died before the signal was armed
            ::_exit(1);
    });
}

} // namespace sare::storage::test
