// External EMG per scenario run (docs/trials.md, "External EMG"): a simulated
// trial recorded with `sare trial run --db`, its EMG written out again as the
// lab's files would hold it — a CSV that started 7.25 s before the suit's
// recording, an EDF+ that started 3 s before with the same "sim lift N"
// annotation (the worker's first lift in that run) — attached with `sare trial attach-emg` by offset and by
// annotation, then `sare report --db` analyses the session again: the same E
// as from the suit's own EMG, the channel named after the file, and a run
// whose attached EMG is halved changes only its own pair's E. Bad inputs are
// refused before anything is written; a file changed after attaching is refused.
#include "../app/SareCli.h"

#include "core/storage/EdfRecorder.h"
#include "core/storage/RecordingReader.h"
#include "core/storage/StudioDatabase.h"
#include "core/storage/TrialStore.h"
#include "core/trialdb/ExternalEmg.h"
#include "core/trialdb/TrialRegistration.h"

#include "tests/trial/ShortProtocol.h"
#include <QDir>
#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QTemporaryDir>
#include <QtTest>

#include <cmath>

using namespace sare;
using sare::test::runSare;

namespace {

QString writeProtocol(const QTemporaryDir &dir)
{
    return sare::test::writeShortProtocol(dir);
}

// The lab's CSV: time from 0, the suit's EMG starting leadS later, scaled.
void writeCsv(const QString &path, const storage::Channel &emg, double leadS, double scale)
{
    QFile f(path);
    QVERIFY(f.open(QIODevice::WriteOnly));
    QByteArray text = "time_s,EMG LES right (mV)\n";
    const auto lead = std::size_t(std::llround(leadS * emg.sampleRateHz));
    const std::size_t n = lead + emg.samples.size();
    text.reserve(qsizetype(n * 24));
    for (std::size_t i = 0; i < n; ++i) {
        const double v = i < lead ? 0.0 : scale * emg.samples[i - lead];
        text += QByteArray::number(double(i) / emg.sampleRateHz, 'g', 12) + ',' +
                QByteArray::number(v, 'g', 17) + '\n';
    }
    f.write(text);
}

// The lab's EDF+: leadS of silence first, then the suit's EMG, with the suit's annotation `label`.
void writeEdf(const QString &path, const storage::Channel &emg, int leadS, double labelAtS,
              const QString &label)
{
    storage::EdfChannelSpec spec;
    spec.label = QStringLiteral("LES R");
    spec.physicalUnit = QStringLiteral("mV");
    spec.sampleRateHz = emg.sampleRateHz;
    spec.physicalMin = -10; // as the suit's EMG channel, so its samples come back unchanged
    spec.physicalMax = 10;
    storage::EdfRecordingInfo info;
    info.subjectCode = QStringLiteral("S01");
    info.equipment = QStringLiteral("lab amplifier");
    storage::EdfRecorderOptions options;
    options.syncToDisk = false;
    storage::EdfRecorder rec;
    QVERIFY2(rec.open(path, {spec}, info, options), qPrintable(rec.errorString()));
    std::vector<double> samples(std::size_t(leadS * emg.sampleRateHz), 0.0);
    samples.insert(samples.end(), emg.samples.begin(), emg.samples.end());
    QVERIFY(rec.append(0, samples.data(), samples.size()));
    QVERIFY(rec.annotate(labelAtS + leadS, 0, label));
    QVERIFY2(rec.close(), qPrintable(rec.errorString()));
}

QJsonObject efficiencyOf(const QJsonObject &result)
{
    return result["subjects"].toArray()[0].toObject()["efficiency"].toObject();
}

QJsonObject scenarioOf(const QJsonObject &result, const QString &scenario)
{
    for (const QJsonValue &v : result["subjects"].toArray()[0].toObject()["scenarios"].toArray())
        if (v.toObject()["scenario"].toString() == scenario)
            return v.toObject();
    return {};
}

QJsonObject readJson(const QString &path)
{
    QFile f(path);
    f.open(QIODevice::ReadOnly);
    return QJsonDocument::fromJson(f.readAll()).object();
}

} // namespace

class TestExternalEmg : public QObject {
    Q_OBJECT

    QTemporaryDir m_tmp;
    QString m_db;
    QJsonObject m_original; // results.json of the trial, from the suit's EMG
    std::vector<storage::StoredScenarioRun> m_runs;
    std::map<QString, QString> m_recordingOf; // scenario -> the run's suit EDF+

private slots:
    void initTestCase()
    {
        QVERIFY(m_tmp.isValid());
        m_db = m_tmp.filePath("studio.sqlite");
        const QString out = m_tmp.filePath("trial");
        const auto r = runSare({"trial", "run", "--simulate", "--subjects", "1", "--out", out, "--protocol",
                                writeProtocol(m_tmp), "--db", m_db});
        QVERIFY2(r.exitCode == 0, r.err.constData());
        m_original = readJson(QDir(out).filePath("results.json"));
        QString error;
        auto db = storage::StudioDatabase::open(m_db, &error);
        QVERIFY2(db, qPrintable(error));
        storage::TrialStore store(*db);
        const auto trials = store.trials(std::nullopt);
        QCOMPARE(trials.size(), 1);
        m_runs = trialdb::countingRuns(store, trials[0]);
        QCOMPARE(int(m_runs.size()), 4);
        for (const storage::StoredFile &f : store.files(trials[0].id))
            for (const storage::StoredScenarioRun &run : m_runs)
                if (f.scenarioRunId == run.id)
                    m_recordingOf[run.scenario] = f.path;
        QCOMPARE(int(m_recordingOf.size()), 4);
    }

