// `sare emg summary` (and `emg filter`) choosing channels: by label in sare's
// own EDF+ recordings, channels the filters cannot take skipped with the reason
// (text and JSON skipped[]), and results that overflow reported as an error
// naming the channel rather than a NaN iEMG with exit 0.

#include "tests/app/SareCli.h"

#include <QCoreApplication>
#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QTemporaryDir>
#include <QTest>

namespace {

using Run = sare::test::CliRun;
using sare::test::runSare;

const QString kLabChart = QStringLiteral(SARE_TEST_DATA_DIR "/labchart/labchart_file.example.txt");

QStringList namesOf(const QJsonArray &a)
{
    QStringList out;
    for (const QJsonValue &v : a)
        out << v.toObject().value("name").toString();
    return out;
}

QString reasonOf(const QJsonArray &skipped, const QString &name)
{
    for (const QJsonValue &v : skipped) {
        if (v.toObject().value("name").toString() == name)
            return v.toObject().value("reason").toString();
    }
    return {};
}

} // namespace

class TestEmgSummarySelection : public QObject {
    Q_OBJECT

private Q_SLOTS:
    void initTestCase()
    {
        QVERIFY(m_dir.isValid());
        // A recording as sare writes it: suit channels at 500/200 Hz and "EMG 1" at 10 kHz.
        m_edf = m_dir.filePath("trial.edf");
        const Run r =
            runSare({"simulate", "--scenario", "loaded-unassisted", "--duration", "6", "--out", m_edf});
        QVERIFY2(r.exitCode == 0, r.err.constData());
    }

    void testOwnRecordingPicksEmgByLabel()
    {
        const Run r = runSare({"emg", "summary", "--input", m_edf, "--json"});
        QVERIFY2(r.exitCode == 0, r.err.constData());
        const QJsonObject o = QJsonDocument::fromJson(r.out).object();
        QCOMPARE(namesOf(o.value("channels").toArray()), QStringList{"EMG 1"});
        const QJsonArray skipped = o.value("skipped").toArray();
        QVERIFY2(namesOf(skipped).contains("SKS pressure"), r.out.constData());
        QVERIFY(reasonOf(skipped, "SKS pressure").startsWith("not EMG"));
        QVERIFY(o.value("channels").toArray().at(0).toObject().value("iemg").toDouble() > 0.0);
    }

    void testChannelTooSlowForTheBandPassIsSkippedNotFatal()
    {
        const Run r = runSare({"emg", "summary", "--input", m_edf, "--channel", "SKS pressure", "--channel",
                               "EMG 1", "--json"});
        QVERIFY2(r.exitCode == 0, r.err.constData());
        const QJsonObject o = QJsonDocument::fromJson(r.out).object();
        QCOMPARE(namesOf(o.value("channels").toArray()), QStringList{"EMG 1"});
        const QString reason = reasonOf(o.value("skipped").toArray(), "SKS pressure");
        QVERIFY2(reason.contains("500 Hz") && reason.contains("band-pass"), qPrintable(reason));
        const Run text =
            runSare({"emg", "summary", "--input", m_edf, "--channel", "SKS pressure", "--channel", "EMG 1"});
        QVERIFY2(text.exitCode == 0, text.err.constData());
        QVERIFY2(text.out.contains("skipped SKS pressure: sampled at 500 Hz"), text.out.constData());
    }

    void testFilterPicksTheEmgChannelByLabelToo()
    {
        const QString out = m_dir.filePath("stages.csv");
        const Run r = runSare({"emg", "filter", "--input", m_edf, "--output", out, "--json"});
        QVERIFY2(r.exitCode == 0, r.err.constData());
        const QJsonObject o = QJsonDocument::fromJson(r.out).object();
        QCOMPARE(o.value("channel").toString(), QString("EMG 1"));
        QCOMPARE(o.value("fs_hz").toDouble(), 10000.0);
        QVERIFY(QFile::exists(out));
    }

    void testNothingToSummariseListsEveryReason()
    {
        // The shared LabChart export: every channel at 100 Hz, below a 50-400 Hz band-pass.
        Run r = runSare({"emg", "summary", "--input", kLabChart, "--json"});
        QCOMPARE(r.exitCode, 1);
        QVERIFY2(r.err.contains("no channel can be summarised") && r.err.contains("'EMG': sampled at 100 Hz"),
                 r.err.constData());
        // With a band that fits 100 Hz the EMG channel is summarised, the rest skipped by label.
        r = runSare({"emg", "summary", "--input", kLabChart, "--bandpass-low", "10", "--bandpass-high", "40",
                     "--envelope-lowpass", "2", "--json"});
        QVERIFY2(r.exitCode == 0, r.err.constData());
        const QJsonObject o = QJsonDocument::fromJson(r.out).object();
        QCOMPARE(namesOf(o.value("channels").toArray()), QStringList{"EMG"});
        QCOMPARE(o.value("skipped").toArray().size(), 8);
    }

    void testOverflowingSamplesAreAnErrorNamingTheChannel()
    {
        const QString path = m_dir.filePath("huge.csv");
        QFile f(path);
        QVERIFY(f.open(QIODevice::WriteOnly));
        QByteArray text = "time_s,EMG A (mV),EMG B (mV)\n";
        for (int i = 0; i < 4000; ++i)
            text += QByteArray::number(i / 2000.0, 'g', 17) + ',' + QByteArray::number(0.001 * (i % 7)) +
                    ',' + (i % 2 ? "1e308" : "-1e308") + '\n';
        f.write(text);
        f.close();
        for (const QStringList &extra : {QStringList{}, QStringList{"--json"}}) {
            const Run r = runSare(QStringList{"emg", "summary", "--input", path} + extra);
            QCOMPARE(r.exitCode, 1);
            QVERIFY2(r.err.contains("channel 'EMG B'") && r.err.contains("not finite"), r.err.constData());
            QVERIFY(!r.out.contains("nan") && !r.out.contains("NaN"));
        }
    }

private:
    QTemporaryDir m_dir;
    QString m_edf;
};

QTEST_GUILESS_MAIN(TestEmgSummarySelection)
#include "tst_emgsummaryselection.moc"
