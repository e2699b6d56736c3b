// `sare emg summary`'s MDF and MNF (issue 24) through the built binary, on CSVs
// written here: the JSON numbers equal SpectralFatigue run directly on the
// band-passed signal of the same samples; a short lift, a slow channel and a
// NaN get a reason naming the channel (and lift), never a 0; a spectrum that
// falls lift by lift gives a negative --fatigue slope; bad options exit 2.

#include "core/emg/FastEmgPipeline.h"
#include "core/emg/SpectralFatigue.h"
#include "tests/SeededNoise.h"
#include "tests/app/SareCli.h"

#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QTemporaryDir>
#include <QTest>

#include <cmath>
#include <cstdint>
#include <numbers>
#include <span>
#include <vector>

namespace {

using Run = sare::test::CliRun;
using sare::test::runSare;

using Noise = sare::test::SeededNoise;

struct Burst {
    double startS;
    double endS;
};

// Uniform noise bursts on quiet noise: what the envelope segmentation cuts into lifts.
std::vector<double> bursts(double fs, double seconds, const std::vector<Burst> &on, std::uint64_t seed)
{
    Noise noise(seed);
    std::vector<double> x(std::size_t(seconds * fs));
    for (std::size_t i = 0; i < x.size(); ++i) {
        const double t = double(i) / fs;
        double a = 0.02;
        for (const Burst &b : on)
            if (t >= b.startS && t < b.endS)
                a = 1.0;
        x[i] = a * noise.next();
    }
    return x;
}

// Band-limited noise in lift k (1-based): 16 sines of random frequency within
// +-30 Hz of 260 - 10 k Hz and random phase, so the spectrum falls lift by lift.
std::vector<double> fallingSpectrum(double fs, const std::vector<Burst> &lifts)
{
    Noise noise(7);
    const double seconds = lifts.back().endS + 1.0;
    std::vector<double> x(std::size_t(seconds * fs));
    for (std::size_t i = 0; i < x.size(); ++i)
        x[i] = 0.02 * noise.next();
    for (std::size_t k = 0; k < lifts.size(); ++k) {
        const double centre = 260.0 - 10.0 * double(k + 1);
        for (int j = 0; j < 16; ++j) {
            const double f = centre + 30.0 * noise.next();
            const double phase = std::numbers::pi * noise.next();
            for (auto i = std::size_t(lifts[k].startS * fs); i < std::size_t(lifts[k].endS * fs); ++i)
                x[i] += 0.25 * std::sin(2.0 * std::numbers::pi * f * double(i) / fs + phase);
        }
    }
    return x;
}

// time_s and one column per channel, every value in 17 digits (it reads back exactly).
QString writeCsv(const QTemporaryDir &dir, const QString &name, double fs, const QStringList &names,
                 const std::vector<std::vector<double>> &channels, qsizetype nanRow = -1)
{
    const QString path = dir.filePath(name);
    QFile f(path);
    if (!f.open(QIODevice::WriteOnly))
        qFatal("cannot write the CSV");
    QByteArray text = "time_s";
    for (const QString &n : names)
        text += ',' + n.toUtf8();
    text += '\n';
    for (std::size_t i = 0; i < channels.front().size(); ++i) {
        text += QByteArray::number(double(i) / fs, 'g', 17);
        for (std::size_t c = 0; c < channels.size(); ++c)
            text += ',' + (c == 0 && qsizetype(i) == nanRow ? QByteArray("NaN")
                                                            : QByteArray::number(channels[c][i], 'g', 17));
        text += '\n';
    }
    f.write(text);
    return path;
}

QJsonObject summaryJson(const QStringList &args)
{
    const Run r = runSare(QStringList{"emg", "summary"} + args + QStringList{"--json"});
    if (r.exitCode != 0)
        qWarning("sare failed (%d): %s", r.exitCode, r.err.constData());
    return QJsonDocument::fromJson(r.out).object();
}

QJsonObject channelNamed(const QJsonObject &summary, const QString &name)
{
    for (const QJsonValue &c : summary.value("channels").toArray())
        if (c.toObject().value("name").toString() == name)
            return c.toObject();
    return {};
}

// The JSON's MDF and MNF equal SpectralFatigue's on these band-passed samples.
void compareIndices(const QJsonObject &o, const sare::emg::SpectralOutcome &direct)
{
    QVERIFY2(direct.ok(), direct.ok() ? "" : direct.problem->describe("direct").c_str());
    QCOMPARE(o.value("mdf_hz").toDouble(), direct.indices->mdfHz);
    QCOMPARE(o.value("mnf_hz").toDouble(), direct.indices->mnfHz);
    QVERIFY(o.value("spectral_problem").isNull());
}

} // namespace