    void badAttachmentsAreRefusedAndWriteNothing()
    {
        const storage::StoredScenarioRun &run = m_runs[0];
        const storage::Recording suit = storage::RecordingReader().read(m_recordingOf[run.scenario]);
        const QString csv = m_tmp.filePath("bad.csv");
        writeCsv(csv, *suit.findChannel("EMG 1"), 0.0, 1.0);
        const QString id = QString::number(run.id);
        auto r = runSare({"trial", "attach-emg", "--db", m_db, "--run", id, "--file", csv, "--channel",
                          "EMG 9", "--offset", "0"});
        QCOMPARE(r.exitCode, 1);
        QVERIFY2(r.err.contains("no channel \"EMG 9\"") && r.err.contains("EMG LES right"),
                 r.err.constData());
        r = runSare({"trial", "attach-emg", "--db", m_db, "--run", id, "--file", csv, "--channel", "1",
                     "--offset", "1000"});
        QCOMPARE(r.exitCode, 1);
        QVERIFY2(r.err.contains("holds none of its valid lifts"), r.err.constData());
        r = runSare({"trial", "attach-emg", "--db", m_db, "--run", "999", "--file", csv, "--channel", "2",
                     "--offset", "0"});
        QCOMPARE(r.exitCode, 1);
        QVERIFY2(r.err.contains("no scenario run 999"), r.err.constData());
        r = runSare({"trial", "attach-emg", "--db", m_db, "--run", id, "--file",
                     m_tmp.filePath("missing.csv"), "--channel", "2", "--offset", "0"});
        QCOMPARE(r.exitCode, 1);
        r = runSare({"trial", "attach-emg", "--db", m_db, "--run", id, "--file", csv, "--channel", "2",
                     "--offset", "0", "--align-annotation", "sim lift 1"});
        QCOMPARE(r.exitCode, 2); // one of the two, not both
        r = runSare({"trial", "attach-emg", "--db", m_db, "--run", id, "--file", csv, "--channel", "2",
                     "--align-annotation", "sim lift 1"});
        QCOMPARE(r.exitCode, 1); // a CSV carries no annotations
        QVERIFY2(r.err.contains("\"sim lift 1\" is not in bad.csv"), r.err.constData());

        QString error;
        auto db = storage::StudioDatabase::open(m_db, &error);
        QVERIFY(db);
        const storage::TrialStore store(*db);
        for (const storage::StoredScenarioRun &run : m_runs)
            QVERIFY(!store.emgAttachment(run.id));
        QCOMPARE(store.files(run.trialId).size(), 5); // the baseline and the four runs, nothing added
        // The same checks in core, before any file is read by the database.
        report::ScenarioRunInput in;
        in.recording = run.recording;
        in.lifts.push_back({1, {5.0, 8.0}, true, {}});
        QVERIFY(!trialdb::applyExternalEmg(in, suit, QStringLiteral("EMG 1"), std::nan(""), &error));
        QVERIFY(in.emg.empty());
    }

