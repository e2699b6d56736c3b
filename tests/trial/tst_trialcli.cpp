// sare trial run --simulate: the whole protocol for virtual subjects through
// the built program: files, results.json's contract fields, determinism for a
// seed, the counterbalanced order, and refused arguments and protocols.
#include "../app/SareCli.h"

#include "core/storage/RecordingReader.h"
#include "core/trial/TrialProtocol.h"

#include "tests/trial/ShortProtocol.h"
#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QTemporaryDir>
#include <QtTest>

using sare::test::runSare;

namespace {

QString writeProtocol(const QTemporaryDir &dir, const QString &order, const QString &name = "short.json")
{
    sare::test::ShortProtocol p;
    p.order = order;
    p.fileName = name;
    return sare::test::writeShortProtocol(dir, p);
}

QJsonObject readJson(const QString &path)
{
    QFile f(path);
    f.open(QIODevice::ReadOnly);
    return QJsonDocument::fromJson(f.readAll()).object();
}

} // namespace

class TestTrialCli : public QObject {
    Q_OBJECT

private slots:
    void testTwoSubjectsThroughTheProtocol()
    {
        QTemporaryDir tmp;
        const QString out = tmp.filePath("run");
        const auto r = runSare({"trial", "run", "--simulate", "--subjects", "2", "--out", out, "--protocol",
                                writeProtocol(tmp, "fixed"), "--json"});
        QVERIFY2(r.exitCode == 0, r.err.constData());
        const QJsonObject o = QJsonDocument::fromJson(r.out).object();
        QCOMPARE(o["subjects"].toInt(), 2);
        QCOMPARE(o["runs"].toArray().size(), 10); // a baseline and four scenarios each
        QVERIFY(o["suit_speedup"].toDouble() > 1.0);
        // The trial's own time (baselines, rests between runs) holds the recorded runs' and more.
        QVERIFY(o["trial_simulated_s"].toDouble() > o["suit_simulated_s"].toDouble());
        QVERIFY(o["trial_speedup"].toDouble() > o["suit_speedup"].toDouble());
        QVERIFY(r.err.contains("S02 loaded-assisted: completed, 3 valid lifts"));

        const QStringList edf = QDir(out).entryList({"*.edf"});
        QCOMPARE(edf.size(), 10);
        QVERIFY(edf.contains("S01-loaded-assisted-1.edf"));
        QVERIFY(edf.contains("S02-baseline.edf"));

        const QJsonObject res = readJson(QDir(out).filePath("results.json"));
        QCOMPARE(res["format"].toString(), QStringLiteral("sare-trial-result"));
        const QJsonArray subjects = res["subjects"].toArray();
        QCOMPARE(subjects.size(), 2);
        for (const QJsonValue &sv : subjects) {
            const QJsonObject e = sv.toObject()["efficiency"].toObject();
            for (const char *k : {"peak_loaded", "peak_unloaded", "iemg_loaded", "iemg_unloaded"}) {
                QVERIFY2(e[k].isDouble(), k);
                QVERIFY(e[k].toDouble() > -1.0 && e[k].toDouble() < 1.0);
            }
            for (const QJsonValue &scv : sv.toObject()["scenarios"].toArray())
                QCOMPARE(scv.toObject()["lifts_included"].toInt(), 3);
        }
        const QJsonObject group = res["group"].toObject()["efficiency"].toObject();
        for (const char *k : {"peak_loaded", "peak_unloaded", "iemg_loaded", "iemg_unloaded"}) {
            QVERIFY(group[k].toObject()["mean"].isDouble());
            QVERIFY(group[k].toObject()["sd"].isDouble());
        }
        QVERIFY(QFile::exists(QDir(out).filePath("results.csv")));
        QVERIFY(QFile::exists(QDir(out).filePath("trial-events.csv")));
        // The efficiency report `sare report` prints, from the same result, named in --json.
        const QString pdf = QDir(out).filePath("report.pdf");
#ifdef SARE_HAS_REPORT_PDF
        QFile pdfFile(pdf);
        QVERIFY(pdfFile.open(QIODevice::ReadOnly));
        QVERIFY(pdfFile.read(5) == "%PDF-");
        QCOMPARE(QFileInfo(o["report_pdf"].toString()).absoluteFilePath(), QFileInfo(pdf).absoluteFilePath());
#else
        QVERIFY(!QFile::exists(pdf)); // a sare built without the GUI has no report
        QVERIFY(o["report_pdf"].isNull());
#endif

        // The counted lifts lie inside their EDF+ recording, which reopens.
        const sare::storage::Recording rec =
            sare::storage::RecordingReader().read(QDir(out).filePath("S01-loaded-assisted-1.edf"));
        const sare::storage::Channel *strain = rec.findChannel("Strain");
        QVERIFY(strain && rec.findChannel("EMG 1"));
        // With the runner's annotations beside the recorder's own.
        QStringList texts;
        for (const auto &e : rec.events)
            texts << e.text;
        QVERIFY2(texts.contains("start loaded-assisted run 1"), qPrintable(texts.join('|')));
        QVERIFY(texts.contains("lift 3"));
        QVERIFY(texts.contains("cue 1"));
        QVERIFY(texts.contains("end loaded-assisted run 1"));
        QVERIFY(QDir(out).entryList({"*.annotated"}).isEmpty());
        QJsonObject la;
        for (const QJsonValue &v : subjects[0].toObject()["scenarios"].toArray())
            if (v.toObject()["scenario"] == "loaded-assisted")
                la = v.toObject();
        for (const QJsonValue &l : la["lifts"].toArray()) {
            QVERIFY(l.toObject()["start_s"].toDouble() > 3.0); // after the countdown
            QVERIFY(l.toObject()["end_s"].toDouble() < strain->durationS());
        }

        // Same seed, same numbers; a different seed, other subjects.
        const QString again = tmp.filePath("again");
        QCOMPARE(runSare({"trial", "run", "--simulate", "--subjects", "2", "--out", again, "--protocol",
                          writeProtocol(tmp, "fixed")})
                     .exitCode,
                 0);
        QCOMPARE(readJson(QDir(again).filePath("results.json")), res);
        const QString seeded = tmp.filePath("seeded");
        QCOMPARE(runSare({"trial", "run", "--simulate", "--subjects", "1-1", "--seed", "2", "--out", seeded,
                          "--protocol", writeProtocol(tmp, "fixed")})
                     .exitCode,
                 0);
        QVERIFY(readJson(QDir(seeded).filePath("results.json"))["subjects"].toArray()[0] != subjects[0]);
    }

