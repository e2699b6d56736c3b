// The simulated suit's EMG fatigue (issue 24): long loaded runs of one subject, recorded to
// EDF+, band-passed by the project's pipeline, cut at the simulator's lift marks, MDF per lift
// (SpectralFatigue), least-squares slope of MDF on lift number with its 95 % CI.
//
// Each scenario runs twice with the same lifts and the same white noise under the EMG
// (pairedLifts, pairedEmgNoise), once with the fatigue model and once without: the per-lift
// difference MDF(fatigue) - MDF(fixed) is the model's effect with the estimator's scatter
// (about 6.5 Hz per lift, against a decline of a few Hz) largely cancelled. A single run's raw
// slope has an expected t of only about 1-2 (docs/architecture.md, "Muscle fatigue in the
// synthetic EMG"), so it is reported, not asserted. Unassisted, the paired slope is below 0
// (95 % CI); assisted it is less negative, only because the subject's activation is lower:
// nothing in the EMG model knows the scenario.

#include "core/emg/FastEmgPipeline.h"
#include "core/emg/SampleStatistics.h"
#include "core/emg/SpectralFatigue.h"
#include "core/storage/EdfReader.h"
#include "devices/sim/ClosedLoopRun.h"

#include <QTemporaryDir>
#include <QtTest>
#include <cmath>
#include <vector>

using namespace sare;
using namespace sare::sim;

