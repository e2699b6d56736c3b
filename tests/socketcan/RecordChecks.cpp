// Checks c, d and f of SocketCanVmTest.h: `sare emulate` and `sare record` on vcan0.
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

// The record report without its per-frame table (printed on its own where needed).
QString summary(QJsonObject record)
{
    record.remove(QStringLiteral("frames"));
    return jsonText(record);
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
    // The emulated CPUs now and then leave the sensor silent for over 20 ms before the session is
    // armed: sensor silence latches, and record (which never acknowledges) cannot arm. That is the VM's
    // timing, not the path under test: said, and run once more. A second time is a failure.
    std::unique_ptr<Program> suit, rec;
    CandumpLog log;
    QJsonObject r;
    QString edf, tag;
    for (int attempt = 1; attempt <= 2; ++attempt) {
        tag = attempt == 1 ? QStringLiteral("armed") : QStringLiteral("armed-again");
        auto dump = startCandump(tag + QLatin1String("-candump"));
        QVERIFY(dump);
        suit = startEmulate(tag + QLatin1String("-emulate"), QStringLiteral("loaded-assisted"));
        QVERIFY(suit);
        edf = workPath(tag + QLatin1String(".edf"));
        rec = startRecord(tag + QLatin1String("-record"), edf, 10);
        QVERIFY(rec);
        const int rc = rec->finish(120000);
        const int suitRc = suit->terminate();
        log = stopCandump(*dump, tag + QLatin1String("-candump"));
        QVERIFY2(rc == 0, qPrintable(rec->describe()));
        QVERIFY2(suitRc == 0, qPrintable(suit->describe()));
        QString error;
        r = rec->json(&error);
        QVERIFY2(error.isEmpty(), qPrintable(error));
        qInfo("record: %s", qPrintable(summary(r)));
        const QJsonArray faults = r[QStringLiteral("faults")].toArray();
        if (attempt == 1 && !reached(r, {"armed", "following", "assisting"}) && !faults.isEmpty()) {
            qWarning("fault %s latched before arming (%s): the VM's timing; once more",
                     qPrintable(faults.first().toObject()[QStringLiteral("code")].toString()),
                     qPrintable(jsonText(faults.first().toObject())));
            continue;
        }
        break;
    }
    verifyNodesOnline(r, "sare record --json");
    if (QTest::currentTestFailed())
        return;
    QVERIFY2(reached(r, {"armed", "following", "assisting"}),
             qPrintable(QStringLiteral("never armed: %1").arg(transitionsText(r).join(' '))));
    // Nothing went wrong on the bus: every frame accepted, every write taken.
    for (const char *key : {"frames_rejected", "tx_failed", "tx_dropped", "bus_errors"})
        QVERIFY2(r[QLatin1String(key)].toDouble() == 0,
                 qPrintable(QStringLiteral("%1: %2").arg(key, summary(r))));
    QString error;
    const QJsonObject e = suit->json(&error);
    QVERIFY2(error.isEmpty(), qPrintable(error));
    qInfo("emulate: %s", qPrintable(jsonText(e)));
    QVERIFY(e[QStringLiteral("frames_sent")].toDouble() > 0);
    QVERIFY(e[QStringLiteral("frames_received")].toDouble() > 0);

    // Every periodic frame of the DBC at its rate, as the kernel timestamped it. The window is
    // the host's own command stream minus a second at the start (the session arming, the
    // first identity round) and a little at the end (its shutdown): both programs run in it.
    QVERIFY2(log.dropped == 0,
             qPrintable(QStringLiteral("candump lost %1 frames: no rates from it").arg(log.dropped)));
    const double from = log.first(0x100) + 1.0, to = log.last(0x100) - 0.2;
    QVERIFY2(to - from > 4.0,
             qPrintable(QStringLiteral("host commands on vcan0 for only %1 s").arg(to - from)));
    QStringList report, wrong;
    const qint64 sksFrames = log.count(0x110, from, to);
    for (const PeriodicFrame &f : std::as_const(m_frames)) {
        const double expected = f.rateHz * (to - from);
        const qint64 n = log.count(f.id, from, to);
        // 10 % for the guest's scheduling (TCG on a shared machine: a sender that falls behind
        // and does not catch up shows here), one frame for where the window cuts the period.
        double low = expected * 0.9 - 1.0, high = expected * 1.1 + 1.0;
        QString bound;
        if (f.name == QLatin1String("ActuatorCommand")) {
            // The host answers every SKS frame with a command, and ticks once more whenever
            // 3 ms pass without one (ControlLoop): with a steady sensor that is 500 Hz; with the
            // VM's bursty one (gaps of 3 ms and more, then a burst) up to one more per 3 ms of
            // each gap. Not fewer than the sensor frames, not more than that budget.
            low = std::max(low, 0.98 * double(sksFrames));
            high = double(sksFrames) + double(log.tickBudget(0x110, from, to, 0.003)) + 1.0;
            bound = QStringLiteral(" [%1, %2]").arg(low, 0, 'f', 0).arg(high, 0, 'f', 0);
        }
        const QString line = QStringLiteral("%1 0x%2 %3/%4 frames%5 = %6 Hz (DBC %7 Hz), longest gap %8 ms")
                                 .arg(f.name)
                                 .arg(f.id, 3, 16, QLatin1Char('0'))
                                 .arg(n)
                                 .arg(expected, 0, 'f', 1)
                                 .arg(bound)
                                 .arg(n / (to - from), 0, 'f', 1)
                                 .arg(f.rateHz)
                                 .arg(log.longestGap(f.id, from, to) * 1000.0, 0, 'f', 1);
        report << line;
        if (double(n) < low || double(n) > high)
            wrong << line;
    }
    qInfo("over %.2f s of candump -L any:\n  %s", to - from, qPrintable(report.join(QStringLiteral("\n  "))));
    QVERIFY2(wrong.isEmpty(), qPrintable(QStringLiteral("rates off:\n") + wrong.join('\n')));

    // The EDF+ reads back, through the command line as an analyst would.
    Program channels(tag + QLatin1String("-channels"), kSare, {"emg", "channels", edf, "--json"});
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
    // `ip` itself takes up to a second to start in the VM: the kernel's timestamps of the last
    // frame before and the first after say when the bus really stopped and started again.
    QCOMPARE(runTool(QStringLiteral("ip"), {"link", "set", "vcan0", "down"}), QString());
    const double downDone = nowS();
    QTest::qWait(2000);
    const double upFrom = nowS();
    QCOMPARE(runTool(QStringLiteral("ip"), {"link", "set", "vcan0", "up"}), QString());
    const int rc = rec->finish(120000);
    const int suitRc = suit->terminate();
    const CandumpLog log = stopCandump(*dump, QStringLiteral("loss-candump"));
    QVERIFY2(rc >= 0, qPrintable(rec->describe())); // a latched fault may end in 1; a crash not
    QVERIFY2(suitRc == 0, qPrintable(suit->describe()));

    QString error;
    const QJsonObject r = rec->json(&error);
    QVERIFY2(error.isEmpty(), qPrintable(error));
    const QJsonObject e = suit->json(&error);
    qInfo("record: %s", qPrintable(summary(r)));
    qInfo("emulate: %s", qPrintable(jsonText(e)));
    const double gapFrom = log.lastBefore(0x110, downDone), gapTo = log.firstAfter(0x110, upFrom);
    QVERIFY2(gapFrom > 0 && gapTo > gapFrom, "no gap in the SKS frames around the link loss");
    qInfo("vcan0 down: SKS frames stopped at %.3f, came back at %.3f (%.3f s); host commands back %.3f s "
          "after the SKS frames",
          gapFrom, gapTo, gapTo - gapFrom, log.firstAfter(0x100, upFrom) - gapTo);

    // The controller safe from then on: record never acknowledges, so no assisting after a fault.
    const QString finalState = r[QStringLiteral("controller_state")].toString();
    QVERIFY2(QStringList({"fault", "disarmed", "returning-home", "e-stop"}).contains(finalState),
             qPrintable(QStringLiteral("controller %1 after the link loss; %2")
                            .arg(finalState, transitionsText(r).join(' '))));
    // Back: both nodes online at the end, the host's frames on vcan0 again.
    verifyNodesOnline(r, "sare record --json after the link came back");
    if (QTest::currentTestFailed())
        return;
    QVERIFY2(log.firstAfter(0x100, upFrom) > 0, "no command frame from sare record after vcan0 came up");

    // The gap in the recording: what the file says about it, and how soon. The recording's
    // clock: its start (the header's, with the sub-second start of the first record) plus the
    // onset; the session's at_s count from the "recording start (URL)" annotation.
    const sare::storage::Recording recording = sare::storage::RecordingReader().read(edf);
    const double startS = recording.start.toMSecsSinceEpoch() / 1000.0 + recording.startSubMillisecondS;
    QStringList events;
    double originS = 0, sksOfflineS = 0, sksOnlineS = 0;
    for (const sare::storage::Event &ev : recording.events) {
        events << QStringLiteral("%1 s %2").arg(ev.timeS, 0, 'f', 3).arg(ev.text);
        const double at = startS + ev.timeS;
        if (ev.text.startsWith(QLatin1String("recording start (")))
            originS = at;
        if (ev.text == QLatin1String("SKS node offline") && at > gapFrom && sksOfflineS == 0)
            sksOfflineS = at;
        if (ev.text == QLatin1String("SKS node online") && at > gapTo && sksOnlineS == 0)
            sksOnlineS = at;
    }
    qInfo("EDF+ annotations (SKS frames stopped at %.3f s, back at %.3f s of the recording):\n  %s",
          gapFrom - startS, gapTo - startS, qPrintable(events.join(QStringLiteral("\n  "))));
    QVERIFY2(sksOfflineS > 0, "the recording does not say that the SKS node went offline");
    QVERIFY2(sksOnlineS > 0, "the recording does not say that the SKS node came back");
    // How late the annotations may be, from how they are made: the link marks a node offline
    // 250 ms (node timeout) after its last frame, checked every 50 ms; record sees it in the
    // link statistics, published every 500 ms, and polls them every 20 ms. A node back online
    // is seen at the next publication. Plus 300 ms for the VM: its stalls (record's "host
    // stall" annotations) and the emulated CPUs shared with emulate and candump; with the
    // host's two cores loaded 6x by other builds, up to 258 ms past the 500 ms were measured.
    const double vm = 0.300;
    const double offlineBound = 0.250 + 0.050 + 0.500 + 0.020 + vm, onlineBound = 0.500 + 0.020 + vm;
    qInfo("SKS node offline %.0f ms after its last frame (bound %.0f ms), online %.0f ms after its first "
          "(bound %.0f ms)",
          (sksOfflineS - gapFrom) * 1000, offlineBound * 1000, (sksOnlineS - gapTo) * 1000,
          onlineBound * 1000);
    QVERIFY2(sksOfflineS - gapFrom < offlineBound, "the SKS node's silence was annotated late");
    QVERIFY2(sksOnlineS - gapTo < onlineBound, "the SKS node's return was annotated late");

    // Detected by the controller: sensor silence within its sensor timeout (20 ms) unless a fault
    // was latched already. The controller restarts its timeouts after each host stall (a gap of
    // over 10 ms between two runs of the control loop: no news about the nodes), and the VM
    // stalls every few tens of milliseconds, so silence is noticed only after the first 20 ms
    // without a stall: 70 to 240 ms measured here, 500 ms allowed. And the
    // VM's stalls alone latch sensor silence within seconds now and then: then the safe state
    // was reached before the link loss, which is said, not hidden.
    bool latchedBefore = false, detected = false;
    for (const QJsonValue v : r[QStringLiteral("faults")].toArray()) {
        const QJsonObject f = v.toObject();
        const double at = originS + f[QStringLiteral("at_s")].toDouble();
        if (at < gapFrom) {
            latchedBefore = true;
            qInfo("fault %s latched %.3f s before the link loss (value %g, limit %g)",
                  qPrintable(f[QStringLiteral("code")].toString()), gapFrom - at,
                  f[QStringLiteral("value")].toDouble(), f[QStringLiteral("limit")].toDouble());
        } else if (f[QStringLiteral("code")].toString() == QLatin1String("sensor-silence")) {
            detected = true;
            qInfo("sensor silence %.0f ms after the last SKS frame", (at - gapFrom) * 1000);
            QVERIFY2(at - gapFrom < 0.5, "sensor silence latched late");
        }
    }
    QVERIFY2(detected || latchedBefore,
             qPrintable(QStringLiteral("no fault for the silent sensor: %1").arg(summary(r))));
    // What the link made of the interface going down: a SocketCAN socket stays open on a down
    // interface, so the link may stay "connected" and only count the writes the kernel refused
    // ("Network is down"): said here, for the report.
    qInfo("link: %s at the end (%s); %g writes refused, %g dropped, %g bus errors, %g reconnects; "
          "annotations naming the link: %s",
          qPrintable(r[QStringLiteral("link_state")].toString()),
          qPrintable(r[QStringLiteral("link_text")].toString()), r[QStringLiteral("tx_failed")].toDouble(),
          r[QStringLiteral("tx_dropped")].toDouble(), r[QStringLiteral("bus_errors")].toDouble(),
          r[QStringLiteral("reconnects")].toDouble(),
          qPrintable(events.filter(QStringLiteral("link")).join(QStringLiteral("; "))));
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
    // The nodes and the host at normal priority, as the flooders are: with SCHED_FIFO (the
    // default of both) they win the queue against the flood nearly every time, and a full queue
    // is what this check is about.
    qputenv("SARE_NO_REALTIME", "1");
    auto suit = startEmulate(QStringLiteral("flood-emulate"), QStringLiteral("unloaded-unassisted"));
    const QString edf = workPath(QStringLiteral("flood.edf"));
    auto rec = startRecord(QStringLiteral("flood-record"), edf, 8);
    qunsetenv("SARE_NO_REALTIME");
    QVERIFY(suit);
    QVERIFY(rec);
    // The flood while the recording runs, not while record is still starting (seconds in the VM).
    QVERIFY2(rec->waitForStderr("record: connected", 60000), qPrintable(rec->describe()));
    QTest::qWait(1500);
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
    qInfo("record: %s", qPrintable(summary(r)));
    qInfo("emulate: %s", qPrintable(jsonText(e)));
    // Each side counts what the kernel refused; which side meets the full queue is the scheduler's.
    const double failed =
        r[QStringLiteral("tx_failed")].toDouble() + r[QStringLiteral("tx_dropped")].toDouble();
    const double suitFailed = e[QStringLiteral("write_failures")].toDouble();
    qInfo("send failures counted: host %g, nodes %g", failed, suitFailed);
    QVERIFY2(failed + suitFailed > 0,
             qPrintable(QStringLiteral("no send failure counted: %1 / %2").arg(jsonText(r), jsonText(e))));
}
