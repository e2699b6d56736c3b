// core/emg/SpectralFatigue: MDF, MNF and band power against SciPy (golden
// cases of make_welch_golden.py, and a real LabChart EMG recording band-passed
// by the project's own pipeline, as `sare emg filter` does), and every input
// that gets a reason instead of indices.
#include "core/emg/FastEmgPipeline.h"
#include "core/emg/SpectralFatigue.h"
#include "core/storage/RecordingReader.h"
#include "tests/emg/WelchGoldenData.h"

#include <QTest>

#include <cmath>
#include <limits>
#include <stdexcept>
#include <vector>

using namespace sare::emg;

namespace {

// 2 x noise-free sines at 10 kHz, well inside the band, `seconds` long.
std::vector<double> sines(double fs, double seconds)
{
    std::vector<double> x(std::size_t(std::llround(fs * seconds)));
    for (std::size_t i = 0; i < x.size(); ++i)
        x[i] = std::sin(2.0 * 3.141592653589793 * 120.0 * double(i) / fs) +
               0.5 * std::sin(2.0 * 3.141592653589793 * 230.0 * double(i) / fs);
    return x;
}

void verifyClose(double value, double reference, const char *what)
{
    QVERIFY2(golden::relativeError(value, reference) <= 1e-9, qPrintable(QStringLiteral("%1: %2, SciPy %3")
                                                                             .arg(QLatin1String(what))
                                                                             .arg(value, 0, 'g', 17)
                                                                             .arg(reference, 0, 'g', 17)));
}

} // namespace

class TestSpectralFatigue : public QObject {
    Q_OBJECT

private slots:
    void matchesScipy_data();
    void matchesScipy();
    void realRecordingMatchesScipy();
    void realRecordingTooSlowForDefaultBand();
    void defaultNeedsTwoWindows();
    void tooShortForOneWindow();
    void emptySignal();
    void nanAndInfinityNamed();
    void sampleRateTooLow();
    void noPowerInBand();
    void bandWithoutBin();
    void refusesBadSettings();
    void settingsForReports();
};

void TestSpectralFatigue::matchesScipy_data()
{
    QTest::addColumn<int>("index");
    const auto cases = golden::readWelchCases();
    for (std::size_t i = 0; i < cases.size(); ++i)
        QTest::newRow(cases[i].name.toUtf8().constData()) << int(i);
}

void TestSpectralFatigue::matchesScipy()
{
    QFETCH(int, index);
    golden::WelchCase c = golden::readWelchCases().at(std::size_t(index));
    c.settings.minimumWindows = 1; // the golden cases include one exactly one window long
    SpectralFatigue fatigue(c.settings, c.fs);
    const SpectralOutcome out = fatigue.analyse(c.samples);
    QVERIFY2(out.ok(), out.problem ? out.problem->describe("golden case").c_str() : "");
    QVERIFY(!out.problem);
    verifyClose(out.indices->mdfHz, c.mdf, "MDF");
    verifyClose(out.indices->mnfHz, c.mnf, "MNF");
    verifyClose(out.indices->bandPower, c.bandPower, "band power");
    QCOMPARE(out.indices->segments, c.segments);
    QCOMPARE(out.indices->bandBins, c.bandBins);
}

