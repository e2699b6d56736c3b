// Checks c, d and e of SocketCanVmTest.h: `sare emulate` and `sare record` on vcan0.
#include "SocketCanVmTest.h"

#include "CandumpRates.h"

#include "core/storage/RecordingReader.h"

#include <QDateTime>
#include <QJsonArray>

using sare::test::CandumpLog;
using sare::test::Program;
using sare::test::runTool;

namespace {

double nowS()
{
    return QDateTime::currentMSecsSinceEpoch() / 1000.0; // the clock candump stamps frames with
}

QStringList transitionsText(const QJsonObject &record)
{
    QStringList list;
    for (const QJsonValue v : record[QStringLiteral("transitions")].toArray()) {
        const QJsonObject t = v.toObject();
        list << QStringLiteral("%1->%2@%3")
                    .arg(t[QStringLiteral("from")].toString(), t[QStringLiteral("to")].toString())
                    .arg(t[QStringLiteral("at_s")].toDouble(), 0, 'f', 3);
    }
    return list;
}

bool reached(const QJsonObject &record, const QStringList &states)
{
    for (const QJsonValue v : record[QStringLiteral("transitions")].toArray())
        if (states.contains(v.toObject()[QStringLiteral("to")].toString()))
            return true;
    return false;
}

} // namespace

void TestSocketCanVm::recordArmed()
{
    if (!m_hasEmulate || !m_hasRecord)
        QSKIP("this sare has no 'emulate' or no 'record' command yet");
    auto dump = startCandump(QStringLiteral("armed-candump"));
    QVERIFY(dump);
    auto suit = startEmulate(QStringLiteral("armed-emulate"), QStringLiteral("loaded-assisted"));
    QVERIFY(suit);
    const QString edf = workPath(QStringLiteral("armed.edf"));
    auto rec = startRecord(QStringLiteral("armed-record"), edf, 10);
    QVERIFY(rec);
    const int rc = rec->finish(120000);
    const int suitRc = suit->terminate();
    dump->terminate();
    QVERIFY2(rc == 0, qPrintable(rec->describe()));
    QVERIFY2(suitRc == 0, qPrintable(suit->describe()));

    QString error;
    const QJsonObject r = rec->json(&error);
    QVERIFY2(error.isEmpty(), qPrintable(error));
    qInfo("record: %s", qPrintable(jsonText(r)));
    verifyNodesOnline(r, "sare record --json");
    if (QTest::currentTestFailed())
        return;
    QVERIFY2(reached(r, {"armed", "following", "assisting"}),
             qPrintable(QStringLiteral("never armed: %1").arg(transitionsText(r).join(' '))));
    const QJsonObject e = suit->json(&error);
    QVERIFY2(error.isEmpty(), qPrintable(error));
    qInfo("emulate: %s", qPrintable(jsonText(e)));
    QVERIFY(e[QStringLiteral("frames_sent")].toDouble() > 0);
    QVERIFY(e[QStringLiteral("frames_received")].toDouble() > 0);

    // Every periodic frame of the DBC at its rate, as the kernel timestamped it. The window is
    // the host's own command stream minus a second at the start (the session arming, the
    // first identity round) and a little at the end (its shutdown): both programs run in it.
    const CandumpLog log = CandumpLog::read(outPath(QStringLiteral("armed-candump.log")));
    const double from = log.first(0x100) + 1.0, to = log.last(0x100) - 0.2;
    QVERIFY2(to - from > 4.0,
             qPrintable(QStringLiteral("host commands on vcan0 for only %1 s").arg(to - from)));
    QStringList report, wrong;
    for (const PeriodicFrame &f : std::as_const(m_frames)) {
        const double expected = f.rateHz * (to - from);
        const qint64 n = log.count(f.id, from, to);
        // 10 % for the guest's scheduling (TCG on a shared machine: a sender that falls behind
        // and does not catch up shows here), one frame for where the window cuts the period.
        const double allowed = 0.10 * expected + 1.0;
        const QString line = QStringLiteral("%1 0x%2 %3/%4 frames = %5 Hz (DBC %6 Hz), longest gap %7 ms")
                                 .arg(f.name)
                                 .arg(f.id, 3, 16, QLatin1Char('0'))
                                 .arg(n)
                                 .arg(expected, 0, 'f', 1)
                                 .arg(n / (to - from), 0, 'f', 1)
                                 .arg(f.rateHz)
                                 .arg(log.longestGap(f.id, from, to) * 1000.0, 0, 'f', 1);
        report << line;
        if (std::abs(double(n) - expected) > allowed)
            wrong << line;
    }
    qInfo("over %.2f s of candump -L any:\n  %s", to - from, qPrintable(report.join(QStringLiteral("\n  "))));
    QVERIFY2(wrong.isEmpty(),
             qPrintable(QStringLiteral("rates off by more than 10 %:\n") + wrong.join('\n')));

    // The EDF+ reads back, through the command line as an analyst would.
    Program channels(QStringLiteral("armed-channels"), kSare, {"emg", "channels", edf, "--json"});
    QVERIFY(channels.start());
    QCOMPARE(channels.finish(60000), 0);
    const QJsonObject c = channels.json(&error);
    QVERIFY2(error.isEmpty(), qPrintable(error));
    QStringList names;
    for (const QJsonValue v : c[QStringLiteral("channels")].toArray())
        names << v.toObject()[QStringLiteral("name")].toString();
    qInfo("EDF+ channels: %s", qPrintable(names.join(QStringLiteral(", "))));
    QVERIFY2(names.contains(QStringLiteral("SKS pressure")) &&
                 names.contains(QStringLiteral("Actuator stroke")),
             qPrintable(names.join(", ")));
    const double seconds = r[QStringLiteral("recording")].toObject()[QStringLiteral("seconds")].toDouble();
    QVERIFY2(seconds > 5.0, qPrintable(jsonText(r)));
}

