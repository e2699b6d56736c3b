// `sare emg summary` end to end through the built binary, on a CSV written here.

#include "tests/SeededNoise.h"
#include "tests/app/SareCli.h"
#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QProcess>
#include <QTemporaryDir>
#include <QTest>

#include <cmath>
#include <cstdint>
#include <numbers>
#include <vector>

namespace {

using Run = sare::test::CliRun;
using sare::test::runSare;

constexpr double kFs = 2000.0;
constexpr double kSeconds = 8.0;

struct Burst {
    double startS;
    double endS;
};

const std::vector<Burst> kBurstsA{{1.0, 2.0}, {3.5, 4.5}, {6.0, 7.0}};
const std::vector<Burst> kBurstsB{{0.8, 1.4}, {2.5, 3.1}, {4.2, 4.8}, {5.9, 6.5}};

using Noise = sare::test::SeededNoise;

double amplitude(double t, const std::vector<Burst> &bursts)
{
    for (const Burst &b : bursts) {
        if (t >= b.startS && t < b.endS)
            return 1.0;
    }
    return 0.02;
}

// Strain cycle over each of channel A's bursts: raised cosine from 0 to 20 %.
double strain(double t)
{
    for (const Burst &b : kBurstsA) {
        if (t >= b.startS && t < b.endS)
            return 10.0 * (1 - std::cos(2 * std::numbers::pi * (t - b.startS) / (b.endS - b.startS)));
    }
    return 0.0;
}

// time_s, two EMG channels of noise bursts (mV) and a strain channel, at 2 kHz.
QString writeCsv(const QTemporaryDir &dir)
{
    const QString path = dir.filePath(QStringLiteral("bursts.csv"));
    QFile f(path);
    if (!f.open(QIODevice::WriteOnly))
        qFatal("cannot write the CSV");
    Noise a(11), b(23);
    QByteArray text = "time_s,EMG A (mV),EMG B (mV),strain (%)\n";
    for (int i = 0; i < int(kSeconds * kFs); ++i) {
        const double t = double(i) / kFs;
        text += QByteArray::number(t, 'g', 17) + ',' +
                QByteArray::number(amplitude(t, kBurstsA) * a.next(), 'g', 17) + ',' +
                QByteArray::number(amplitude(t, kBurstsB) * b.next(), 'g', 17) + ',' +
                QByteArray::number(strain(t), 'g', 17) + '\n';
    }
    f.write(text);
    return path;
}

void checkLifts(const QJsonArray &lifts, const std::vector<Burst> &bursts, double toleranceS)
{
    QCOMPARE(lifts.size(), qsizetype(bursts.size()));
    for (qsizetype k = 0; k < lifts.size(); ++k) {
        const QJsonObject l = lifts.at(k).toObject();
        QCOMPARE(l.value("index").toInt(), int(k + 1));
        const double start = l.value("start_s").toDouble();
        const double end = l.value("end_s").toDouble();
        QVERIFY2(std::fabs(start - bursts[std::size_t(k)].startS) < toleranceS,
                 qPrintable(QString::number(start)));
        QVERIFY2(std::fabs(end - bursts[std::size_t(k)].endS) < toleranceS, qPrintable(QString::number(end)));
        QVERIFY(std::fabs(l.value("duration_s").toDouble() - (end - start)) < 1e-9);
        QVERIFY(l.value("peak").toDouble() > 0.1);
        QVERIFY(l.value("iemg").toDouble() > 0.05);
    }
}

} // namespace

class TestEmgSummaryCli : public QObject {
    Q_OBJECT

private Q_SLOTS:
    void initTestCase()
    {
        QVERIFY(m_dir.isValid());
        m_csv = writeCsv(m_dir);
    }

    void testJsonGivesChannelsAndEnvelopeLifts()
    {
        const Run r =
            runSare({"emg", "summary", "--input", m_csv, "--channel", "EMG A", "--channel", "2", "--json"});
        QVERIFY2(r.exitCode == 0, r.err.constData());
        const QJsonObject o = QJsonDocument::fromJson(r.out).object();
        QCOMPARE(o.value("file").toString(), m_csv);
        const QJsonObject settings = o.value("settings").toObject();
        QVERIFY(settings.value("pipeline").isObject());
        QCOMPARE(settings.value("lifts").toObject().value("source").toString(), QString("envelope"));
        const QJsonArray channels = o.value("channels").toArray();
        QCOMPARE(channels.size(), 2);

        const QJsonObject a = channels.at(0).toObject();
        QCOMPARE(a.value("name").toString(), QString("EMG A"));
        QCOMPARE(a.value("unit").toString(), QString("mV"));
        QVERIFY(std::fabs(a.value("fs_hz").toDouble() - kFs) < 1e-6);
        QCOMPARE(a.value("samples").toInt(), int(kSeconds * kFs));
        QVERIFY(a.value("peak").toDouble() > 0.1);
        QVERIFY(a.value("iemg").toDouble() > 0.0);
        QCOMPARE(a.value("lift_count").toInt(), 3);
        checkLifts(a.value("lifts").toArray(), kBurstsA, 0.1);
        const QJsonObject peakStats = a.value("lift_statistics").toObject().value("peak").toObject();
        QCOMPARE(peakStats.value("n").toInt(), 3);
        QVERIFY(peakStats.value("sd").isDouble());
        QVERIFY(peakStats.value("ci95_low").toDouble() < peakStats.value("mean").toDouble());

        const QJsonObject b = channels.at(1).toObject();
        QCOMPARE(b.value("name").toString(), QString("EMG B"));
        QCOMPARE(b.value("lift_count").toInt(), 4);
        checkLifts(b.value("lifts").toArray(), kBurstsB, 0.1);
    }

