// Simulated suits running at the same time must never share a bus (issue 7, "Isolation of the
// simulated suit"; docs/architecture.md, *Composition*): two real-time `sare simulate` and one
// offscreen `sare-studio --simulate` side by side each see only their own frames, and two runs
// asked for the same virtualcan port never end up on one bus — one serves it, the other is refused.
#include <QCoreApplication>
#include <QFile>
#include <QFileInfo>
#include <QHostAddress>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QJsonParseError>
#include <QProcess>
#include <QProcessEnvironment>
#include <QTcpServer>
#include <QTemporaryDir>
#include <QtTest>

#include <memory>
#include <vector>

namespace {

constexpr int kRunTimeoutMs = 60000;

struct Finished {
    int exitCode = -1; // -1: crashed, or hung and killed
    QByteArray out;
    QByteArray err;
    QString processError; // QProcess's own account when it did not exit normally
};

std::unique_ptr<QProcess> startProgram(const QString &program, const QStringList &args)
{
    auto p = std::make_unique<QProcess>();
    QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
    env.insert(QStringLiteral("QT_QPA_PLATFORM"), QStringLiteral("offscreen"));
    p->setProcessEnvironment(env);
    p->start(program, args);
    return p;
}

Finished finish(QProcess &p)
{
    Finished f;
    if (!p.waitForFinished(kRunTimeoutMs)) {
        f.processError = p.state() == QProcess::NotRunning ? p.errorString() : QStringLiteral("hung, killed");
        p.kill();
        p.waitForFinished();
    } else if (p.exitStatus() == QProcess::NormalExit) {
        f.exitCode = p.exitCode();
    } else {
        f.processError = p.errorString();
    }
    f.out = p.readAllStandardOutput();
    f.err = p.readAllStandardError();
    return f;
}

QJsonObject parseObject(const QByteArray &text, QString *error)
{
    QJsonParseError pe;
    const QJsonDocument doc = QJsonDocument::fromJson(text.trimmed(), &pe);
    if (pe.error != QJsonParseError::NoError || !doc.isObject()) {
        *error = QStringLiteral("not a JSON object (%1): %2").arg(pe.errorString(), QString::fromUtf8(text));
        return {};
    }
    return doc.object();
}

// sare-studio --status-json: one JSON line on stdout at exit (the last non-empty line).
QJsonObject lastJsonLine(const QByteArray &out, QString *error)
{
    const QList<QByteArray> lines = out.trimmed().split('\n');
    return parseObject(lines.isEmpty() ? QByteArray() : lines.last(), error);
}

qint64 frame(const QJsonObject &run, const char *name)
{
    return run[QStringLiteral("frames")].toObject()[QLatin1String(name)].toInteger(-1);
}

// One line per run, short enough that QtTest shows it whole: exit code, the frame counters and
// the faults from the JSON, and the start of stderr (Qt's and the program's own messages).
QString describe(const char *who, const Finished &f)
{
    QString line = QStringLiteral("%1: exit %2").arg(QLatin1String(who)).arg(f.exitCode);
    if (!f.processError.isEmpty())
        line += QStringLiteral(" (%1)").arg(f.processError);
    QString error;
    const QJsonObject o = f.out.trimmed().startsWith('{') ? parseObject(f.out, &error) : QJsonObject();
    if (o.contains(QStringLiteral("frames"))) {
        line += QStringLiteral("; frames sent %1 received %2 rejected %3 counter_gaps %4")
                    .arg(frame(o, "sent"))
                    .arg(frame(o, "received"))
                    .arg(frame(o, "rejected"))
                    .arg(frame(o, "counter_gaps"));
        QStringList faults;
        for (const QJsonValue &v : o[QStringLiteral("faults")].toArray())
            faults << v.toObject()[QStringLiteral("name")].toString();
        line += QStringLiteral("; faults [%1]; host_stalls %2")
                    .arg(faults.join(QStringLiteral(", ")))
                    .arg(o[QStringLiteral("host_stalls")].toInteger(-1));
    } else if (!f.out.isEmpty()) {
        line += QStringLiteral("; stdout: ") + QString::fromUtf8(f.out.trimmed().right(300));
    }
    if (!f.err.isEmpty())
        line += QStringLiteral("; stderr: ") + QString::fromUtf8(f.err.trimmed().left(400));
    return line;
}

QStringList simulateArgs(const QString &scenario, int seconds, const QString &out, int subject)
{
    return {QStringLiteral("simulate"),
            QStringLiteral("--scenario"),
            scenario,
            QStringLiteral("--duration"),
            QString::number(seconds),
            QStringLiteral("--out"),
            out,
            QStringLiteral("--subject"),
            QString::number(subject),
            QStringLiteral("--realtime"),
            QStringLiteral("--json")};
}

bool portIsFree(int port)
{
    QTcpServer probe;
    return probe.listen(QHostAddress::LocalHost, quint16(port));
}

} // namespace