    void testCounterbalancedOrder()
    {
        QTemporaryDir tmp;
        const QString protocol = writeProtocol(tmp, "latin-square");
        const auto r = runSare({"trial", "run", "--simulate", "--subjects", "2-3", "--out", tmp.filePath("o"),
                                "--protocol", protocol});
        QVERIFY2(r.exitCode == 0, r.err.constData());
        QVERIFY(r.out.contains("paper (N=3)"));
        const sare::trial::TrialProtocol p = sare::trial::loadProtocol(protocol);
        const QJsonArray subjects =
            readJson(QDir(tmp.filePath("o")).filePath("results.json"))["subjects"].toArray();
        QCOMPARE(subjects.size(), 2);
        for (const QJsonValue &sv : subjects) {
            const int n = sv.toObject()["subject_number"].toInt();
            const auto order = p.orderFor(n);
            const QJsonArray scenarios = sv.toObject()["scenarios"].toArray();
            QCOMPARE(scenarios.size(), 4);
            for (int i = 0; i < 4; ++i)
                QCOMPARE(scenarios[i].toObject()["scenario"].toString(),
                         sare::trial::scenarioName(order[std::size_t(i)]));
        }
        QVERIFY(p.orderFor(2) != p.orderFor(3));
    }

    void testRealtimeRunsAtTheSubjectsPace()
    {
        QTemporaryDir tmp;
        QFile in(writeProtocol(tmp, "fixed"));
        in.open(QIODevice::ReadOnly);
        QJsonObject o = QJsonDocument::fromJson(in.readAll()).object();
        in.close();
        o["lifts_per_scenario"] = 1;
        o["rest_s"] = 1;
        o["baseline_s"] = 1;
        o["countdown_s"] = 1;
        QFile out(tmp.filePath("one-lift.json"));
        out.open(QIODevice::WriteOnly);
        out.write(QJsonDocument(o).toJson());
        out.close();
        const auto r = runSare({"trial", "run", "--simulate", "--subjects", "1", "--out", tmp.filePath("o"),
                                "--protocol", out.fileName(), "--realtime", "--json"});
        QVERIFY2(r.exitCode == 0, r.err.constData());
        const QJsonObject j = QJsonDocument::fromJson(r.out).object();
        QCOMPARE(j["mode"].toString(), QStringLiteral("realtime"));
        // At 1x the wall clock cannot run behind the simulated one (a lower bound only: load slows it).
        const double simulated = j["trial_simulated_s"].toDouble();
        QVERIFY2(
            simulated > 15.0 && j["wall_s"].toDouble() >= 0.9 * simulated,
            qPrintable(QStringLiteral("%1 s simulated in %2 s").arg(simulated).arg(j["wall_s"].toDouble())));
        const QJsonArray subjects =
            readJson(QDir(tmp.filePath("o")).filePath("results.json"))["subjects"].toArray();
        for (const QJsonValue &scv : subjects[0].toObject()["scenarios"].toArray())
            QCOMPARE(scv.toObject()["lifts_included"].toInt(), 1);
    }

