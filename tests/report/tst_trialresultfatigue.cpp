// The trial result's spectral fatigue (docs/reports.md, "Fatigue"; issue 24): a run whose lifts are
// sines falling 30 Hz a lift has an MDF slope of -30 Hz/lift over its included lifts only, with a
// lift too short for two Welch windows left out by name; the group's paired test of assisted
// against unassisted slopes equals a hand computation; results.json round-trips and a results.json
// written before the spectral stage still reads; a pooled group carries the same comparison.
#include "SyntheticTrial.h"
#include "tests/report/PreSpectralResultJson.h"

#include "core/report/PooledTrialResult.h"
#include "core/report/TrialGroupStatistics.h"
#include "core/report/TrialResultCsv.h"
#include "core/report/TrialResultJson.h"

#include <QJsonArray>
#include <QJsonDocument>
#include <QtTest>

#include <cmath>
#include <numbers>
#include <random>

using namespace sare::report;
using sare::emg::NormalisationMethod;
using sare::trial::TrialScenario;

namespace {

constexpr double kRate = 2000.0;

// Lift k (1-based) of 5 is a unit sine at frequencies[k - 1] Hz from 4k - 3.5 s to 4k - 0.5 s, on
// noise 100 times weaker; lift 6 lasts 0.3 s, shorter than two 0.25 s windows.
ScenarioRunInput fallingRun(const std::vector<double> &frequencies)
{
    ScenarioRunInput r;
    r.scenario = TrialScenario::LoadedUnassisted;
    r.recording = QStringLiteral("falling");
    r.channel = QStringLiteral("LES");
    r.emgRateHz = kRate;
    r.emg.assign(std::size_t(26.0 * kRate), 0.0);
    std::mt19937_64 rng(7);
    std::normal_distribution<double> noise(0.0, 0.01);
    for (double &v : r.emg)
        v = noise(rng);
    for (std::size_t k = 0; k < frequencies.size(); ++k) {
        const double start = 4.0 * double(k) + 0.5;
        for (std::size_t i = std::size_t(start * kRate); i < std::size_t((start + 3.0) * kRate); ++i)
            r.emg[i] += std::sin(2.0 * std::numbers::pi * frequencies[k] * double(i) / kRate);
        r.lifts.push_back({int(k) + 1, {start, start + 3.0}, true, {}});
    }
    r.lifts.push_back({int(frequencies.size()) + 1, {24.5, 24.8}, true, {}});
    return r;
}

TrialResult buildOne(const ScenarioRunInput &run)
{
    SubjectInput s;
    s.subject = QStringLiteral("S01");
    s.subjectNumber = 1;
    s.runs = {run};
    return TrialResultBuilder(QStringLiteral("fatigue"), NormalisationMethod::None).build({&s, 1});
}

// A run's result with only what the group step reads: its mean amplitudes and its MDF/MNF slopes
// (Hz per lift) over `lifts` lifts.
ScenarioResult slopeRun(TrialScenario scenario, std::optional<double> mdfSlope, double mnfSlope)
{
    ScenarioResult r;
    r.scenario = scenario;
    r.peak = sare::emg::summarise(std::vector<double>{sare::trial::armsSuit(scenario) ? 0.7 : 1.0});
    r.iemg = r.peak;
    sare::emg::FatigueTrend t;
    t.lifts = mdfSlope ? 10 : 1;
    if (mdfSlope) {
        t.mdf.perLift = sare::emg::LinearFit{10, *mdfSlope, 120.0, std::nullopt, std::nullopt};
        t.mnf.perLift = sare::emg::LinearFit{10, mnfSlope, 140.0, std::nullopt, std::nullopt};
    }
    r.fatigue = t;
    return r;
}

SubjectResult slopeSubject(const QString &code, double loadedAssisted, std::optional<double> loadedUnassisted)
{
    SubjectResult s;
    s.subject = code;
    s.inGroup = true;
    s.scenarios = {
        slopeRun(TrialScenario::UnloadedUnassisted, -0.2, -0.1),
        slopeRun(TrialScenario::UnloadedAssisted, -0.1, -0.1),
        slopeRun(TrialScenario::LoadedUnassisted, loadedUnassisted, 2.0 * loadedUnassisted.value_or(0)),
        slopeRun(TrialScenario::LoadedAssisted, loadedAssisted, 2.0 * loadedAssisted)};
    s.loaded = sare::emg::EfficiencyPair{0.3, 0.3};
    s.unloaded = s.loaded;
    return s;
}

// What a results.json written before the spectral stage holds.
QJsonObject withoutSpectral(QJsonObject j, const sare::emg::EmgPipelineSettings &pipeline)
{
    j = withoutSpectralKeys(j);
    j[QStringLiteral("methods")] = pipeline.describe();
    return j;
}

std::vector<SubjectInput> syntheticSubjects()
{
    return {test::subject(QStringLiteral("S01"), 1, 0.68, 0.78),
            test::subject(QStringLiteral("S02"), 2, 0.75, 0.80),
            test::subject(QStringLiteral("S03"), 3, 0.60, 0.70)};
}

} // namespace