class TestCrossTalk : public QObject {
    Q_OBJECT
private slots:
    void testConcurrentSimulatedSuitsKeepTheirOwnBus()
    {
        QTemporaryDir dir;
        QVERIFY(dir.isValid());
        const QString cli = QStringLiteral(SARE_CLI_PATH);
        const QString studio = QStringLiteral(SARE_STUDIO_PATH);
        const QString outA = dir.filePath(QStringLiteral("loaded-assisted.edf"));
        const QString outB = dir.filePath(QStringLiteral("unloaded-unassisted.edf"));

        // All three at once: each must stay on its own private (in-process) bus.
        auto a = startProgram(cli, simulateArgs(QStringLiteral("loaded-assisted"), 6, outA, 1));
        auto b = startProgram(cli, simulateArgs(QStringLiteral("unloaded-unassisted"), 6, outB, 2));
        auto s = startProgram(studio, {QStringLiteral("--simulate"), QStringLiteral("--quit-after"),
                                       QStringLiteral("6000"), QStringLiteral("--status-json")});
        const Finished ra = finish(*a);
        const Finished rb = finish(*b);
        const Finished rs = finish(*s);

        struct Sim {
            const char *who;
            const Finished &run;
            bool unassisted;
            QString out;
        };
        for (const Sim &sim : {Sim{"sare simulate loaded-assisted", ra, false, outA},
                               Sim{"sare simulate unloaded-unassisted", rb, true, outB}}) {
            const QString what = describe(sim.who, sim.run);
            QVERIFY2(sim.run.exitCode == 0, qPrintable(what));
            QString error;
            const QJsonObject o = parseObject(sim.run.out, &error);
            QVERIFY2(error.isEmpty(), qPrintable(error));
            QVERIFY2(frame(o, "sent") > 4000, qPrintable(what)); // ≈ 700 frames/s for 6 s
            QVERIFY2(frame(o, "rejected") == 0, qPrintable(what));
            QVERIFY2(frame(o, "counter_gaps") == 0, qPrintable(what));
            QVERIFY2(frame(o, "received") == frame(o, "sent"), qPrintable(what));
            const QJsonArray faults = o[QStringLiteral("faults")].toArray();
            if (sim.unassisted)
                QVERIFY2(faults.isEmpty(), qPrintable(what));
            else if (!faults.isEmpty())
                qInfo("%s latched %lld fault(s) (host_stalls %lld): %s", sim.who, qint64(faults.size()),
                      o[QStringLiteral("host_stalls")].toInteger(-1),
                      QJsonDocument(faults).toJson(QJsonDocument::Compact).constData());
            QVERIFY2(QFileInfo(sim.out).size() > 0, qPrintable(what));
        }

        const QString what = describe("sare-studio --simulate", rs);
        QVERIFY2(rs.exitCode == 0, qPrintable(what));
        QString error;
        const QJsonObject st = lastJsonLine(rs.out, &error);
        QVERIFY2(error.isEmpty(), qPrintable(error + QLatin1Char('\n') + what));
        QVERIFY2(st[QStringLiteral("connected")].toBool(), qPrintable(what));
        QVERIFY2(st[QStringLiteral("frames_received")].toInteger() > 1000, qPrintable(what));
        QVERIFY2(st[QStringLiteral("frames_rejected")].toInteger(-1) == 0, qPrintable(what));
        QVERIFY2(st[QStringLiteral("counter_gaps")].toInteger(-1) == 0, qPrintable(what));
        QVERIFY2(st[QStringLiteral("faults")].toInteger(-1) == 0, qPrintable(what)); // disarmed all along
    }