void TestSpectralFatigue::realRecordingMatchesScipy()
{
    // tests/data/emg/labchart_emg_cut.csv: 20 s of a real LabChart EMG channel
    // (tests/data/labchart/SOURCE.txt); SciPy saw `sare emg filter`'s band-passed column of it.
    const QStringList g = golden::readLines(QStringLiteral("labchart_emg_fatigue.txt"));
    QMap<QString, QStringList> v;
    for (const QString &line : g) {
        QStringList w = line.split(QLatin1Char(' '));
        const QString key = w.takeFirst();
        v[key] = w;
    }
    const sare::storage::Recording rec =
        sare::storage::RecordingReader().read(golden::dataPath(QStringLiteral("labchart_emg_cut.csv")));
    const sare::storage::Channel &emg =
        sare::storage::RecordingReader::requireChannel(rec, QStringLiteral("EMG"));
    QCOMPARE(emg.sampleRateHz, golden::toDouble(v["fs"].at(0)));
    EmgPipelineSettings filter;
    filter.bandPassLowHz = golden::toDouble(v["bandpass"].at(0));
    filter.bandPassHighHz = golden::toDouble(v["bandpass"].at(1));
    FastEmgPipeline pipeline(filter, emg.sampleRateHz);
    const EmgChannelResult bandpassed = pipeline.process(std::span<const double>(emg.samples));
    double squares = 0.0;
    for (double x : bandpassed.bandpassed)
        squares += x * x;
    verifyClose(std::sqrt(squares / double(bandpassed.bandpassed.size())),
                golden::toDouble(v["bandpassed_rms"].at(0)), "band-passed RMS");

    SpectralFatigueSettings s;
    s.windowS = golden::toDouble(v["window_s"].at(0));
    s.overlapFraction = golden::toDouble(v["overlap"].at(0));
    s.bandLowHz = golden::toDouble(v["band"].at(0));
    s.bandHighHz = golden::toDouble(v["band"].at(1));
    QCOMPARE(s.segmentLength(emg.sampleRateHz), std::size_t(v["nperseg"].at(0).toULongLong()));
    SpectralFatigue fatigue(s, emg.sampleRateHz);
    const SpectralOutcome out = fatigue.analyse(bandpassed.bandpassed);
    QVERIFY(out.ok());
    verifyClose(out.indices->mdfHz, golden::toDouble(v["mdf"].at(0)), "MDF");
    verifyClose(out.indices->mnfHz, golden::toDouble(v["mnf"].at(0)), "MNF");
    verifyClose(out.indices->bandPower, golden::toDouble(v["band_power"].at(0)), "band power");
    QCOMPARE(out.indices->segments, std::size_t(v["segments"].at(0).toULongLong()));
    QCOMPARE(out.indices->bandBins, std::size_t(v["band_bins"].at(0).toULongLong()));
}

void TestSpectralFatigue::realRecordingTooSlowForDefaultBand()
{
    // The same real channel is sampled at 100 Hz: the default 50-400 Hz band cannot be resolved.
    const sare::storage::Recording rec =
        sare::storage::RecordingReader().read(golden::dataPath(QStringLiteral("labchart_emg_cut.csv")));
    const sare::storage::Channel &emg = rec.channels.front();
    SpectralFatigue fatigue(SpectralFatigueSettings{}, emg.sampleRateHz);
    const SpectralOutcome out = fatigue.analyse(emg.samples);
    QVERIFY(!out.ok());
    QCOMPARE(out.problem->kind, SpectralProblem::Kind::SampleRateTooLow);
    QCOMPARE(QString::fromStdString(out.problem->describe("channel EMG")),
             QStringLiteral("channel EMG: sampled at 100 Hz, too slowly for the 50-400 Hz band (its Nyquist "
                            "frequency 50 Hz must be above 400 Hz)"));
}

void TestSpectralFatigue::defaultNeedsTwoWindows()
{
    SpectralFatigue fatigue(SpectralFatigueSettings{}, 10000.0);
    QCOMPARE(fatigue.minimumSamples(), std::size_t(5000));
    const std::vector<double> x = sines(10000.0, 0.4999);
    const SpectralOutcome out = fatigue.analyse(x);
    QVERIFY(!out.ok());
    QCOMPARE(out.problem->kind, SpectralProblem::Kind::TooShort);
    QCOMPARE(QString::fromStdString(out.problem->describe("lift 3 of channel LES-left")),
             QStringLiteral("lift 3 of channel LES-left: 0.4999 s, shorter than two 0.25 s windows"));
    // Exactly two windows is enough, and the sines' power is found where it is.
    const SpectralOutcome two = fatigue.analyse(sines(10000.0, 0.5));
    QVERIFY(two.ok());
    QCOMPARE(two.indices->segments, std::size_t(3));
    QVERIFY(two.indices->mdfHz > 100.0 && two.indices->mdfHz < 240.0);
    QVERIFY(two.indices->mnfHz > 120.0 && two.indices->mnfHz < 230.0);
}