class TestEmgSummarySpectralCli : public QObject {
    Q_OBJECT

private Q_SLOTS:
    void initTestCase() { QVERIFY(m_dir.isValid()); }

    void jsonEqualsSpectralFatigueOnTheBandPassedSignal()
    {
        const double fs = 2000.0;
        const std::vector<std::vector<double>> raw{
            bursts(fs, 8.0, {{1.0, 2.0}, {3.5, 4.5}, {6.0, 7.0}}, 11),
            bursts(fs, 8.0, {{0.8, 1.6}, {2.5, 3.3}, {4.2, 5.0}, {5.9, 6.7}}, 23)};
        const QString csv = writeCsv(m_dir, "bursts.csv", fs, {"EMG A (mV)", "EMG B (mV)"}, raw);
        const QJsonObject o = summaryJson({"--input", csv});
        QCOMPARE(o.value("settings").toObject().value("spectral").toObject(),
                 sare::emg::SpectralFatigueSettings{}.toJson());
        const QJsonArray channels = o.value("channels").toArray();
        QCOMPARE(channels.size(), 2);
        for (qsizetype c = 0; c < channels.size(); ++c) {
            const QJsonObject ch = channels[c].toObject();
            const double rate = ch.value("fs_hz").toDouble();
            QVERIFY(std::fabs(rate - fs) < 1e-6);
            sare::emg::FastEmgPipeline pipeline(sare::emg::EmgPipelineSettings{}, rate);
            const sare::emg::EmgChannelResult processed = pipeline.process(raw[std::size_t(c)]);
            sare::emg::SpectralFatigue direct(sare::emg::SpectralFatigueSettings{}, rate);
            compareIndices(ch, direct.analyse(processed.bandpassed));
            const QJsonArray lifts = ch.value("lifts").toArray();
            QCOMPARE(lifts.size(), c == 0 ? 3 : 4);
            for (const QJsonValue &v : lifts) {
                const QJsonObject lift = v.toObject();
                // The lift's samples, as LiftWindow::fromSamples numbered them.
                const auto begin = std::size_t(std::llround(lift.value("start_s").toDouble() * rate));
                const auto end = std::size_t(std::llround(lift.value("end_s").toDouble() * rate));
                compareIndices(
                    lift, direct.analyse(
                              std::span<const double>(processed.bandpassed).subspan(begin, end - begin)));
                QVERIFY(lift.value("mdf_hz").toDouble() > 50.0 && lift.value("mdf_hz").toDouble() < 400.0);
            }
        }

        // A batch's CSV row carries the same numbers; its JSON line the same fields.
        const Run batch = runSare({"emg", "summary", "--input", csv, "--input", csv});
        QVERIFY2(batch.exitCode == 0, batch.err.constData());
        const QList<QByteArray> rows = batch.out.trimmed().split('\n');
        const QList<QByteArray> header = rows[0].split(',');
        const QList<QByteArray> first = rows[1].split(',');
        QCOMPARE(first.size(), header.size());
        QCOMPARE(first[header.indexOf("mdf_hz")].toDouble(),
                 channels[0].toObject().value("mdf_hz").toDouble());
        QCOMPARE(first[header.indexOf("mnf_hz")].toDouble(),
                 channels[0].toObject().value("mnf_hz").toDouble());

        // Text: MDF and MNF per channel and per lift, no warnings.
        const Run text = runSare({"emg", "summary", "--input", csv});
        QVERIFY2(text.exitCode == 0, text.err.constData());
        QVERIFY2(text.out.contains("MDF ") && text.out.contains("mdf_hz"), text.out.constData());
        QVERIFY2(!text.err.contains("warning"), text.err.constData());
    }

