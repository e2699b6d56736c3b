#pragma once
// Runs the built `sare` binary (SARE_CLI_PATH) for the command-line tests.
#include <QByteArray>
#include <QProcess>
#include <QStringList>

namespace sare::test {

struct CliRun {
    int exitCode = -1; // -1: crashed or hung (killed after the timeout)
    QByteArray out;
    QByteArray err;
};

inline CliRun runSare(const QStringList &args, int timeoutMs = 120000)
{
    QProcess p;
    p.start(QStringLiteral(SARE_CLI_PATH), args);
    CliRun r;
    if (!p.waitForFinished(timeoutMs)) {
        p.kill();
        p.waitForFinished();
        return r;
    }
    r.exitCode = p.exitStatus() == QProcess::NormalExit ? p.exitCode() : -1;
    r.out = p.readAllStandardOutput();
    r.err = p.readAllStandardError();
    return r;
}

} // namespace sare::test