void TestSpectralFatigue::tooShortForOneWindow()
{
    SpectralFatigueSettings s;
    s.minimumWindows = 1;
    SpectralFatigue fatigue(s, 10000.0);
    const SpectralOutcome out = fatigue.analyse(sines(10000.0, 0.18));
    QVERIFY(!out.ok());
    QCOMPARE(QString::fromStdString(out.problem->describe("lift 3 of channel LES-left")),
             QStringLiteral("lift 3 of channel LES-left: 0.18 s, shorter than one 0.25 s window"));
}

void TestSpectralFatigue::emptySignal()
{
    SpectralFatigue fatigue(SpectralFatigueSettings{}, 2000.0);
    const SpectralOutcome out = fatigue.analyse(std::span<const double>());
    QVERIFY(!out.ok() && !out.indices);
    QCOMPARE(out.problem->kind, SpectralProblem::Kind::Empty);
    QCOMPARE(QString::fromStdString(out.problem->describe("channel LES-right")),
             QStringLiteral("channel LES-right: no samples"));
}

void TestSpectralFatigue::nanAndInfinityNamed()
{
    SpectralFatigue fatigue(SpectralFatigueSettings{}, 2000.0);
    std::vector<double> x = sines(2000.0, 2.0);
    x[1234] = std::numeric_limits<double>::quiet_NaN();
    x[2000] = std::numeric_limits<double>::infinity();
    SpectralOutcome out = fatigue.analyse(x);
    QVERIFY(!out.ok());
    QCOMPARE(out.problem->kind, SpectralProblem::Kind::NonFinite);
    QCOMPARE(out.problem->sampleIndex, std::size_t(1234));
    QCOMPARE(
        QString::fromStdString(out.problem->describe("lift 2 of channel LES-left")),
        QStringLiteral("lift 2 of channel LES-left: sample 1234 is NaN; the spectrum needs finite samples"));
    x[1234] = 0.0;
    x[3999] = -std::numeric_limits<double>::infinity();
    out = fatigue.analyse(x);
    QCOMPARE(out.problem->sampleIndex, std::size_t(2000));
    QVERIFY(QString::fromStdString(out.problem->describe("c"))
                .contains(QLatin1String("sample 2000 is +infinity")));
    x[2000] = 0.0;
    out = fatigue.analyse(x);
    QVERIFY(QString::fromStdString(out.problem->describe("c"))
                .contains(QLatin1String("sample 3999 is -infinity")));
}

void TestSpectralFatigue::sampleRateTooLow()
{
    // fs / 2 = 400 Hz: the band's top bin would be the Nyquist bin, which the band-pass has already removed.
    SpectralFatigue fatigue(SpectralFatigueSettings{}, 800.0);
    const SpectralOutcome out = fatigue.analyse(sines(800.0, 2.0));
    QVERIFY(!out.ok());
    QCOMPARE(out.problem->kind, SpectralProblem::Kind::SampleRateTooLow);
    QCOMPARE(
        QString::fromStdString(out.problem->describe("channel LES-left")),
        QStringLiteral("channel LES-left: sampled at 800 Hz, too slowly for the 50-400 Hz band (its Nyquist "
                       "frequency 400 Hz must be above 400 Hz)"));
    QVERIFY(SpectralFatigue(SpectralFatigueSettings{}, 801.0).analyse(sines(801.0, 2.0)).ok());
}

void TestSpectralFatigue::noPowerInBand()
{
    SpectralFatigue fatigue(SpectralFatigueSettings{}, 1000.0);
    for (double level : {0.0, 0.1, -3.7e5}) {
        const std::vector<double> constant(1000, level);
        const SpectralOutcome out = fatigue.analyse(constant);
        QVERIFY2(!out.ok(), qPrintable(QString::number(level)));
        QCOMPARE(out.problem->kind, SpectralProblem::Kind::NoBandPower);
        QCOMPARE(
            QString::fromStdString(out.problem->describe("channel LES-left")),
            QStringLiteral("channel LES-left: no power between 50 and 400 Hz (a constant or zero signal)"));
    }
    // Power only outside the band (a 10 Hz sine) is also none in the band... to rounding: the Hann
    // window's leakage puts some there, so this one has indices, near the band's bottom.
    std::vector<double> slow(1000);
    for (std::size_t i = 0; i < slow.size(); ++i)
        slow[i] = std::sin(2.0 * 3.141592653589793 * 10.0 * double(i) / 1000.0);
    const SpectralOutcome leak = fatigue.analyse(slow);
    QVERIFY(leak.ok());
    QVERIFY(leak.indices->bandPower < 1e-6);
}