    void testSamePortIsServedByOneRunOnly()
    {
        // Two runs asked for the same virtualcan port at the same moment: exactly one serves it,
        // the other is refused before it touches the bus. The race between the two is the point,
        // so it is tried several times on fresh ports; a run needs only to outlive the other's
        // start, so 1 s of real time is enough overlap.
        constexpr int kRounds = 8;
        const int base = 40000 + int(QCoreApplication::applicationPid() % 1000);
        const QString cli = QStringLiteral(SARE_CLI_PATH);
        QStringList failures;
        int tried = 0;
        int failedRounds = 0;
        for (int round = 0; round < kRounds; ++round) {
            const int port = base + 1000 * round;
            if (!portIsFree(port))
                continue; // someone else's port: not this test's subject
            ++tried;
            QTemporaryDir dir;
            QVERIFY(dir.isValid());
            const QString out[2] = {dir.filePath(QStringLiteral("first.edf")),
                                    dir.filePath(QStringLiteral("second.edf"))};
            std::vector<std::unique_ptr<QProcess>> procs;
            for (int i = 0; i < 2; ++i)
                procs.push_back(
                    startProgram(cli, simulateArgs(QStringLiteral("unloaded-unassisted"), 1, out[i], i + 1) +
                                          QStringList{QStringLiteral("--port"), QString::number(port)}));
            const Finished r[2] = {finish(*procs[0]), finish(*procs[1])};
            const qsizetype failuresBefore = failures.size();

            const int winners = int(r[0].exitCode == 0) + int(r[1].exitCode == 0);
            const QString detail = QStringLiteral("round %1, port %2: %3 | %4")
                                       .arg(round)
                                       .arg(port)
                                       .arg(describe("first", r[0]), describe("second", r[1]));
            if (winners != 1) {
                failures << QStringLiteral("%1 runs succeeded (want exactly 1) — ").arg(winners) + detail;
                ++failedRounds;
                continue;
            }
            const int w = r[0].exitCode == 0 ? 0 : 1;
            const Finished &winner = r[w];
            const Finished &loser = r[1 - w];
            QString error;
            const QJsonObject o = parseObject(winner.out, &error);
            if (!error.isEmpty()) {
                failures << error.left(300) + QStringLiteral(" — ") + detail;
                ++failedRounds;
                continue;
            }
            if (frame(o, "rejected") != 0 || frame(o, "counter_gaps") != 0 ||
                frame(o, "received") != frame(o, "sent") || frame(o, "sent") <= 0)
                failures << QStringLiteral("the serving run saw foreign frames — ") + detail;
            if (loser.exitCode != 1 || !loser.err.contains("already served by another program"))
                failures << QStringLiteral("the refused run did not say the port is taken — ") + detail;
            if (QFileInfo::exists(out[1 - w]))
                failures << QStringLiteral("the refused run wrote a recording — ") + detail;
            failedRounds += failures.size() > failuresBefore ? 1 : 0;
        }
        if (tried == 0)
            QSKIP("no free port in this test's range");
        for (const QString &f : std::as_const(failures))
            qWarning("%s", qPrintable(f));
        QVERIFY2(
            failures.isEmpty(),
            qPrintable(QStringLiteral("%1 of %2 rounds failed (each above)").arg(failedRounds).arg(tried)));
    }
};

QTEST_GUILESS_MAIN(TestCrossTalk)
#include "tst_crosstalk.moc"