namespace {

constexpr double kRunS = 300.0; // five minutes: about 67 lifts at the model's 4.5 s period

struct Line {
    double slope = 0.0;
    double ciLow = 0.0; // 95 % confidence interval of the slope
    double ciHigh = 0.0;
};

// Least-squares slope common to several runs, each with its own intercept (x and y per run),
// with its 95 % confidence interval (N - runs - 1 degrees of freedom).
Line fit(const std::vector<std::vector<double>> &xs, const std::vector<std::vector<double>> &ys)
{
    double sxx = 0, sxy = 0;
    std::size_t count = 0;
    std::vector<double> mx(xs.size()), my(xs.size());
    for (std::size_t j = 0; j < xs.size(); ++j) {
        const double n = double(xs[j].size());
        for (std::size_t i = 0; i < xs[j].size(); ++i) {
            mx[j] += xs[j][i] / n;
            my[j] += ys[j][i] / n;
        }
        for (std::size_t i = 0; i < xs[j].size(); ++i) {
            sxx += (xs[j][i] - mx[j]) * (xs[j][i] - mx[j]);
            sxy += (xs[j][i] - mx[j]) * (ys[j][i] - my[j]);
        }
        count += xs[j].size();
    }
    Line l;
    l.slope = sxy / sxx;
    double ssr = 0;
    for (std::size_t j = 0; j < xs.size(); ++j)
        for (std::size_t i = 0; i < xs[j].size(); ++i) {
            const double r = ys[j][i] - my[j] - l.slope * (xs[j][i] - mx[j]);
            ssr += r * r;
        }
    const double dof = double(count) - double(xs.size()) - 1.0;
    const double half = emg::studentTCritical(0.95, dof) * std::sqrt(ssr / dof / sxx);
    l.ciLow = l.slope - half;
    l.ciHigh = l.slope + half;
    return l;
}

struct FatigueRun {
    std::vector<double> liftNumber, liftStartMin, mdfHz;
    double meanActivation = 0.0;
};

FatigueRun run(Scenario scenario, std::uint64_t trial, bool muscleFatigue)
{
    QTemporaryDir dir;
    if (!dir.isValid())
        qFatal("no temporary directory");
    ClosedLoopOptions o;
    o.scenario = scenario;
    o.durationS = kRunS;
    o.subjectSeed = 1; // the default subject
    o.trial = trial;
    o.pairedLifts = true;    // the same lifts with and without the suit
    o.pairedEmgNoise = true; // and the same white noise under the EMG's spectrum
    o.muscleFatigue = muscleFatigue;
    o.outPath = dir.filePath(QStringLiteral("run.edf"));
    const ClosedLoopResult result = runClosedLoop(o);
    const storage::Recording recording = storage::EdfReader().read(o.outPath);
    const storage::Channel *emg = recording.findChannel(QStringLiteral("EMG 1"));
    if (!emg)
        qFatal("no EMG channel");
    emg::FastEmgPipeline pipeline(emg::EmgPipelineSettings{}, emg->sampleRateHz);
    const emg::EmgChannelResult processed = pipeline.process(emg->samples);
    emg::SpectralFatigue spectral(emg::SpectralFatigueSettings{}, emg->sampleRateHz);

    FatigueRun r;
    r.meanActivation = result.emg.meanActivation;
    for (const storage::Event &e : recording.events) {
        if (!e.text.startsWith(QLatin1String("sim lift ")))
            continue;
        const auto from = std::size_t(std::llround(e.timeS * emg->sampleRateHz));
        const auto to = std::min(processed.bandpassed.size(),
                                 std::size_t(std::llround((e.timeS + e.durationS) * emg->sampleRateHz)));
        if (to <= from)
            continue;
        const emg::SpectralOutcome outcome =
            spectral.analyse(std::span<const double>(processed.bandpassed.data() + from, to - from));
        if (!outcome.ok())
            qFatal("%s", outcome.problem->describe(e.text.toStdString()).c_str());
        r.liftNumber.push_back(double(r.liftNumber.size() + 1));
        r.liftStartMin.push_back(e.timeS / 60.0);
        r.mdfHz.push_back(outcome.indices->mdfHz);
    }
    if (r.mdfHz.size() < 20)
        qFatal("only %zu lifts", r.mdfHz.size());
    return r;
}

// One scenario with and without the fatigue model: the same lifts, the same noise.
struct PairedRuns {
    FatigueRun fatigued, fixed;
    Line raw;          // MDF of the fatigued run, Hz per lift
    Line rawPerMinute; // the same against the lifts' start times, Hz per minute
    Line paired;       // MDF(fatigued) - MDF(fixed), Hz per lift
    Line pairedPerMinute;
    Line fixedRaw; // the fixed-spectrum run alone
};

PairedRuns pairedRuns(Scenario scenario, std::uint64_t trial = 0)
{
    PairedRuns p;
    p.fatigued = run(scenario, trial, true);
    p.fixed = run(scenario, trial, false);
    if (p.fatigued.liftStartMin != p.fixed.liftStartMin)
        qFatal("the fatigue model changed the lifts");
    std::vector<double> difference;
    for (std::size_t i = 0; i < p.fatigued.mdfHz.size(); ++i)
        difference.push_back(p.fatigued.mdfHz[i] - p.fixed.mdfHz[i]);
    p.raw = fit({p.fatigued.liftNumber}, {p.fatigued.mdfHz});
    p.rawPerMinute = fit({p.fatigued.liftStartMin}, {p.fatigued.mdfHz});
    p.paired = fit({p.fatigued.liftNumber}, {difference});
    p.pairedPerMinute = fit({p.fatigued.liftStartMin}, {difference});
    p.fixedRaw = fit({p.fixed.liftNumber}, {p.fixed.mdfHz});
    return p;
}

QString describe(const Line &perLift, const Line &perMinute)
{
    return QStringLiteral("%1 Hz/lift [%2, %3], %4 Hz/min [%5, %6]")
        .arg(perLift.slope, 0, 'f', 4)
        .arg(perLift.ciLow, 0, 'f', 4)
        .arg(perLift.ciHigh, 0, 'f', 4)
        .arg(perMinute.slope, 0, 'f', 3)
        .arg(perMinute.ciLow, 0, 'f', 3)
        .arg(perMinute.ciHigh, 0, 'f', 3);
}

QString describe(const char *name, const PairedRuns &p)
{
    return QStringLiteral(
               "%1: %2 lifts, mean activation %3, MDF of lift 1 %4 Hz; raw slope %5; paired slope %6; "
               "fixed spectrum alone %7 Hz/lift [%8, %9]")
        .arg(QLatin1String(name))
        .arg(p.fatigued.mdfHz.size())
        .arg(p.fatigued.meanActivation, 0, 'f', 4)
        .arg(p.fatigued.mdfHz.front(), 0, 'f', 1)
        .arg(describe(p.raw, p.rawPerMinute))
        .arg(describe(p.paired, p.pairedPerMinute))
        .arg(p.fixedRaw.slope, 0, 'f', 4)
        .arg(p.fixedRaw.ciLow, 0, 'f', 4)
        .arg(p.fixedRaw.ciHigh, 0, 'f', 4);
}

} // namespace

class TestSimulatedFatigue : public QObject {
    Q_OBJECT
private slots:
    void testUnassistedMdfFallsAndAssistedFallsLess()
    {
        const PairedRuns unassisted = pairedRuns(Scenario::LoadedUnassisted);
        const PairedRuns assisted = pairedRuns(Scenario::LoadedAssisted);
        qInfo("%s", qPrintable(describe("unassisted", unassisted)));
        qInfo("%s", qPrintable(describe("assisted", assisted)));

        QVERIFY2(unassisted.paired.ciHigh < 0.0, qPrintable(describe("unassisted", unassisted)));
        QVERIFY2(unassisted.pairedPerMinute.ciHigh < 0.0, qPrintable(describe("unassisted", unassisted)));
        // The cause: the assist lowers the activation that drives the fatigue model.
        QVERIFY(assisted.fatigued.meanActivation < unassisted.fatigued.meanActivation);
        QVERIFY2(assisted.paired.slope > unassisted.paired.slope, qPrintable(describe("assisted", assisted)));
        QVERIFY2(assisted.paired.slope < 0.0, qPrintable(describe("assisted", assisted)));
    }
};

QTEST_GUILESS_MAIN(TestSimulatedFatigue)
#include "tst_simulatedfatigue.moc"
