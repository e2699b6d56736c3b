#pragma once
// Programs the SocketCAN VM test runs side by side (sare emulate, sare record, sare-studio,
// candump): each with its stdout and stderr kept, watched while it runs, and saved for the
// post-mortem into the directory run-in-vm.sh hands back to the host ($SARE_VM_OUT).
#include <QDeadlineTimer>
#include <QDir>
#include <QFile>
#include <QJsonDocument>
#include <QJsonObject>
#include <QJsonParseError>
#include <QProcess>
#include <QProcessEnvironment>
#include <QtTest>

#include <csignal>
#include <memory>

namespace sare::test {

class Program {
public:
    Program(QString name, QString program, QStringList args) : m_name(std::move(name))
    {
        QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
        env.insert(QStringLiteral("QT_QPA_PLATFORM"), QStringLiteral("offscreen"));
        m_process.setProcessEnvironment(env);
        m_process.setProgram(program);
        m_process.setArguments(args);
        QObject::connect(&m_process, &QProcess::readyReadStandardOutput,
                         [this] { m_out += m_process.readAllStandardOutput(); });
        QObject::connect(&m_process, &QProcess::readyReadStandardError,
                         [this] { m_err += m_process.readAllStandardError(); });
    }
    ~Program()
    {
        if (m_process.state() != QProcess::NotRunning) {
            m_process.kill();
            m_process.waitForFinished(5000);
        }
        save();
    }
    Program(const Program &) = delete;
    Program &operator=(const Program &) = delete;

    // stdout to a file instead of memory (candump's log).
    void setOutputFile(const QString &path) { m_process.setStandardOutputFile(path); }

    bool start()
    {
        m_process.start();
        m_started.start();
        return m_process.waitForStarted(10000);
    }

    // Waits (running the event loop) until stderr holds `text` or the program ended.
    bool waitForStderr(const QByteArray &text, int timeoutMs)
    {
        QDeadlineTimer deadline(timeoutMs);
        while (!m_err.contains(text) && m_process.state() != QProcess::NotRunning && !deadline.hasExpired())
            QTest::qWait(20);
        drain();
        return m_err.contains(text);
    }

    // Waits for the end; kills it (and says so) after timeoutMs. Returns the exit code, -1 when
    // it crashed or hung.
    int finish(int timeoutMs)
    {
        QDeadlineTimer deadline(timeoutMs);
        while (m_process.state() != QProcess::NotRunning && !deadline.hasExpired())
            QTest::qWait(20);
        if (m_process.state() != QProcess::NotRunning) {
            m_hung = true;
            m_process.kill();
            m_process.waitForFinished(5000);
        }
        drain();
        m_elapsedMs = m_started.elapsed();
        save();
        if (m_hung || m_process.exitStatus() != QProcess::NormalExit)
            return -1;
        return m_process.exitCode();
    }

    // SIGTERM (what a service manager sends), then finish().
    int terminate(int timeoutMs = 15000)
    {
        if (m_process.state() != QProcess::NotRunning)
            ::kill(pid_t(m_process.processId()), SIGTERM);
        return finish(timeoutMs);
    }

    bool running() const { return m_process.state() != QProcess::NotRunning; }
    bool hung() const { return m_hung; }
    qint64 elapsedMs() const { return m_elapsedMs; }
    const QByteArray &out() const { return m_out; }
    const QByteArray &err() const { return m_err; }
    QString describe() const
    {
        return QStringLiteral("%1 (%2 %3): exit %4, %5; stderr:\n%6")
            .arg(m_name, m_process.program(), m_process.arguments().join(QLatin1Char(' ')))
            .arg(m_process.exitCode())
            .arg(m_hung ? QStringLiteral("hung, killed")
                        : (m_process.exitStatus() == QProcess::NormalExit ? QStringLiteral("exited")
                                                                          : QStringLiteral("crashed")),
                 QString::fromUtf8(m_err.right(4000)));
    }

    // The last non-empty line of stdout as a JSON object (the --json result).
    QJsonObject json(QString *error) const
    {
        const QByteArray text = m_out.trimmed();
        QJsonParseError pe;
        QJsonDocument doc = QJsonDocument::fromJson(text, &pe);
        if (pe.error != QJsonParseError::NoError) // --status-json prints one line after others
            doc = QJsonDocument::fromJson(text.mid(text.lastIndexOf('\n') + 1), &pe);
        if (pe.error != QJsonParseError::NoError || !doc.isObject()) {
            *error = QStringLiteral("%1: stdout is not a JSON object (%2): %3")
                         .arg(m_name, pe.errorString(), QString::fromUtf8(text.right(2000)));
            return {};
        }
        return doc.object();
    }

private:
    void drain()
    {
        m_out += m_process.readAllStandardOutput();
        m_err += m_process.readAllStandardError();
    }
    void save() const
    {
        const QString dir = qEnvironmentVariable("SARE_VM_OUT");
        if (dir.isEmpty())
            return;
        for (const auto &[suffix, bytes] : {std::pair{".stdout", &m_out}, std::pair{".stderr", &m_err}}) {
            QFile f(QDir(dir).filePath(m_name + QLatin1String(suffix)));
            if (!bytes->isEmpty() && f.open(QIODevice::WriteOnly))
                f.write(*bytes);
        }
    }

    QString m_name;
    QProcess m_process;
    QByteArray m_out, m_err;
    QElapsedTimer m_started;
    qint64 m_elapsedMs = 0;
    bool m_hung = false;
};

// `ip ...` / `tc ...` as root in the VM; the command's output on failure.
inline QString runTool(const QString &tool, const QStringList &args)
{
    QProcess p;
    p.start(tool, args);
    if (!p.waitForFinished(30000)) {
        p.kill();
        p.waitForFinished();
        return QStringLiteral("%1 %2: hung").arg(tool, args.join(QLatin1Char(' ')));
    }
    if (p.exitStatus() != QProcess::NormalExit || p.exitCode() != 0)
        return QStringLiteral("%1 %2: exit %3: %4")
            .arg(tool, args.join(QLatin1Char(' ')))
            .arg(p.exitCode())
            .arg(QString::fromUtf8(p.readAllStandardError()));
    return {};
}

} // namespace sare::test