    void noSpectralGivesNoIndices()
    {
        const double fs = 2000.0;
        const QString csv =
            writeCsv(m_dir, "plain.csv", fs, {"EMG A (mV)"}, {bursts(fs, 6.0, {{1.0, 2.0}, {3.5, 4.5}}, 5)});
        const QJsonObject o = summaryJson({"--input", csv, "--no-spectral"});
        QVERIFY(o.value("settings").isObject());
        QVERIFY(!o.value("settings").toObject().contains("spectral"));
        const QJsonObject ch = channelNamed(o, "EMG A");
        QVERIFY(ch.contains("peak"));
        QVERIFY(!ch.contains("mdf_hz") && !ch.contains("mnf_hz") && !ch.contains("spectral_problem"));
        QCOMPARE(ch.value("lifts").toArray().size(), 2);
        for (const QJsonValue &lift : ch.value("lifts").toArray())
            QVERIFY(!lift.toObject().contains("mdf_hz"));
        const Run text = runSare({"emg", "summary", "--input", csv, "--no-spectral"});
        QCOMPARE(text.exitCode, 0);
        QVERIFY(!text.out.contains("mdf_hz") && !text.out.contains("MDF"));
    }

    void shortLiftGetsNullAndTheReason()
    {
        const double fs = 2000.0;
        const QString csv = writeCsv(m_dir, "short.csv", fs, {"EMG A (mV)"},
                                     {bursts(fs, 7.0, {{1.0, 2.0}, {3.0, 3.3}, {4.5, 5.5}}, 9)});
        const QJsonObject ch = channelNamed(summaryJson({"--input", csv}), "EMG A");
        const QJsonArray lifts = ch.value("lifts").toArray();
        QCOMPARE(lifts.size(), 3);
        QVERIFY(lifts[0].toObject().value("mdf_hz").isDouble());
        const QJsonObject shortLift = lifts[1].toObject();
        QVERIFY(shortLift.value("duration_s").toDouble() < 0.5);
        QVERIFY(shortLift.value("mdf_hz").isNull() && shortLift.value("mnf_hz").isNull());
        const QString reason = shortLift.value("spectral_problem").toString();
        QVERIFY2(reason.startsWith("lift 2 of channel EMG A: ") &&
                     reason.contains("shorter than two 0.25 s windows"),
                 qPrintable(reason));
        QVERIFY(lifts[2].toObject().value("mdf_hz").isDouble());
        QVERIFY(ch.value("mdf_hz").isDouble());

        // Text: a "-" in the table, the reason on stderr, and not a failure.
        const Run text = runSare({"emg", "summary", "--input", csv});
        QCOMPARE(text.exitCode, 0);
        QVERIFY2(text.err.contains("sare: warning: no MDF/MNF for lift 2 of channel EMG A: "),
                 text.err.constData());
        QCOMPARE(text.err.count("warning"), 1);
        // A longer window makes every lift too short; the channel keeps its indices.
        const QJsonObject longWindow =
            channelNamed(summaryJson({"--input", csv, "--spectral-window", "0.6"}), "EMG A");
        for (const QJsonValue &lift : longWindow.value("lifts").toArray())
            QVERIFY(lift.toObject()
                        .value("spectral_problem")
                        .toString()
                        .contains("shorter than two 0.6 s windows"));
        QVERIFY(longWindow.value("mdf_hz").isDouble());
    }

    void slowChannelGetsTheReason()
    {
        const double fs = 500.0;
        const QString csv = writeCsv(m_dir, "slow.csv", fs, {"EMG A (mV)"},
                                     {bursts(fs, 8.0, {{1.0, 2.0}, {3.5, 4.5}, {6.0, 7.0}}, 3)});
        // The band follows the band-pass by default, so a 50-200 Hz pipeline gives indices at 500 Hz.
        const QJsonObject fits =
            channelNamed(summaryJson({"--input", csv, "--bandpass-high", "200"}), "EMG A");
        QVERIFY(fits.value("mdf_hz").toDouble() > 50.0 && fits.value("mdf_hz").toDouble() < 200.0);
        QCOMPARE(fits.value("lifts").toArray().size(), 3);

        const QStringList slow{"--input", csv, "--bandpass-high", "200", "--spectral-high", "300"};
        const QJsonObject ch = channelNamed(summaryJson(slow), "EMG A");
        QVERIFY(ch.value("mdf_hz").isNull() && ch.value("mnf_hz").isNull());
        const QString reason = ch.value("spectral_problem").toString();
        QVERIFY2(reason.startsWith("channel EMG A: sampled at 500 Hz, too slowly for the 50-300 Hz band"),
                 qPrintable(reason));
        for (const QJsonValue &lift : ch.value("lifts").toArray())
            QVERIFY(lift.toObject()
                        .value("spectral_problem")
                        .toString()
                        .contains("of channel EMG A: sampled at 500 Hz"));
        QVERIFY(ch.value("peak").toDouble() > 0.1); // the rest of the summary is still there

        const Run text = runSare(QStringList{"emg", "summary"} + slow);
        QCOMPARE(text.exitCode, 0);
        QVERIFY2(text.err.contains("no MDF/MNF for channel EMG A: sampled at 500 Hz") &&
                     text.err.contains("3 of its lifts have no MDF/MNF for the same reason"),
                 text.err.constData());
        QCOMPARE(text.err.count('\n'), 1);
        // At the default 50-400 Hz pipeline the filters themselves refuse the channel, naming it.
        const Run refused = runSare({"emg", "summary", "--input", csv});
        QCOMPARE(refused.exitCode, 1);
        QVERIFY2(refused.err.contains("'EMG A': sampled at 500 Hz"), refused.err.constData());
    }

