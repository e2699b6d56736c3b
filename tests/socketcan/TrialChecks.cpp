// Check e of SocketCanVmTest.h: a whole trial on the hardware path. `sare emulate` is the suit on
// vcan0, `sare trial run --connect socketcan:vcan0 --auto --db` the host, through the trial
// service of the Trials screen. Checked from its JSON, the files and the studio database: the
// protocol ran through, every scenario run completed with its lifts and has its EDF+, which reads
// back with the run's and the lifts' annotations, each lift mark on the strain sample that ended
// the lift; in the assisted runs the controller's state channel shows every counted lift made
// with the controller assisting, in the unassisted runs no assistance at all; and the database
// (read by `sare trial list`, as an operator would) holds the trial as complete, each run done
// with its lifts and its file, whose size and SHA-256 are those of the file on disk.
#include "SocketCanVmTest.h"

#include "core/control/ControllerState.h"
#include "core/storage/RecordingReader.h"

#include <QCryptographicHash>
#include <QElapsedTimer>
#include <QFileInfo>
#include <QJsonArray>
#include <QThread>

#include <algorithm>
#include <cmath>

using sare::test::Program;

namespace {

// The protocol, and why these numbers. The emulated worker does not follow the cues: it lifts
// every 4.5 s (the subject model's lift_period_s), each lift 1.1 s down, 0.3 s held, 1.1 s up,
// from --first-lift on, whatever the trial says. The trial counts every lift the strain shows
// while a scenario is lifting, cued or not (TrialRunner::stepLifting with LiftCounter: a lift
// that was under way when lifting began is not counted, since the strain must first be seen
// under the lower threshold). So the cadence only sets the cues and the lifting timeout
// ((2 x 2 + 2) x 4.5 s = 27 s); at the worker's period there is about one cue per lift it makes.
// What decides how long a run takes is where lifting starts in the worker's cycle. A run ends
// with the strain sample that ended its second lift (under 3 %); the next scenario's
// instructions come rest_s later and its lifting rest_s + countdown_s later, on the runner's
// clock, which is the strain samples' own. The worker then stands until 2.3 s after that sample
// and its strain passes 3 % again about 2.7 s after it. With rest 1 s the next scenario is
// armed 1.3 s before the worker bends (the controller refuses to arm a worker who is not
// upright, and a lift made while not yet armed is counted invalid and cued again) and lifting
// begins 1.2 s before the next lift's strain passes 3 %: that lift counts, and every run after
// the first takes two lift periods (9 s). The 2 s rest of the GUI tests' protocol would arm
// 0.3 s before the bend and start lifting 0.2 s before the strain passes 3 %: on the VM's
// stalling CPUs now and then too late, which the trial handles but which costs a lift period or
// two. Assisted and unassisted scenarios alternate (not the paper's order), so each assisted run
// arms a controller that has been disarmed and home for a whole run: after an assisted run it
// first takes the actuator home, and arming waits for that.
const QStringList kOrder = {"unloaded-unassisted", "unloaded-assisted", "loaded-unassisted",
                            "loaded-assisted"};

QString writeProtocol(const QString &path)
{
    const QJsonObject o{{"format", "sare-protocol"},
                        {"version", 1},
                        {"name", "VM trial"},
                        {"scenarios", QJsonArray::fromStringList(kOrder)},
                        {"order", "fixed"},
                        {"load_mass_kg", 5},
                        {"lifts_per_scenario", 2},
                        {"cadence_s", 4.5},
                        {"rest_s", 1},
                        {"relaxation_s", 0},
                        {"baseline_s", 2},
                        {"countdown_s", 0.5},
                        {"normalisation", "none"}};
    QFile f(path);
    if (!f.open(QIODevice::WriteOnly) || f.write(QJsonDocument(o).toJson()) <= 0)
        return {};
    return path;
}

// The worker's first lift, in seconds after the emulator's start. The trial starts its baseline
// once both nodes are heard, about when the emulator starts (the trial is started first and
// waits for them), so the worker stands still through the 2 s baseline and the 0.5 s countdown,
// and its first lift counts when the nodes were heard within 2.8 s of the emulator's start
// (0.7 to 2.4 s measured, printed below; later costs one lift period, nothing else).
constexpr double kFirstLiftS = 5.0;

// Both programs on one CPU of the guest, the last. The guest's CPUs are threads of this machine,
// which runs them independently: with the emulator on one and the host on the other, one now
// and then stood still for 20 to 30 ms while the other ran, and the host, running, rightly took
// the sensor for silent: sensor silence latched and the trial stopped safely, in 7 of 15 trials
// on this project's machine at a load of 4 (26 to 1049 host stalls per trial). On one CPU a
// pause stops both, and the host sees its own stall, which its controller excuses
// (docs/architecture.md, Time): sensor silence latched in 1 of 21 trials, at the start, with four
// busy loops beside the VM (0 to 294 host stalls per trial). The two use well under one CPU.
const QString kTaskset = QStringLiteral("taskset");

QStringList pinned(const QStringList &sareArgs)
{
    const int cpu = std::max(0, QThread::idealThreadCount() - 1);
    return QStringList{"-c", QString::number(cpu), kSare} + sareArgs;
}

bool assistActive(double state)
{
    return sare::control::isAssistActive(sare::control::ControllerState(int(std::lround(state))));
}

// What one run's EDF+ says, against what the trial's JSON says about the run.
void checkRunFile(const QJsonObject &run, const QString &file)
{
    const sare::storage::Recording rec = sare::storage::RecordingReader().read(file);
    const QString scenario = run["scenario"].toString();
    const bool assisted = scenario.endsWith(QLatin1String("-assisted"));
    QStringList texts;
    QStringList shown; // without the VM's many host stalls
    for (const sare::storage::Event &e : rec.events) {
        texts << e.text;
        if (!e.text.startsWith(QLatin1String("host stall")))
            shown << QStringLiteral("%1 s %2").arg(e.timeS, 0, 'f', 2).arg(e.text);
    }
    qInfo("%s: %s", qPrintable(QFileInfo(file).fileName()), qPrintable(shown.join(QStringLiteral("; "))));
    for (const QString &mark : {QStringLiteral("start %1 run 1"), QStringLiteral("end %1 run 1")})
        QVERIFY2(
            texts.contains(mark.arg(scenario)),
            qPrintable(QStringLiteral("%1: no '%2' in %3").arg(file, mark.arg(scenario), texts.join("; "))));
    const sare::storage::Channel *strain = rec.findChannel(QStringLiteral("Strain"));
    const sare::storage::Channel *state = rec.findChannel(QStringLiteral("Controller state"));
    QVERIFY2(strain && strain->sampleRateHz == 500.0 && state && state->sampleRateHz == 500.0,
             qPrintable(file + QStringLiteral(": no 500 Hz Strain and Controller state channels")));
    const auto sampleAt = [](const sare::storage::Channel &c, double t) {
        return std::lround((t - c.startOffsetS) * c.sampleRateHz);
    };
    // Unassisted: not one sample with the controller in an assisting state.
    if (!assisted) {
        const auto on = std::find_if(state->samples.begin(), state->samples.end(), assistActive);
        QVERIFY2(
            on == state->samples.end(),
            qPrintable(QStringLiteral("%1: the controller assisted (state %2) at %3 s of an unassisted run")
                           .arg(file)
                           .arg(on == state->samples.end() ? 0 : *on)
                           .arg(double(on - state->samples.begin()) / state->sampleRateHz)));
    }
    for (const QJsonValue lv : run["lifts"].toArray()) {
        const QJsonObject lift = lv.toObject();
        const int index = lift["index"].toInt();
        if (!lift["valid"].toBool()) {
            QVERIFY2(
                texts.contains(
                    QStringLiteral("lift %1 invalid: %2").arg(index).arg(lift["invalid_reason"].toString())),
                qPrintable(QStringLiteral("%1: invalid lift %2 not annotated").arg(file).arg(index)));
            continue;
        }
        const QString text = QStringLiteral("lift %1").arg(index);
        const auto mark = std::find_if(rec.events.begin(), rec.events.end(),
                                       [&](const sare::storage::Event &e) { return e.text == text; });
        QVERIFY2(mark != rec.events.end(),
                 qPrintable(QStringLiteral("%1: no '%2' in %3").arg(file, text, texts.join("; "))));
        // The mark lies on the sample that ended the lift: the first under the lower threshold
        // (3 %), within one sample period plus one frame (2 ms each at 500 Hz).
        const long k = sampleAt(*strain, mark->timeS);
        bool crossing = false;
        for (long j = std::max(1L, k - 2); j <= k + 2 && j < long(strain->samples.size()); ++j)
            crossing = crossing ||
                       (strain->samples[std::size_t(j)] < 3.0 && strain->samples[std::size_t(j - 1)] >= 3.0);
        if (!crossing) {
            QStringList near;
            for (long j = std::max(0L, k - 30); j <= k + 5 && j < long(strain->samples.size()); ++j)
                near << QStringLiteral("%1%2:%3")
                            .arg(j == k ? QStringLiteral("*") : QString())
                            .arg(j)
                            .arg(strain->samples[std::size_t(j)], 0, 'f', 2);
            QFAIL(
                qPrintable(QStringLiteral("%1: '%2' at %3 s (sample %4 of %5, strain from %6 s) is not where "
                                          "the strain fell under 3 %: %7")
                               .arg(file, text)
                               .arg(mark->timeS)
                               .arg(k)
                               .arg(strain->samples.size())
                               .arg(strain->startOffsetS)
                               .arg(near.join(' '))));
        }
        if (!assisted)
            continue;
        // Assisted: the controller in an assisting state from the lift's start to its end, and
        // assisting (the release strategy's Assisting, after the flexion) during it.
        const double durationS = lift["end_s"].toDouble() - lift["start_s"].toDouble();
        const long from = sampleAt(*state, mark->timeS - durationS), to = sampleAt(*state, mark->timeS);
        QVERIFY2(from >= 0 && to < long(state->samples.size()) && durationS > 0.8,
                 qPrintable(QStringLiteral("%1: lift %2 (%3 s) outside the recording")
                                .arg(file)
                                .arg(index)
                                .arg(durationS)));
        bool allOn = true, assisting = false;
        for (long j = from; j <= to; ++j) {
            const double s = state->samples[std::size_t(j)];
            allOn = allOn && assistActive(s);
            assisting = assisting || int(std::lround(s)) == int(sare::control::ControllerState::Assisting);
        }
        QVERIFY2(
            allOn && assisting,
            qPrintable(QStringLiteral("%1: lift %2 (%3 to %4 s of the file) was not made with the controller "
                                      "assisting throughout")
                           .arg(file)
                           .arg(index)
                           .arg(mark->timeS - durationS, 0, 'f', 3)
                           .arg(mark->timeS, 0, 'f', 3)));
    }
}

QString sha256Of(const QString &path)
{
    QFile f(path);
    QCryptographicHash hash(QCryptographicHash::Sha256);
    return f.open(QIODevice::ReadOnly) && hash.addData(&f) ? QString::fromLatin1(hash.result().toHex())
                                                           : QString();
}

// The stored file of a run (or the trial) as `sare trial list` shows it, against the file on disk.
void checkStoredFile(const QJsonObject &stored, const QString &path)
{
    QCOMPARE(QFileInfo(stored["path"].toString()).absoluteFilePath(), QFileInfo(path).absoluteFilePath());
    QCOMPARE(stored["kind"].toString(), QStringLiteral("edf"));
    QCOMPARE(qint64(stored["size"].toDouble()), QFileInfo(path).size());
    QCOMPARE(stored["sha256"].toString(), sha256Of(path));
}

} // namespace