void TestSpectralFatigue::bandWithoutBin()
{
    SpectralFatigueSettings s;
    s.bandLowHz = 101.0; // 4 Hz bins at 1 kHz: 100 and 104 Hz, none in 101..103
    s.bandHighHz = 103.0;
    SpectralFatigue fatigue(s, 1000.0);
    const SpectralOutcome out = fatigue.analyse(sines(1000.0, 1.0));
    QVERIFY(!out.ok());
    QCOMPARE(out.problem->kind, SpectralProblem::Kind::NoBinInBand);
    QCOMPARE(QString::fromStdString(out.problem->describe("channel LES-left")),
             QStringLiteral("channel LES-left: no spectrum bin between 101 and 103 Hz (bins every 4 Hz: a "
                            "longer window resolves the band)"));
}

void TestSpectralFatigue::refusesBadSettings()
{
    const auto refused = [](auto change, double fs, const char *expected) {
        SpectralFatigueSettings s;
        change(s);
        try {
            SpectralFatigue f(s, fs);
        } catch (const std::invalid_argument &e) {
            return QString::fromUtf8(e.what()).contains(QLatin1String(expected));
        }
        return false;
    };
    QVERIFY(refused([](auto &s) { s.windowS = 0.0; }, 1000.0, "spectral window 0 s"));
    QVERIFY(refused([](auto &s) { s.windowS = std::nan(""); }, 1000.0, "spectral window"));
    QVERIFY(refused([](auto &s) { s.overlapFraction = 1.0; }, 1000.0, "overlap 1"));
    QVERIFY(refused([](auto &s) { s.overlapFraction = -0.1; }, 1000.0, "overlap -0.1"));
    QVERIFY(refused([](auto &s) { s.bandHighHz = 40.0; }, 1000.0, "spectral band 50 to 40 Hz"));
    QVERIFY(refused([](auto &s) { s.minimumWindows = 0; }, 1000.0, "at least one window"));
    QVERIFY(refused([](auto &) {}, 0.0, "sample rate 0 Hz"));
    QVERIFY(refused([](auto &) {}, std::nan(""), "sample rate nan Hz"));
    QVERIFY(refused([](auto &) {}, 4.0,
                    "spectral window 0.25 s is 1 sample(s) at 4 Hz")); // 0.25 s x 4 Hz = 1 sample
}

void TestSpectralFatigue::settingsForReports()
{
    SpectralFatigueSettings s;
    s.windowS = 0.5;
    s.bandHighHz = 450.0;
    const QJsonObject j = s.toJson();
    QCOMPARE(j.value(QStringLiteral("window_s")).toDouble(), 0.5);
    QCOMPARE(j.value(QStringLiteral("overlap_fraction")).toDouble(), 0.5);
    QCOMPARE(j.value(QStringLiteral("band_low_hz")).toDouble(), 50.0);
    QCOMPARE(j.value(QStringLiteral("band_high_hz")).toDouble(), 450.0);
    QCOMPARE(j.value(QStringLiteral("minimum_windows")).toInt(), 2);
    QVERIFY(s.describe().contains(QLatin1String("Hann window of 0.5 s")));
    QVERIFY(s.describe().contains(QLatin1String("from 50 to 450 Hz")));
    QCOMPARE(s.segmentLength(10000.0), std::size_t(5000));
    QCOMPARE(s.overlapSamples(10000.0), std::size_t(2500));
    QCOMPARE(SpectralFatigueSettings{}.segmentLength(1000.5), std::size_t(250));
    QCOMPARE(SpectralFatigueSettings{}.overlapSamples(2004.0), std::size_t(250)); // 501 / 2
}

QTEST_GUILESS_MAIN(TestSpectralFatigue)
#include "tst_spectralfatigue.moc"