    void nanSampleNamesTheChannel()
    {
        const double fs = 2000.0;
        const std::vector<Burst> on{{1.0, 2.0}, {3.5, 4.5}};
        const QString csv = writeCsv(m_dir, "nan.csv", fs, {"EMG A (mV)", "EMG B (mV)"},
                                     {bursts(fs, 6.0, on, 1), bursts(fs, 6.0, on, 2)}, 3000);
        const QJsonObject o = summaryJson({"--input", csv});
        const QJsonArray skipped = o.value("skipped").toArray();
        QCOMPARE(skipped.size(), 1);
        QCOMPARE(skipped[0].toObject().value("name").toString(), QString("EMG A"));
        QVERIFY2(skipped[0].toObject().value("reason").toString().contains("NaN"),
                 qPrintable(skipped[0].toObject().value("reason").toString()));
        QVERIFY(channelNamed(o, "EMG A").isEmpty());
        QVERIFY(channelNamed(o, "EMG B").value("mdf_hz").isDouble()); // the other channel is not held back
        const Run only = runSare({"emg", "summary", "--input", csv, "--channel", "EMG A"});
        QCOMPARE(only.exitCode, 1);
        QVERIFY2(only.err.contains("'EMG A'") && only.err.contains("NaN"), only.err.constData());
    }

    void fatigueShowsAFallingSpectrum()
    {
        const double fs = 2000.0;
        std::vector<Burst> lifts;
        for (int k = 0; k < 12; ++k)
            lifts.push_back({1.0 + 2.0 * k, 2.2 + 2.0 * k});
        const QString csv = writeCsv(m_dir, "falling.csv", fs, {"EMG A (mV)"}, {fallingSpectrum(fs, lifts)});
        const QJsonObject ch = channelNamed(summaryJson({"--input", csv, "--fatigue"}), "EMG A");
        QCOMPARE(ch.value("lift_count").toInt(), 12);
        const QJsonObject fatigue = ch.value("fatigue").toObject();
        QCOMPARE(fatigue.value("lifts").toInt(), 12);
        QVERIFY(fatigue.value("slope_absence").isNull() && fatigue.value("ci_absence").isNull() &&
                fatigue.value("quarter_absence").isNull());
        for (const char *index : {"mdf", "mnf"}) {
            const QJsonObject trend = fatigue.value(index).toObject();
            const QJsonObject perLift = trend.value("per_lift").toObject();
            QCOMPARE(perLift.value("n").toInt(), 12);
            QVERIFY2(perLift.value("ci95_high").toDouble() < 0.0,
                     qPrintable(QString::number(perLift.value("ci95_high").toDouble())));
            QVERIFY(perLift.value("ci95_low").toDouble() < perLift.value("slope").toDouble());
            // About -10 Hz per lift, one lift every 2 s: about -300 Hz per minute.
            QVERIFY2(std::fabs(perLift.value("slope").toDouble() + 10.0) < 3.0,
                     qPrintable(QString::number(perLift.value("slope").toDouble())));
            const QJsonObject perMinute = trend.value("per_minute").toObject();
            QVERIFY(
                std::fabs(perMinute.value("slope").toDouble() - perLift.value("slope").toDouble() * 30.0) <
                0.05 * std::fabs(perMinute.value("slope").toDouble()));
            QVERIFY(perMinute.value("ci95_high").toDouble() < 0.0);
            QVERIFY(trend.value("quarter_change_pct").toDouble() < -20.0);
        }
        // Without --fatigue the JSON has no trend; the text form prints it.
        QVERIFY(!channelNamed(summaryJson({"--input", csv}), "EMG A").contains("fatigue"));
        const Run text = runSare({"emg", "summary", "--input", csv, "--fatigue"});
        QCOMPARE(text.exitCode, 0);
        QVERIFY2(text.out.contains("fatigue trend over 12 lifts") && text.out.contains("Hz/lift") &&
                     text.out.contains("Hz/min") && text.out.contains("first to last quarter -"),
                 text.out.constData());
    }