    void testStrainChannelSetsTheLifts()
    {
        const Run r = runSare({"emg", "summary", "--input", m_csv, "--strain-channel", "strain", "--json"});
        QVERIFY2(r.exitCode == 0, r.err.constData());
        const QJsonObject o = QJsonDocument::fromJson(r.out).object();
        const QJsonObject lifts = o.value("settings").toObject().value("lifts").toObject();
        QCOMPARE(lifts.value("source").toString(), QString("strain"));
        QCOMPARE(lifts.value("strain_channel").toString(), QString("strain"));
        const QJsonArray channels = o.value("channels").toArray();
        QCOMPARE(channels.size(), 2); // the strain channel is not summarised as EMG
        // Strain lifts span where the strain is above 20 % of its range: acos(0.6) / 2pi of
        // each 1 s cycle (0.1476 s) in from either end; both EMG channels get the same windows.
        const double inset = std::acos(0.6) / (2 * std::numbers::pi);
        std::vector<Burst> expected;
        for (const Burst &burst : kBurstsA)
            expected.push_back({burst.startS + inset, burst.endS - inset});
        checkLifts(channels.at(0).toObject().value("lifts").toArray(), expected, 1.5 / kFs);
        const QJsonArray liftsB = channels.at(1).toObject().value("lifts").toArray();
        QCOMPARE(liftsB.size(), 3);
        QCOMPARE(
            liftsB.at(2).toObject().value("start_s").toDouble(),
            channels.at(0).toObject().value("lifts").toArray().at(2).toObject().value("start_s").toDouble());
    }

    void testPipelineOptionsReachTheFilters()
    {
        const Run base = runSare({"emg", "summary", "--input", m_csv, "--channel", "EMG A", "--json"});
        const Run smooth = runSare({"emg", "summary", "--input", m_csv, "--channel", "EMG A",
                                    "--envelope-lowpass", "3", "--notch", "50", "--json"});
        QVERIFY2(base.exitCode == 0 && smooth.exitCode == 0, smooth.err.constData());
        const QJsonObject b = QJsonDocument::fromJson(base.out).object();
        const QJsonObject s = QJsonDocument::fromJson(smooth.out).object();
        const QJsonObject pipeline = s.value("settings").toObject().value("pipeline").toObject();
        QCOMPARE(pipeline.value("envelope_lowpass_hz").toDouble(), 3.0);
        QCOMPARE(pipeline.value("notch_enabled").toBool(), true);
        // A lower envelope cut-off flattens the bursts: a lower peak.
        QVERIFY(s.value("channels").toArray().at(0).toObject().value("peak").toDouble() <
                b.value("channels").toArray().at(0).toObject().value("peak").toDouble());
    }

    void testTextTableWithoutJson()
    {
        const Run r = runSare({"emg", "summary", "--input", m_csv, "--channel", "EMG A"});
        QVERIFY2(r.exitCode == 0, r.err.constData());
        const QString text = QString::fromUtf8(r.out);
        QVERIFY(text.contains("EMG A"));
        QVERIFY(text.contains("lifts 3"));
        QVERIFY(text.contains("start_s"));
        QVERIFY(!text.trimmed().startsWith('{'));
    }

    void testBadOptionsExitTwoWithUsage()
    {
        Run r = runSare({"emg", "summary", "--input", m_csv, "--onset-k", "abc"});
        QCOMPARE(r.exitCode, 2);
        QVERIFY(r.err.contains("--onset-k"));
        QVERIFY(r.err.contains("usage: sare emg summary"));
        r = runSare({"emg", "summary", "--json"});
        QCOMPARE(r.exitCode, 2);
        QVERIFY(r.err.contains("--input"));
        r = runSare({"emg", "summary", "--input", m_csv, "--format", "xls"});
        QCOMPARE(r.exitCode, 2);
        // Above Nyquist at 2 kHz: every channel skipped, so nothing to summarise (exit 1, not 2:
        // whether a band fits is a property of each channel, known only after reading).
        r = runSare({"emg", "summary", "--input", m_csv, "--bandpass-high", "1500"});
        QCOMPARE(r.exitCode, 1);
        QVERIFY(r.err.contains("band-pass"));
        r = runSare({"emg", "summary", "--input", m_csv, "--strain-lower", "0.7"});
        QCOMPARE(r.exitCode, 2);
    }

    void testMissingFileOrChannelFails()
    {
        Run r = runSare({"emg", "summary", "--input", m_dir.filePath("none.csv"), "--json"});
        QCOMPARE(r.exitCode, 1);
        QVERIFY(r.err.contains("none.csv"));
        r = runSare({"emg", "summary", "--input", m_csv, "--channel", "EMG Z", "--json"});
        QCOMPARE(r.exitCode, 1);
        QVERIFY(r.err.contains("EMG Z"));
    }

private:
    QTemporaryDir m_dir;
    QString m_csv;
};

QTEST_GUILESS_MAIN(TestEmgSummaryCli)
#include "tst_emgsummarycli.moc"