void TestSocketCanVm::linkLossDuringRecord()
{
    if (!m_hasEmulate || !m_hasRecord)
        QSKIP("this sare has no 'emulate' or no 'record' command yet");
    auto dump = startCandump(QStringLiteral("loss-candump"));
    QVERIFY(dump);
    auto suit = startEmulate(QStringLiteral("loss-emulate"), QStringLiteral("loaded-assisted"));
    QVERIFY(suit);
    const QString edf = workPath(QStringLiteral("loss.edf"));
    auto rec = startRecord(QStringLiteral("loss-record"), edf, 14);
    QVERIFY(rec);
    QVERIFY2(waitForFrame(QStringLiteral("loss-candump"), 0x100, 60000), qPrintable(rec->describe()));
    QTest::qWait(4000); // armed, lifting
    const double downAt = nowS();
    QCOMPARE(runTool(QStringLiteral("ip"), {"link", "set", "vcan0", "down"}), QString());
    QTest::qWait(2000);
    QCOMPARE(runTool(QStringLiteral("ip"), {"link", "set", "vcan0", "up"}), QString());
    const double upAt = nowS();
    const int rc = rec->finish(120000);
    const int suitRc = suit->terminate();
    dump->terminate();
    QVERIFY2(rc >= 0, qPrintable(rec->describe())); // a latched fault may end in 1; a crash not
    QVERIFY2(suitRc == 0, qPrintable(suit->describe()));

    QString error;
    const QJsonObject r = rec->json(&error);
    QVERIFY2(error.isEmpty(), qPrintable(error));
    qInfo("record: %s", qPrintable(jsonText(r)));
    qInfo("emulate: %s", qPrintable(jsonText(suit->json(&error))));
    qInfo("record stderr:\n%s", rec->err().right(3000).constData());

    // Detected: a fault latched for the silent sensor, and the controller in a safe state from
    // then on (no assisting without an acknowledge; record does not acknowledge).
    const QJsonArray faults = r[QStringLiteral("faults")].toArray();
    QVERIFY2(!faults.isEmpty(),
             qPrintable(QStringLiteral("no fault for the lost link: %1").arg(jsonText(r))));
    const QString finalState = r[QStringLiteral("controller_state")].toString();
    QVERIFY2(QStringList({"fault", "disarmed", "returning-home", "e-stop"}).contains(finalState),
             qPrintable(QStringLiteral("controller %1 after the link loss; %2")
                            .arg(finalState, transitionsText(r).join(' '))));

    // Back: both nodes online at the end, and frames of both sides on vcan0 after it came up.
    verifyNodesOnline(r, "sare record --json after the link came back");
    if (QTest::currentTestFailed())
        return;
    const CandumpLog log = CandumpLog::read(outPath(QStringLiteral("loss-candump.log")));
    QVERIFY2(log.last(0x110) > upAt, "no SKS frame from sare emulate after vcan0 came up");
    QVERIFY2(log.last(0x100) > upAt, "no command frame from sare record after vcan0 came up");
    qInfo("vcan0 down %.3f..%.3f; last SKS frame before %.3f, first after %.3f", downAt, upAt,
          log.last(0x110) < downAt ? log.last(0x110) : downAt, upAt);

    // The gap in the recording: what the file says about it.
    const sare::storage::Recording recording = sare::storage::RecordingReader().read(edf);
    const double startS = recording.start.toMSecsSinceEpoch() / 1000.0 + recording.startSubMillisecondS;
    QStringList events, inGap;
    for (const sare::storage::Event &ev : recording.events) {
        events << QStringLiteral("%1 s %2").arg(ev.timeS, 0, 'f', 3).arg(ev.text);
        if (startS + ev.timeS > downAt - 0.5 && startS + ev.timeS < upAt + 2.0)
            inGap << ev.text;
    }
    qInfo("EDF+ annotations (vcan0 down at %.3f s, up at %.3f s of the recording):\n  %s", downAt - startS,
          upAt - startS, qPrintable(events.join(QStringLiteral("\n  "))));
    QVERIFY2(!inGap.isEmpty(), "no annotation in the recording while vcan0 was down");
}

