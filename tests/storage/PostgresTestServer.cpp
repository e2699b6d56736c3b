#include "tests/storage/PostgresTestServer.h"

#include "tests/storage/PostgresClusterAccount.h"
#include "tests/storage/PostgresSuperuser.h"

#include <QDeadlineTimer>
#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QProcess>
#include <QTemporaryDir>
#include <QThread>
#include <QUrl>

#include <csignal>
#include <sys/un.h>

namespace sare::storage::test {

namespace {

constexpr int kInitdbTimeoutMs = 60000;
constexpr int kReadyTimeoutMs = 30000;
constexpr int kStopTimeoutMs = 10000;

// Under /tmp, not QDir::tempPath(): TMPDIR may be long, and a socket path has at most
// sizeof(sockaddr_un::sun_path) - 1 bytes.
const char *const kRootTemplate = "/tmp/sare-pg-XXXXXX";

void setError(QString *error, const QString &text)
{
    if (error)
        *error = text;
}

} // namespace

PostgresTestServer::PostgresTestServer() = default;

PostgresTestServer::~PostgresTestServer()
{
    stop();
}

QString PostgresTestServer::binDir()
{
    return QStringLiteral("/usr/lib/postgresql/15/bin");
}

bool PostgresTestServer::isInstalled()
{
    return QFileInfo(binDir() + QStringLiteral("/initdb")).isExecutable();
}

void PostgresTestServer::setSetting(const QString &name, const QString &value)
{
    m_settings.append({name, value});
}

QString PostgresTestServer::rootDir() const
{
    return m_root ? m_root->path() : QString();
}

QString PostgresTestServer::socketDir() const
{
    return m_root ? m_root->filePath(QStringLiteral("s")) : QString();
}

QString PostgresTestServer::socketPath() const
{
    return m_root ? socketDir() + QStringLiteral("/.s.PGSQL.%1").arg(kPort) : QString();
}

QString PostgresTestServer::dataDir() const
{
    return m_root ? m_root->filePath(QStringLiteral("data")) : QString();
}

qint64 PostgresTestServer::postmasterPid() const
{
    return isRunning() ? m_postmaster->processId() : 0;
}

bool PostgresTestServer::isRunning() const
{
    return m_postmaster && m_postmaster->state() == QProcess::Running;
}

QString PostgresTestServer::logPath() const
{
    return m_root ? m_root->filePath(QStringLiteral("server.log")) : QString();
}

QString PostgresTestServer::logTail(int lines) const
{
    QFile log(logPath());
    if (!log.open(QIODevice::ReadOnly))
        return QStringLiteral("(no server log)");
    QStringList all = QString::fromLocal8Bit(log.readAll()).split(u'\n', Qt::SkipEmptyParts);
    if (all.size() > lines)
        all = all.mid(all.size() - lines);
    return all.join(u'\n');
}

bool PostgresTestServer::start(QString *error)
{
    QString ignored;
    QString &why = error ? *error : ignored;
    if (isRunning())
        return true;
    if (!isInstalled()) {
        why = QStringLiteral("PostgreSQL 15 is not installed: %1/initdb is missing (Debian package "
                             "postgresql-15, scripts/setup-debian.sh)")
                  .arg(binDir());
        return false;
    }
    if (!m_clusterMade && !makeCluster(&why))
        return false;
    // After a killed postmaster its old backends hold its shared memory until they notice;
    // postgres then refuses at once ("pre-existing shared memory block ... is still in use"),
    // and is started again until they have gone or the deadline passes.
    const QDeadlineTimer deadline(kReadyTimeoutMs);
    for (;;) {
        const qint64 logStart = QFileInfo(logPath()).size();
        if (!launchPostmaster(&why))
            return false;
        if (waitUntilReady(deadline, &why))
            return true;
        const bool exited = m_postmaster->state() == QProcess::NotRunning;
        stop();
        QFile log(logPath());
        const bool oldBackendsLinger = exited && log.open(QIODevice::ReadOnly) && log.seek(logStart) &&
                                       log.readAll().contains("is still in use");
        if (!oldBackendsLinger || deadline.hasExpired())
            return false;
        QThread::msleep(20);
    }
}

bool PostgresTestServer::launchPostmaster(QString *error)
{
    PostgresClusterAccount account;
    if (!account.resolve(error))
        return false;
    QStringList args{QStringLiteral("-D"), dataDir(),  QStringLiteral("-p"), QString::number(kPort),
                     QStringLiteral("-k"), socketDir()};
    // No TCP at all; the footprint of a server that holds a few test tables.
    QList<QPair<QString, QString>> settings{
        {QStringLiteral("listen_addresses"), QString()},
        {QStringLiteral("unix_socket_permissions"), QStringLiteral("0700")},
        {QStringLiteral("shared_buffers"), QStringLiteral("16MB")},
        {QStringLiteral("fsync"), QStringLiteral("off")},
        {QStringLiteral("full_page_writes"), QStringLiteral("off")},
        {QStringLiteral("max_connections"), QStringLiteral("40")}};
    settings += m_settings;
    for (const auto &[name, value] : settings)
        args << QStringLiteral("-c") << name + u'=' + value;

    m_postmaster = std::make_unique<QProcess>();
    account.prepare(*m_postmaster);
    m_postmaster->setWorkingDirectory(rootDir());
    m_postmaster->setProcessChannelMode(QProcess::MergedChannels);
    m_postmaster->setStandardOutputFile(logPath(), QIODevice::Append);
    m_postmaster->start(binDir() + QStringLiteral("/postgres"), args);
    if (!m_postmaster->waitForStarted()) {
        *error = QStringLiteral("cannot start %1/postgres: %2").arg(binDir(), m_postmaster->errorString());
        m_postmaster.reset();
        return false;
    }
    return true;
}

bool PostgresTestServer::makeCluster(QString *error)
{
    m_root = std::make_unique<QTemporaryDir>(QString::fromLatin1(kRootTemplate));
    if (!m_root->isValid()) {
        *error = QStringLiteral("cannot make a temporary folder from %1: %2")
                     .arg(QString::fromLatin1(kRootTemplate), m_root->errorString());
        m_root.reset();
        return false;
    }
    const QByteArray socketBytes = QFile::encodeName(socketPath());
    if (socketBytes.size() >= qsizetype(sizeof(sockaddr_un::sun_path))) {
        *error = QStringLiteral("the socket path %1 is %2 bytes, more than a Unix socket allows (%3)")
                     .arg(socketPath())
                     .arg(socketBytes.size())
                     .arg(sizeof(sockaddr_un::sun_path) - 1);
        return false;
    }
    if (!QDir(rootDir()).mkdir(QStringLiteral("s"))) {
        *error = QStringLiteral("cannot make the socket folder %1").arg(socketDir());
        return false;
    }
    PostgresClusterAccount account;
    if (!account.resolve(error) || !account.give(rootDir(), error) || !account.give(socketDir(), error))
        return false;
    // Trust on the socket only (its folder is the account's own, mode 0700); TCP is refused
    // even if listen_addresses were changed.
    if (!runTool(QStringLiteral("initdb"),
                 {QStringLiteral("-D"), dataDir(), QStringLiteral("-U"), user(),
                  QStringLiteral("--auth-local=trust"), QStringLiteral("--auth-host=reject"),
                  QStringLiteral("-E"), QStringLiteral("UTF8"), QStringLiteral("--locale=C"),
                  QStringLiteral("--no-sync")},
                 error))
        return false;
    m_clusterMade = true;
    return true;
}

bool PostgresTestServer::runTool(const QString &tool, const QStringList &args, QString *error)
{
    PostgresClusterAccount account;
    if (!account.resolve(error))
        return false;
    QProcess process;
    account.prepare(process);
    process.setWorkingDirectory(rootDir());
    process.setProcessChannelMode(QProcess::MergedChannels);
    process.setStandardOutputFile(logPath(), QIODevice::Append);
    process.start(binDir() + u'/' + tool, args);
    if (!process.waitForFinished(kInitdbTimeoutMs) || process.exitStatus() != QProcess::NormalExit ||
        process.exitCode() != 0) {
        *error = QStringLiteral("%1 (as %2) failed: %3; its log ends:\n%4")
                     .arg(tool, account.name(),
                          process.error() == QProcess::UnknownError
                              ? QStringLiteral("exit code %1").arg(process.exitCode())
                              : process.errorString(),
                          logTail());
        process.kill();
        process.waitForFinished();
        return false;
    }
    return true;
}

// Ready as pg_ctl -w judges it: postmaster.pid names our postmaster and says "ready".
bool PostgresTestServer::waitUntilReady(const QDeadlineTimer &deadline, QString *error)
{
    const QString pidFile = dataDir() + QStringLiteral("/postmaster.pid");
    while (!deadline.hasExpired()) {
        if (m_postmaster->state() != QProcess::Running) {
            *error = QStringLiteral("postgres exited (code %1) before it was ready; %2 ends:\n%3")
                         .arg(m_postmaster->exitCode())
                         .arg(logPath(), logTail());
            return false;
        }
        QFile file(pidFile);
        if (file.open(QIODevice::ReadOnly)) {
            const QList<QByteArray> lines = file.readAll().split('\n');
            if (lines.size() >= 8 && lines[0].trimmed().toLongLong() == m_postmaster->processId() &&
                lines[7].trimmed() == "ready" && QFileInfo::exists(socketPath()))
                return true;
        }
        m_postmaster->waitForFinished(10); // a short sleep that notices an exit at once
    }
    *error = QStringLiteral("postgres was not ready after %1 s; %2 ends:\n%3")
                 .arg(kReadyTimeoutMs / 1000)
                 .arg(logPath(), logTail());
    return false;
}

void PostgresTestServer::stop()
{
    if (!m_postmaster)
        return;
    if (m_postmaster->state() != QProcess::NotRunning) {
        ::kill(pid_t(m_postmaster->processId()), SIGQUIT);
        if (!m_postmaster->waitForFinished(kStopTimeoutMs)) {
            m_postmaster->kill();
            m_postmaster->waitForFinished();
        }
    }
    m_postmaster.reset();
}

PostgresSuperuser PostgresTestServer::superuser() const
{
    return PostgresSuperuser(socketDir(), kPort, user());
}

bool PostgresTestServer::checkRunning(QString *error) const
{
    if (isRunning())
        return true;
    setError(error, QStringLiteral("the test server is not running (start() first)"));
    return false;
}

bool PostgresTestServer::createDatabase(const QString &database, QString *error)
{
    return checkRunning(error) && superuser().createDatabase(database, error);
}

QString PostgresTestServer::url(const QString &database, QString *error)
{
    if (!createDatabase(database, error))
        return QString();
    return QStringLiteral("postgresql://%1@/%2?host=%3&port=%4")
        .arg(user(), database, QString::fromLatin1(QUrl::toPercentEncoding(socketDir(), "/")))
        .arg(kPort);
}

int PostgresTestServer::terminateConnections(const QString &database, QString *error)
{
    return checkRunning(error) ? superuser().terminateConnections(database, error) : -1;
}

bool PostgresTestServer::execAsSuperuser(const QString &database, const QString &sql, QString *error)
{
    return checkRunning(error) && superuser().exec(database, sql, error);
}

} // namespace sare::storage::test