void TestSocketCanVm::trialConnected()
{
    if (!m_hasEmulate)
        QSKIP("this sare has no 'emulate' command yet");
    const QString protocol = writeProtocol(workPath(QStringLiteral("vm-trial-protocol.json")));
    QVERIFY(!protocol.isEmpty());
    // The trial first, as an operator starts the program and then powers the suit: it waits for
    // both nodes (--connect-timeout) and starts the baseline once they are heard. A fault the
    // VM's stalls alone latch (sensor silence, as in check c) ends the trial safely, which is
    // right but not what this check is about: said, and run once more; a second time fails.
    std::unique_ptr<Program> trial, suit;
    QJsonObject o;
    QString out, db, tag;
    for (int attempt = 1; attempt <= 2; ++attempt) {
        tag = attempt == 1 ? QStringLiteral("trial") : QStringLiteral("trial-again");
        out = workPath(tag + QLatin1String("-out"));
        db = workPath(tag + QLatin1String(".sqlite"));
        trial = std::make_unique<Program>(
            tag + QLatin1String("-run"), kTaskset,
            pinned({"trial", "run", "--connect", kBus, "--subject", "S01", "--auto", "--skip-relaxation",
                    "--protocol", protocol, "--db", db, "--out", out, "--connect-timeout", "60", "--json"}));
        QElapsedTimer clock;
        clock.start();
        QVERIFY(trial->start());
        suit = std::make_unique<Program>(
            tag + QLatin1String("-emulate"), kTaskset,
            pinned({"emulate", "--connect", kBus, "--scenario", "loaded-assisted", "--first-lift",
                    QString::number(kFirstLiftS), "--duration", "600", "--json"}));
        QVERIFY2(suit->start() && suit->waitForStderr("emulate: ", 60000), qPrintable(suit->describe()));
        const qint64 emulateMs = clock.elapsed();
        QVERIFY2(trial->waitForStderr("both nodes online", 60000), qPrintable(trial->describe()));
        qInfo("trial: both nodes online %.1f s after the emulator said it was on the bus (its worker's first "
              "lift at %.1f s)",
              double(clock.elapsed() - emulateMs) / 1000.0, kFirstLiftS);
        const int rc = trial->finish(240000);
        const int suitRc = suit->terminate();
        // The database and the recordings for the post-mortem (a few hundred kB).
        QFile::remove(outPath(tag + QLatin1String(".sqlite")));
        QFile::copy(db, outPath(tag + QLatin1String(".sqlite")));
        for (const QFileInfo &f : QDir(out).entryInfoList({QStringLiteral("*.edf")}, QDir::Files))
            QFile::copy(f.filePath(), outPath(tag + QLatin1Char('-') + f.fileName()));
        QVERIFY2(rc >= 0, qPrintable(trial->describe()));
        QVERIFY2(suitRc == 0, qPrintable(suit->describe()));
        QString error;
        o = trial->json(&error);
        QVERIFY2(error.isEmpty(), qPrintable(error));
        const QString stopped = o["stopped"].toString();
        qInfo("trial: exit %d after %.1f s, %s", rc, double(trial->elapsedMs()) / 1000.0,
              stopped.isEmpty() ? "not stopped" : qPrintable(QStringLiteral("stopped: ") + stopped));
        if (attempt == 1 && rc == 1 && stopped.startsWith(QLatin1String("fault sensor-silence"))) {
            qWarning("the trial stopped safely for %s: the VM's timing; once more", qPrintable(stopped));
            continue;
        }
        QVERIFY2(rc == 0, qPrintable(trial->describe()));
        break;
    }

    // The trial, as its JSON says: finished, every scenario of the order completed with its lifts.
    const QJsonObject record = o["trial"].toObject();
    const QJsonObject suitReport = o["suit"].toObject();
    QVERIFY2(record["finished"].toBool() && !record["aborted"].toBool(), qPrintable(jsonText(record)));
    QCOMPARE(suitReport["latched_fault"].toString(), QStringLiteral("none"));
    verifyNodesOnline(suitReport, "sare trial run --connect --json");
    for (const char *key : {"frames_rejected", "tx_failed", "tx_dropped", "bus_errors"})
        QVERIFY2(suitReport[QLatin1String(key)].toDouble() == 0,
                 qPrintable(QStringLiteral("%1: %2").arg(key, jsonText(suitReport))));
    const QJsonArray runs = record["runs"].toArray();
    QStringList done;
    for (const QJsonValue v : runs) {
        const QJsonObject r = v.toObject();
        QStringList lifts;
        for (const QJsonValue l : r["lifts"].toArray())
            lifts << QStringLiteral("%1%2 %3-%4 s")
                         .arg(l["index"].toInt())
                         .arg(l["valid"].toBool() ? QString() : QStringLiteral(" INVALID"))
                         .arg(l["start_s"].toDouble(), 0, 'f', 2)
                         .arg(l["end_s"].toDouble(), 0, 'f', 2);
        done << QStringLiteral("%1: %2, %3 valid (%4)")
                    .arg(r["scenario"].toString(), r["outcome"].toString())
                    .arg(r["valid_lifts"].toInt())
                    .arg(lifts.join(QStringLiteral(", ")));
    }
    qInfo("trial runs:\n  %s", qPrintable(done.join(QStringLiteral("\n  "))));
    QCOMPARE(runs.size(), kOrder.size());
    QStringList transitions;
    for (const QJsonValue t : suitReport["transitions"].toArray())
        transitions << t["to"].toString();
    QVERIFY2(transitions.contains(QStringLiteral("assisting")),
             qPrintable(QStringLiteral("the controller never assisted: %1").arg(transitions.join(' '))));

    // Each run's recording, from the file alone.
    for (int i = 0; i < runs.size(); ++i) {
        const QJsonObject run = runs[i].toObject();
        QCOMPARE(run["scenario"].toString(), kOrder[i]);
        QCOMPARE(run["outcome"].toString(), QStringLiteral("completed"));
        QCOMPARE(run["valid_lifts"].toInt(), 2);
        const QString file = run["file"].toString();
        QCOMPARE(QFileInfo(file).absoluteFilePath(),
                 QDir(out).absoluteFilePath(QStringLiteral("S01-%1-1.edf").arg(kOrder[i])));
        checkRunFile(run, file);
        if (QTest::currentTestFailed())
            return;
    }
    const QString baseline = QDir(out).absoluteFilePath(QStringLiteral("S01-baseline.edf"));
    QStringList baselineMarks;
    for (const sare::storage::Event &e : sare::storage::RecordingReader().read(baseline).events)
        baselineMarks << e.text;
    QVERIFY2(baselineMarks.contains(QStringLiteral("baseline start")) &&
                 baselineMarks.contains(QStringLiteral("baseline end")),
             qPrintable(baselineMarks.join(QStringLiteral("; "))));

    // The studio database, as `sare trial list` reads it.
    Program list(tag + QLatin1String("-list"), kSare, {"trial", "list", "--db", db, "--json"});
    QVERIFY(list.start());
    QCOMPARE(list.finish(60000), 0);
    QString error;
    const QJsonObject listed = list.json(&error);
    QVERIFY2(error.isEmpty(), qPrintable(error));
    const QJsonArray sessions = listed["sessions"].toArray();
    QCOMPARE(sessions.size(), 1);
    const QJsonObject session = sessions[0].toObject();
    QCOMPARE(session["id"].toDouble(), o["session_id"].toDouble());
    QCOMPARE(session["kind"].toString(), QStringLiteral("hardware"));
    QCOMPARE(session["protocol"].toString(), QStringLiteral("VM trial"));
    const QJsonArray trials = session["trials"].toArray();
    QCOMPARE(trials.size(), 1);
    const QJsonObject stored = trials[0].toObject();
    // A suit's recordings have no EMG (it comes from the lab's amplifier, `sare trial attach-emg`):
    // the trial is kept without a result, and says so.
    const QList<QByteArray> notes = trial->err().split('\n');
    const auto note = std::find_if(notes.begin(), notes.end(),
                                   [](const QByteArray &line) { return line.startsWith("trial: database"); });
    qInfo("stored: trial %d %s, %lld runs, %lld results (%s)", stored["id"].toInt(),
          qPrintable(stored["state"].toString()), qlonglong(stored["runs"].toArray().size()),
          qlonglong(session["results"].toArray().size()),
          note == notes.end() ? "no database note" : note->constData());
    QCOMPARE(stored["subject"].toString(), QStringLiteral("S01"));
    QCOMPARE(stored["state"].toString(), QStringLiteral("complete"));
    QCOMPARE(stored["scenarios_done"].toArray().size(), kOrder.size());
    const QJsonArray storedRuns = stored["runs"].toArray();
    QCOMPARE(storedRuns.size(), kOrder.size());
    for (int i = 0; i < storedRuns.size(); ++i) {
        const QJsonObject r = storedRuns[i].toObject();
        QCOMPARE(r["scenario"].toString(), kOrder[i]);
        QCOMPARE(r["state"].toString(), QStringLiteral("done"));
        QCOMPARE(r["valid_lifts"].toInt(), 2);
        const QJsonArray files = r["files"].toArray();
        QCOMPARE(files.size(), 1);
        checkStoredFile(files[0].toObject(), runs[i]["file"].toString());
    }
    const QJsonArray trialFiles = stored["files"].toArray();
    QCOMPARE(trialFiles.size(), 1);
    checkStoredFile(trialFiles[0].toObject(), baseline);
}