    void fatigueSaysWhatIsMissing()
    {
        const double fs = 2000.0;
        const QString csv =
            writeCsv(m_dir, "two.csv", fs, {"EMG A (mV)"}, {bursts(fs, 5.0, {{1.0, 2.0}, {3.0, 4.0}}, 4)});
        const QJsonObject fatigue =
            channelNamed(summaryJson({"--input", csv, "--fatigue"}), "EMG A").value("fatigue").toObject();
        QCOMPARE(fatigue.value("lifts").toInt(), 2);
        QVERIFY(fatigue.value("mdf").toObject().value("per_lift").isObject());
        QVERIFY(fatigue.value("mdf").toObject().value("per_lift").toObject().value("ci95_low").isNull());
        QCOMPARE(fatigue.value("ci_absence").toString(),
                 QString("2 lifts with spectral indices; a confidence interval needs 3"));
        QVERIFY(fatigue.value("mdf").toObject().value("quarter_change_pct").isNull());
        QCOMPARE(fatigue.value("quarter_absence").toString(),
                 QString("2 lifts with spectral indices; quarters need 4"));
        const Run text = runSare({"emg", "summary", "--input", csv, "--fatigue"});
        QVERIFY2(text.out.contains("no quarter change: 2 lifts with spectral indices; quarters need 4") &&
                     text.out.contains("no confidence interval: 2 lifts"),
                 text.out.constData());
    }

    void badOptionsAreRefused_data()
    {
        QTest::addColumn<QStringList>("options");
        QTest::addColumn<QString>("named");
        QTest::newRow("window 0") << QStringList{"--spectral-window", "0"} << QString("--spectral-window");
        QTest::newRow("window text") << QStringList{"--spectral-window", "long"}
                                     << QString("--spectral-window");
        QTest::newRow("window NaN") << QStringList{"--spectral-window", "nan"}
                                    << QString("--spectral-window");
        QTest::newRow("overlap 1") << QStringList{"--spectral-overlap", "1"} << QString("--spectral-overlap");
        QTest::newRow("overlap negative")
            << QStringList{"--spectral-overlap", "-0.1"} << QString("--spectral-overlap");
        QTest::newRow("band upside down")
            << QStringList{"--spectral-low", "400", "--spectral-high", "50"} << QString("upside down");
        QTest::newRow("low above the band-pass's high")
            << QStringList{"--spectral-low", "450"} << QString("the one not given follows the band-pass");
        QTest::newRow("fatigue without spectra")
            << QStringList{"--fatigue", "--no-spectral"} << QString("--no-spectral");
        QTest::newRow("window and no-spectral")
            << QStringList{"--spectral-window", "0.5", "--no-spectral"} << QString("contradict");
    }

    void badOptionsAreRefused()
    {
        QFETCH(QStringList, options);
        QFETCH(QString, named);
        const Run r = runSare(QStringList{"emg", "summary", "--input", m_dir.filePath("none.csv")} + options);
        QCOMPARE(r.exitCode, 2);
        QVERIFY2(r.err.contains(named.toUtf8()), r.err.constData());
    }

    void fatigueInABatchNeedsJson()
    {
        const Run r = runSare({"emg", "summary", "--input", m_dir.path(), "--fatigue"});
        QCOMPARE(r.exitCode, 2);
        QVERIFY2(r.err.contains("--fatigue in a batch needs --json"), r.err.constData());
    }

private:
    QTemporaryDir m_dir;
};

QTEST_GUILESS_MAIN(TestEmgSummarySpectralCli)
#include "tst_emgsummaryspectralcli.moc"
