// The simulated suit's EMG fatigue (issue 24): long loaded runs of one subject, recorded to
// EDF+, band-passed by the project's pipeline, cut at the simulator's lift marks, MDF per lift
// (SpectralFatigue), least-squares slope of MDF on lift number. Unassisted, MDF falls (95 % CI
// below 0); assisted it falls less, only because the subject's activation is lower: nothing in
// the EMG model knows the scenario.
#include "core/emg/FastEmgPipeline.h"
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

constexpr double kRunS = 600.0; // ten minutes: about 130 lifts at the model's 4.5 s period

struct Line {
    double slope = 0.0;
    double ciLow = 0.0; // 95 % confidence interval of the slope
    double ciHigh = 0.0;
};

// Two-sided 97.5 % quantile of Student's t (Cornish-Fisher expansion around the normal's
// 1.959964; better than 1e-3 for 10 or more degrees of freedom).
double tQuantile975(double dof)
{
    const double z = 1.959963984540054;
    const double z3 = z * z * z, z5 = z3 * z * z, z7 = z5 * z * z;
    return z + (z3 + z) / (4 * dof) + (5 * z5 + 16 * z3 + 3 * z) / (96 * dof * dof) +
           (3 * z7 + 19 * z5 + 17 * z3 - 15 * z) / (384 * dof * dof * dof);
}

Line fit(const std::vector<double> &x, const std::vector<double> &y)
{
    const double n = double(x.size());
    double mx = 0, my = 0;
    for (std::size_t i = 0; i < x.size(); ++i) {
        mx += x[i] / n;
        my += y[i] / n;
    }
    double sxx = 0, sxy = 0;
    for (std::size_t i = 0; i < x.size(); ++i) {
        sxx += (x[i] - mx) * (x[i] - mx);
        sxy += (x[i] - mx) * (y[i] - my);
    }
    Line l;
    l.slope = sxy / sxx;
    double ssr = 0;
    for (std::size_t i = 0; i < x.size(); ++i) {
        const double r = y[i] - my - l.slope * (x[i] - mx);
        ssr += r * r;
    }
    const double half = tQuantile975(n - 2) * std::sqrt(ssr / (n - 2) / sxx);
    l.ciLow = l.slope - half;
    l.ciHigh = l.slope + half;
    return l;
}

struct FatigueRun {
    std::vector<double> liftNumber, liftStartS, mdfHz;
    double meanActivation = 0.0;
    Line perLift;   // Hz per lift
    Line perMinute; // Hz per minute, against the lifts' start times
};

FatigueRun run(Scenario scenario, bool muscleFatigue = true)
{
    QTemporaryDir dir;
    if (!dir.isValid())
        qFatal("no temporary directory");
    ClosedLoopOptions o;
    o.scenario = scenario;
    o.durationS = kRunS;
    o.subjectSeed = 1;       // the default subject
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
        r.liftStartS.push_back(e.timeS / 60.0);
        r.mdfHz.push_back(outcome.indices->mdfHz);
    }
    if (r.mdfHz.size() < 20)
        qFatal("only %zu lifts", r.mdfHz.size());
    r.perLift = fit(r.liftNumber, r.mdfHz);
    r.perMinute = fit(r.liftStartS, r.mdfHz);
    return r;
}

QString describe(const char *name, const FatigueRun &r)
{
    return QStringLiteral("%1: %2 lifts, mean activation %3, MDF %4 -> %5 Hz, slope %6 Hz/lift [%7, %8], "
                          "%9 Hz/min [%10, %11]")
        .arg(QLatin1String(name))
        .arg(r.mdfHz.size())
        .arg(r.meanActivation, 0, 'f', 4)
        .arg(r.mdfHz.front(), 0, 'f', 1)
        .arg(r.mdfHz.back(), 0, 'f', 1)
        .arg(r.perLift.slope, 0, 'f', 4)
        .arg(r.perLift.ciLow, 0, 'f', 4)
        .arg(r.perLift.ciHigh, 0, 'f', 4)
        .arg(r.perMinute.slope, 0, 'f', 3)
        .arg(r.perMinute.ciLow, 0, 'f', 3)
        .arg(r.perMinute.ciHigh, 0, 'f', 3);
}

} // namespace

class TestSimulatedFatigue : public QObject {
    Q_OBJECT
private slots:
    void testUnassistedMdfFallsAndAssistedFallsLess()
    {
        const FatigueRun unassisted = run(Scenario::LoadedUnassisted);
        const FatigueRun assisted = run(Scenario::LoadedAssisted);
        qInfo("%s", qPrintable(describe("unassisted", unassisted)));
        qInfo("%s", qPrintable(describe("assisted", assisted)));

        QVERIFY2(unassisted.perLift.ciHigh < 0.0, qPrintable(describe("unassisted", unassisted)));
        QVERIFY2(unassisted.perMinute.ciHigh < 0.0, qPrintable(describe("unassisted", unassisted)));
        // The cause: the assist lowers the activation that drives the fatigue model.
        QVERIFY(assisted.meanActivation < unassisted.meanActivation);
        QVERIFY2(assisted.perLift.slope > unassisted.perLift.slope,
                 qPrintable(describe("assisted", assisted)));
    }

    void testFixedSpectrumShowsNoTrend()
    {
        // The control: the same unassisted run without the fatigue model has no MDF trend that
        // its 95 % CI would exclude from 0, so the fall above is the model's.
        const FatigueRun fixed = run(Scenario::LoadedUnassisted, false);
        qInfo("%s", qPrintable(describe("unassisted, fatigue off", fixed)));
        QVERIFY2(fixed.perLift.ciLow < 0.0 && fixed.perLift.ciHigh > 0.0,
                 qPrintable(describe("unassisted, fatigue off", fixed)));
    }
};

QTEST_GUILESS_MAIN(TestSimulatedFatigue)
#include "tst_simulatedfatigue.moc"