    void attachedFilesGiveTheSameEfficiency()
    {
        // CSV by offset for the unassisted runs, EDF+ by annotation for the assisted ones.
        for (const storage::StoredScenarioRun &run : m_runs) {
            const storage::Recording suit = storage::RecordingReader().read(m_recordingOf[run.scenario]);
            const storage::Channel &emg = *suit.findChannel("EMG 1");
            QStringList args{"trial", "attach-emg", "--db", m_db, "--run", QString::number(run.id), "--json"};
            if (run.scenario.endsWith("-unassisted")) {
                const QString csv = m_tmp.filePath(run.recording + "-lab.csv");
                writeCsv(csv, emg, 7.25, 1.0);
                args << "--file" << csv << "--channel"
                     << "EMG LES right"
                     << "--offset"
                     << "-7.25";
            } else {
                // The simulated worker's first lift of this run (numbered over the whole session).
                const auto lift1 =
                    std::find_if(suit.events.begin(), suit.events.end(),
                                 [](const storage::Event &e) { return e.text.startsWith("sim lift "); });
                QVERIFY(lift1 != suit.events.end());
                const QString edf = m_tmp.filePath(run.recording + "-lab.edf");
                writeEdf(edf, emg, 3, lift1->timeS, lift1->text);
                args << "--file" << edf << "--channel"
                     << "LES R"
                     << "--align-annotation" << lift1->text;
            }
            const auto r = runSare(args);
            QVERIFY2(r.exitCode == 0, r.err.constData());
            const QJsonObject o = QJsonDocument::fromJson(r.out).object();
            QCOMPARE(o["run"].toInt(), int(run.id));
            QCOMPARE(o["sha256"].toString().size(), 64);
            const double expected = run.scenario.endsWith("-unassisted") ? -7.25 : -3.0;
            QVERIFY2(std::abs(o["offset_s"].toDouble() - expected) < 2e-4,
                     qPrintable(QString::number(o["offset_s"].toDouble(), 'g', 12)));
        }
        const auto list = runSare({"trial", "list", "--db", m_db});
        QVERIFY2(list.out.contains("EMG from") && list.out.contains("annotation:sim lift 1"),
                 list.out.constData());

        const auto r =
            runSare({"report", "--db", m_db, "--session", "1", "--out", m_tmp.filePath("rep1"), "--json"});
        QVERIFY2(r.exitCode == 0, r.err.constData());
        QVERIFY2(r.err.contains("analysed again") && r.err.contains("4 runs on attached EMG"),
                 r.err.constData());
        const QJsonObject result = QJsonDocument::fromJson(r.out).object()["result"].toObject();
        const QJsonObject before = efficiencyOf(m_original), after = efficiencyOf(result);
        for (const char *k : {"peak_loaded", "peak_unloaded", "iemg_loaded", "iemg_unloaded"}) {
            QVERIFY2(after[k].isDouble(), k);
            // EDF+ annotation times are kept to 100 ns; the samples come back exactly.
            QVERIFY2(std::abs(after[k].toDouble() - before[k].toDouble()) < 1e-3,
                     qPrintable(QStringLiteral("%1: %2 vs %3")
                                    .arg(k)
                                    .arg(after[k].toDouble())
                                    .arg(before[k].toDouble())));
        }
        QVERIFY(scenarioOf(result, "loaded-unassisted")["channel"].toString().contains("-lab.csv"));
        QVERIFY(scenarioOf(result, "loaded-assisted")["channel"].toString().startsWith("LES R ("));
        QCOMPARE(scenarioOf(result, "loaded-assisted")["lifts_included"].toInt(), 3);
    }

    void aNewerAttachmentReplacesTheOlderInTheReport()
    {
        // The loaded-assisted run's EMG halved: its peak and iEMG halve, so only the loaded E moves.
        const auto run = std::find_if(m_runs.begin(), m_runs.end(),
                                      [](const auto &r) { return r.scenario == "loaded-assisted"; });
        const storage::Recording suit = storage::RecordingReader().read(m_recordingOf[run->scenario]);
        const QString csv = m_tmp.filePath("halved.csv");
        writeCsv(csv, *suit.findChannel("EMG 1"), 0.0, 0.5);
        auto r = runSare({"trial", "attach-emg", "--db", m_db, "--run", QString::number(run->id), "--file",
                          csv, "--channel", "EMG LES right", "--offset", "0"});
        QVERIFY2(r.exitCode == 0, r.err.constData());
        r = runSare({"report", "--db", m_db, "--session", "1", "--out", m_tmp.filePath("rep2"), "--json"});
        QVERIFY2(r.exitCode == 0, r.err.constData());
        const QJsonObject before = efficiencyOf(m_original);
        const QJsonObject after = efficiencyOf(QJsonDocument::fromJson(r.out).object()["result"].toObject());
        for (const char *k : {"peak_unloaded", "iemg_unloaded"})
            QVERIFY(std::abs(after[k].toDouble() - before[k].toDouble()) < 1e-3);
        // E = 1 - A/U (eq. 9): halving A gives 1 - (1 - E)/2.
        for (const char *k : {"peak_loaded", "iemg_loaded"})
            QVERIFY2(std::abs(after[k].toDouble() - (1.0 - (1.0 - before[k].toDouble()) / 2.0)) < 2e-3,
                     qPrintable(QStringLiteral("%1: %2, from %3")
                                    .arg(k)
                                    .arg(after[k].toDouble())
                                    .arg(before[k].toDouble())));

        // Without a newer attachment the stored result is reported as it is.
        r = runSare({"report", "--db", m_db, "--session", "1", "--out", m_tmp.filePath("rep3")});
        QVERIFY2(r.exitCode == 0, r.err.constData());
        QVERIFY(!r.err.contains("analysed again"));

        // A file changed after it was attached is refused, naming it.
        QFile f(csv);
        QVERIFY(f.open(QIODevice::Append));
        f.write("1e9,0\n");
        f.close();
        r = runSare(
            {"report", "--db", m_db, "--session", "1", "--out", m_tmp.filePath("rep4"), "--recompute"});
        QCOMPARE(r.exitCode, 1);
        QVERIFY2(r.err.contains("halved.csv changed since it was attached"), r.err.constData());
    }
};

QTEST_GUILESS_MAIN(TestExternalEmg)
#include "tst_externalemg.moc"
