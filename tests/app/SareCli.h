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

// stdinBytes, when given, is written to the program's standard input, which is then closed.
inline CliRun runSare(const QStringList &args, int timeoutMs = 120000, const QByteArray *stdinBytes = nullptr)
{
    QProcess p;
    p.start(QStringLiteral(SARE_CLI_PATH), args);
    CliRun r;
    if (stdinBytes) {
        if (!p.waitForStarted())
            return r;
        p.write(*stdinBytes);
        p.closeWriteChannel();
    }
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