    void testRefusals()
    {
        QTemporaryDir tmp;
        auto r = runSare({"trial", "run", "--subjects", "2", "--out", tmp.filePath("a")});
        QCOMPARE(r.exitCode, 2);
        QVERIFY(r.err.contains("--simulate"));
        r = runSare({"trial", "run", "--simulate", "--subjects", "3-1", "--out", tmp.filePath("a")});
        QCOMPARE(r.exitCode, 2);
        r = runSare(
            {"trial", "run", "--simulate", "--subjects", "2", "--out", tmp.filePath("a"), "--db", ""});
        QCOMPARE(r.exitCode, 2);
        r = runSare({"trial", "frobnicate"});
        QCOMPARE(r.exitCode, 2);

        // A protocol with a negative rest is refused, naming the field, before anything runs.
        QFile bad(tmp.filePath("bad.json"));
        bad.open(QIODevice::WriteOnly);
        QJsonObject o = readJson(writeProtocol(tmp, "fixed"));
        o["rest_s"] = -1;
        bad.write(QJsonDocument(o).toJson());
        bad.close();
        r = runSare({"trial", "run", "--simulate", "--subjects", "1", "--out", tmp.filePath("b"),
                     "--protocol", bad.fileName()});
        QCOMPARE(r.exitCode, 1);
        QVERIFY2(r.err.contains("field 'rest_s' is -1"), r.err.constData());
        QVERIFY(!QDir(tmp.filePath("b")).exists());

        // A non-empty output directory is not written into.
        QDir().mkpath(tmp.filePath("full"));
        QFile keep(tmp.filePath("full/keep.txt"));
        keep.open(QIODevice::WriteOnly);
        keep.write("precious");
        keep.close();
        r = runSare({"trial", "run", "--simulate", "--subjects", "1", "--out", tmp.filePath("full")});
        QCOMPARE(r.exitCode, 1);
        QVERIFY(r.err.contains("not empty"));
        QCOMPARE(QDir(tmp.filePath("full")).entryList(QDir::Files).size(), 1);
    }
};

QTEST_GUILESS_MAIN(TestTrialCli)
#include "tst_trialcli.moc"