class TestTrialResultFatigue : public QObject {
    Q_OBJECT
private slots:
    void testFallingSpectrumGivesANegativeSlopeOverIncludedLifts()
    {
        // Lift 3 (at 390 Hz) is marked invalid: measured, but not in the run's trend; with it the
        // slope would be -3 Hz/lift, without it -30.
        ScenarioRunInput run = fallingRun({300.0, 270.0, 390.0, 210.0, 180.0});
        run.lifts[2].valid = false;
        run.lifts[2].invalidReason = QStringLiteral("stepped");
        const TrialResult r = buildOne(run);
        QVERIFY(r.spectral);
        const ScenarioResult &sc = r.subjects[0].scenarios[0];
        QVERIFY2(sc.error.isEmpty(), qPrintable(sc.error));
        QCOMPARE(int(sc.lifts.size()), 6);
        // Within one bin (4 Hz for the 0.25 s window): the interpolated half-power point of a
        // line at bin k lies half a bin below it; the slope does not see that shift.
        for (int k : {0, 1, 3, 4}) {
            QVERIFY(sc.lifts[k].included && sc.lifts[k].mdfHz && sc.lifts[k].mnfHz);
            QVERIFY2(std::abs(*sc.lifts[k].mdfHz - (300.0 - 30.0 * k)) < 4.0,
                     qPrintable(QString::number(*sc.lifts[k].mdfHz)));
        }
        QVERIFY(!sc.lifts[2].included);
        QVERIFY(sc.lifts[2].mdfHz && std::abs(*sc.lifts[2].mdfHz - 390.0) < 4.0);
        QVERIFY(sc.fatigue);
        QCOMPARE(int(sc.fatigue->lifts), 4);
        const auto &fit = sc.fatigue->mdf.perLift;
        QVERIFY(fit && fit->n == 4);
        QVERIFY2(std::abs(fit->slope + 30.0) < 1.0, qPrintable(QString::number(fit->slope)));
        QVERIFY(fit->ciLow && fit->ciHigh && *fit->ciHigh < 0.0);
        QVERIFY(sc.fatigue->mnf.perLift && sc.fatigue->mnf.perLift->slope < -25.0);
        // 4 s between lifts: per second a quarter of per lift.
        QVERIFY(std::abs(sc.fatigue->mdf.perSecond->slope - fit->slope / 4.0) < 1e-9);
        QVERIFY(sc.fatigue->mdf.quarterChangePct && *sc.fatigue->mdf.quarterChangePct < -35.0);

        // Lift 6, 0.3 s: included (it has a peak), no indices, and says why.
        const LiftResult &shortLift = sc.lifts[5];
        QVERIFY(shortLift.included && shortLift.peak);
        QVERIFY(!shortLift.mdfHz && !shortLift.mnfHz);
        QVERIFY2(
            shortLift.spectralUnavailable.startsWith(QStringLiteral("lift 6: ")) &&
                shortLift.spectralUnavailable.contains(QStringLiteral("shorter than two 0.25 s windows")),
            qPrintable(shortLift.spectralUnavailable));

        const QJsonObject j = toJson(r);
        const QJsonObject lift6 = j["subjects"][0]["scenarios"][0]["lifts"][5].toObject();
        QVERIFY(lift6["mdf_hz"].isNull() && lift6["mnf_hz"].isNull());
        QCOMPARE(lift6["spectral_problem"].toString(), shortLift.spectralUnavailable);
        const QJsonObject f = j["subjects"][0]["scenarios"][0]["fatigue"].toObject();
        QCOMPARE(f["lifts"].toInt(), 4);
        QCOMPARE(f["mdf"]["per_lift"]["slope"].toDouble(), fit->slope);
        QCOMPARE(f["mdf"]["per_lift"]["ci_low"].toDouble(), *fit->ciLow);
        QVERIFY(f["slope_unavailable"].isNull());
        QCOMPARE(j["spectral"]["window_s"].toDouble(), 0.25);
        QVERIFY(j["methods"].toString().contains(QStringLiteral("Welch")));
    }