void TestSocketCanVm::fullTransmitQueue()
{
    if (!m_hasEmulate || !m_hasRecord)
        QSKIP("this sare has no 'emulate' or no 'record' command yet");
    // A vcan transmits at once (its qdisc is noqueue, so txqueuelen alone changes nothing); a
    // token bucket at about a real bus's frame rate with room for one frame gives it the full
    // queue of a controller on a saturated bus: writes then fail with ENOBUFS.
    QCOMPARE(runTool(QStringLiteral("ip"), {"link", "set", "vcan0", "down"}), QString());
    QCOMPARE(runTool(QStringLiteral("ip"), {"link", "set", "vcan0", "txqueuelen", "1"}), QString());
    QCOMPARE(runTool(QStringLiteral("ip"), {"link", "set", "vcan0", "up"}), QString());
    const QString tbf = runTool(QStringLiteral("tc"), {"qdisc", "replace", "dev", "vcan0", "root", "tbf",
                                                       "rate", "1100kbit", "burst", "256", "limit", "16"});
    if (!tbf.isEmpty())
        QSKIP(qPrintable(QStringLiteral("no token-bucket qdisc in this VM (sch_tbf): %1").arg(tbf)));
    auto suit = startEmulate(QStringLiteral("flood-emulate"), QStringLiteral("unloaded-unassisted"));
    QVERIFY(suit);
    const QString edf = workPath(QStringLiteral("flood.edf"));
    auto rec = startRecord(QStringLiteral("flood-record"), edf, 8);
    QVERIFY(rec);
    QTest::qWait(3000);
    // Two flooders with an identifier no node uses, ignoring their own ENOBUFS (-i).
    Program flood1(QStringLiteral("flood-1"), QStringLiteral("cangen"),
                   {"vcan0", "-g", "0", "-i", "-I", "7FF", "-L", "8"});
    Program flood2(QStringLiteral("flood-2"), QStringLiteral("cangen"),
                   {"vcan0", "-g", "0", "-i", "-I", "7FF", "-L", "8"});
    QVERIFY(flood1.start() && flood2.start());
    QTest::qWait(2000);
    flood1.terminate();
    flood2.terminate();
    const bool suitSurvived = suit->running();
    const int rc = rec->finish(120000);
    const int suitRc = suit->terminate();
    runTool(QStringLiteral("tc"), {"qdisc", "del", "dev", "vcan0", "root"});
    runTool(QStringLiteral("ip"), {"link", "set", "vcan0", "txqueuelen", "1000"});
    QVERIFY2(rc >= 0, qPrintable(rec->describe()));
    QVERIFY2(suitSurvived && suitRc == 0, qPrintable(suit->describe()));

    QString error;
    const QJsonObject r = rec->json(&error);
    QVERIFY2(error.isEmpty(), qPrintable(error));
    const QJsonObject e = suit->json(&error);
    qInfo("record: %s", qPrintable(jsonText(r)));
    qInfo("emulate: %s", qPrintable(jsonText(e)));
    const double failed =
        r[QStringLiteral("tx_failed")].toDouble() + r[QStringLiteral("tx_dropped")].toDouble();
    QVERIFY2(failed > 0, qPrintable(QStringLiteral("no send failure counted: %1").arg(jsonText(r))));
    QVERIFY2(e[QStringLiteral("write_failures")].toDouble() > 0,
             qPrintable(QStringLiteral("emulate counted no write failure: %1").arg(jsonText(e))));
}