    void testALiftOutsideTheEmgHasNoIndicesAndSaysWhy()
    {
        ScenarioRunInput run = fallingRun({300.0, 270.0});
        run.lifts.push_back({9, {30.0, 33.0}, true, {}});
        const TrialResult r = buildOne(run);
        const LiftResult &outside = r.subjects[0].scenarios[0].lifts.back();
        QVERIFY(!outside.mdfHz);
        QVERIFY2(outside.spectralUnavailable.contains(QStringLiteral("outside the EMG recording")),
                 qPrintable(outside.spectralUnavailable));
        // Two lifts: a slope, no CI, no quarters; the trend says so.
        const auto &t = *r.subjects[0].scenarios[0].fatigue;
        QVERIFY(t.mdf.perLift && !t.mdf.perLift->ciLow);
        QCOMPARE(QString::fromStdString(t.ciAbsence()),
                 QStringLiteral("2 lifts with spectral indices; a confidence interval needs 3"));
    }

    // Loaded MDF slopes (Hz/lift) assisted {-0.5, -0.3, -0.1}, unassisted {-1.0, -0.6, -0.5}:
    // differences {0.5, 0.3, 0.4}, mean 0.4, SD 0.1, t = 0.4 / (0.1 / sqrt 3) = 4 sqrt 3, df 2,
    // and with df = 2 the two-sided p is 1 - t / sqrt(t^2 + 2) = 1 - sqrt(48 / 50).
    void testGroupPairedTestOnKnownSlopes()
    {
        std::vector<SubjectResult> subjects{slopeSubject(QStringLiteral("A"), -0.5, -1.0),
                                            slopeSubject(QStringLiteral("B"), -0.3, -0.6),
                                            slopeSubject(QStringLiteral("C"), -0.1, -0.5),
                                            slopeSubject(QStringLiteral("D"), -0.2, std::nullopt)};
        const auto g = groupResultOf(subjects, NormalisationMethod::None, 0.95);
        QVERIFY(g && g->fatigueLoaded && g->fatigueUnloaded);
        const SlopeComparison &c = g->fatigueLoaded->mdf;
        QCOMPARE(int(c.subjects.size()), 3);
        QVERIFY(std::abs(c.assistedSummary->mean - (-0.3)) < 1e-12);
        QVERIFY(std::abs(*c.assistedSummary->sd - 0.2) < 1e-12);
        QVERIFY(std::abs(c.unassistedSummary->mean - (-0.7)) < 1e-12);
        QVERIFY(std::abs(*c.unassistedSummary->sd - std::sqrt(0.07)) < 1e-12);
        QVERIFY(c.test);
        QVERIFY(std::abs(c.test->meanDifference - 0.4) < 1e-12);
        QVERIFY(std::abs(c.test->sdDifference - 0.1) < 1e-12);
        QVERIFY(std::abs(c.test->t - 4.0 * std::sqrt(3.0)) < 1e-9);
        QCOMPARE(c.test->degreesOfFreedom, 2.0);
        QVERIFY2(std::abs(c.test->pTwoSided - (1.0 - std::sqrt(48.0 / 50.0))) < 1e-9,
                 qPrintable(QString::number(c.test->pTwoSided, 'g', 17)));
        QCOMPARE(c.missing, QStringList{QStringLiteral(
                                "D: loaded-unassisted: 1 lift with spectral indices; a slope needs 2")});
        // MNF slopes are twice the MDF's: the same t.
        QVERIFY(std::abs(g->fatigueLoaded->mnf.test->t - c.test->t) < 1e-9);

        // One subject: the means, no test, and why.
        const auto one = groupResultOf(std::span(subjects).first(1), NormalisationMethod::None, 0.95);
        QVERIFY(one->fatigueLoaded->mdf.assistedSummary && !one->fatigueLoaded->mdf.test);
        QCOMPARE(one->fatigueLoaded->mdf.testUnavailable,
                 QStringLiteral("1 subject with both slopes; a paired test needs 2"));
    }

    void testJsonRoundTripAndAnOlderFileStillReads()
    {
        const TrialResult r =
            TrialResultBuilder(QStringLiteral("p"), NormalisationMethod::None).build(syntheticSubjects());
        QVERIFY(r.group && r.group->fatigueLoaded && r.group->fatigueLoaded->mdf.test);
        const QJsonObject j = toJson(r);
        QVERIFY(j["group"]["fatigue"]["loaded"]["mdf_per_lift"]["t_test"]["df"].toDouble() == 2.0);
        const QJsonObject reparsed = QJsonDocument::fromJson(QJsonDocument(j).toJson()).object();
        const TrialResult back = trialResultFromJson(reparsed);
        QCOMPARE(toJson(back), j);
        QCOMPARE(toCsv(back), toCsv(r));
        QCOMPARE(back.subjects[1].scenarios[2].lifts[1].mdfHz, r.subjects[1].scenarios[2].lifts[1].mdfHz);
        QCOMPARE(back.group->fatigueUnloaded->mnf.test->pTwoSided,
                 r.group->fatigueUnloaded->mnf.test->pTwoSided);

        const QJsonObject old = withoutSpectral(j, r.pipeline);
        const TrialResult oldBack = trialResultFromJson(old);
        QVERIFY(!oldBack.spectral);
        QVERIFY(!oldBack.subjects[0].scenarios[0].fatigue);
        QVERIFY(!oldBack.subjects[0].scenarios[0].lifts[0].mdfHz);
        QVERIFY(!oldBack.group->fatigueLoaded);
        QCOMPARE(toJson(oldBack), old);
        QVERIFY(!toCsv(oldBack).contains("mdf"));
        // The group step on an older result's subjects: no trend, no comparison.
        QVERIFY(!groupResultOf(oldBack.subjects, NormalisationMethod::None, 0.95)->fatigueLoaded);

        // A malformed field is named.
        QJsonObject bad = reparsed;
        QJsonObject spectral = bad["spectral"].toObject();
        spectral["minimum_windows"] = QStringLiteral("two");
        bad["spectral"] = spectral;
        try {
            trialResultFromJson(bad);
            QFAIL("read a spectral setting that is not a number");
        } catch (const std::invalid_argument &e) {
            QCOMPARE(QString::fromUtf8(e.what()),
                     QStringLiteral("trial result: spectral.minimum_windows is not a number"));
        }
    }

    void testCsvCarriesTheIndicesAndSlopes()
    {
        const TrialResult r = buildOne(fallingRun({300.0, 270.0, 240.0, 210.0, 180.0}));
        const QString csv = QString::fromUtf8(toCsv(r));
        const ScenarioResult &sc = r.subjects[0].scenarios[0];
        // level,subject,scenario,attempt,lift,measure,value,n,sd,ci_low,ci_high,t,df,p,included,note
        QVERIFY(csv.contains(QStringLiteral("lift,S01,loaded-unassisted,1,1,mdf_hz,%1,,,,,,,,1,\n")
                                 .arg(QString::number(*sc.lifts[0].mdfHz, 'g', 17))));
        const auto &fit = *sc.fatigue->mdf.perLift;
        QVERIFY(csv.contains(
            QStringLiteral("scenario,S01,loaded-unassisted,1,,fatigue.mdf_hz_per_lift,%1,5,,%2,%3,")
                .arg(QString::number(fit.slope, 'g', 17), QString::number(*fit.ciLow, 'g', 17),
                     QString::number(*fit.ciHigh, 'g', 17))));
        QVERIFY(csv.contains(QStringLiteral(
            "lift,S01,loaded-unassisted,1,6,mdf_hz,,,,,,,,,1,\"lift 6: 0.3 s, shorter than two")));
    }

    // The pooled group is the trial's own group step: the same comparison over every site's subjects.
    void testPooledGroupCarriesTheComparison()
    {
        std::vector<SubjectInput> all = syntheticSubjects();
        const TrialResult a =
            TrialResultBuilder(QStringLiteral("p"), NormalisationMethod::None).build(std::span(all).first(2));
        const TrialResult b =
            TrialResultBuilder(QStringLiteral("p"), NormalisationMethod::None).build(std::span(all).last(1));
        const TrialResult whole =
            TrialResultBuilder(QStringLiteral("p"), NormalisationMethod::None).build(all);
        const std::vector<PooledSource> sources{{QStringLiteral("A"), 1, {}, a},
                                                {QStringLiteral("B"), 2, {}, b}};
        const PooledTrialResult pooled = poolTrialResults(sources);
        QVERIFY(pooled.pooled.spectral);
        const auto &p = pooled.pooled.group->fatigueLoaded->mdf;
        const auto &w = whole.group->fatigueLoaded->mdf;
        QCOMPARE(int(p.subjects.size()), 3);
        QCOMPARE(p.subjects[2], QStringLiteral("B/S03"));
        QCOMPARE(p.test->t, w.test->t);
        QCOMPARE(p.assistedSummary->mean, w.assistedSummary->mean);
        QVERIFY(!pooled.sites[1].group->fatigueLoaded->mdf.test); // one subject at site B

        TrialResult other = b;
        other.spectral->windowS = 0.5;
        const std::vector<PooledSource> mixed{{QStringLiteral("A"), 1, {}, a},
                                              {QStringLiteral("B"), 2, {}, other}};
        QVERIFY_THROWS_EXCEPTION(std::invalid_argument, poolTrialResults(mixed));
    }
};

QTEST_GUILESS_MAIN(TestTrialResultFatigue)
#include "tst_trialresultfatigue.moc"
