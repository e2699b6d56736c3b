// FittingRun (devices/runtime): live pressure into a fitting procedure. Only samples after the
// capture's start are taken, a batch stops where the capture ends, each stoop pressure is paired
// with the SKS model's strain at the captured baseline, and the worker is told to stand still
// once and cued to stoop only while the stoops are captured.

#include "devices/runtime/FittingRun.h"

#include "core/control/ControllerParameters.h"

#include <QTest>
#include <cmath>
#include <vector>

using sare::devices::LiveSample;
using sare::fitting::FittingStep;

namespace {

constexpr double kRateHz = 500.0;

// Upright at 300 kPa with a little noise that is the same every run.
std::vector<LiveSample> upright(double fromS, double seconds)
{
    std::vector<LiveSample> out;
    for (int i = 1; i <= int(std::lround(seconds * kRateHz)); ++i)
        out.push_back({fromS + i / kRateHz, 300.0 + 0.5 * std::sin(i * 1.7)});
    return out;
}

// One stoop down to 300 - depthKpa and back, 3 s long, then 1 s upright.
std::vector<LiveSample> stoop(double fromS, double depthKpa)
{
    std::vector<LiveSample> out;
    for (int i = 1; i <= int(4.0 * kRateHz); ++i) {
        const double u = i / kRateHz;
        const double fall = u < 3.0 ? std::sin(M_PI * u / 3.0) : 0.0;
        out.push_back({fromS + u, 300.0 - depthKpa * fall});
    }
    return out;
}

struct Rig {
    Rig()
        : metadata(sare::control::ControllerParameters::loadBuiltIn()),
          procedure(metadata, metadata.defaults()),
          run(procedure, {[this](bool on) { followCues.push_back(on); }, [this] { ++stoopCues; }})
    {
        sare::storage::WorkerRecord w;
        w.id = 1;
        w.code = QStringLiteral("W-001");
        w.heightM = 1.75;
        w.massKg = 75.0;
        procedure.chooseWorker(w);
        for (int i = 0; i < procedure.checklist().size(); ++i)
            procedure.checklist().setTicked(i, true);
        procedure.confirmDonning();
    }
    sare::control::ControllerParameters metadata;
    sare::fitting::FittingProcedure procedure;
    std::vector<bool> followCues;
    int stoopCues = 0;
    sare::runtime::FittingRun run;
};

} // namespace

class TestFittingRun : public QObject {
    Q_OBJECT
private Q_SLOTS:
    void takesOnlySamplesAfterTheStartAndStopsAtTheCapturesEnd()
    {
        Rig rig;
        QVERIFY(rig.run.startBaseline(10.0));
        QCOMPARE(rig.run.feed(upright(8.0, 2.0)), std::size_t(0)); // all at or before 10 s
        QVERIFY(rig.procedure.capturingBaseline());
        const std::vector<LiveSample> later = upright(10.0, 8.0);
        const std::size_t taken = rig.run.feed(later);
        QVERIFY(rig.procedure.baseline());
        QCOMPARE(rig.procedure.step(), FittingStep::Flexion);
        QVERIFY2(taken < later.size() && taken >= std::size_t(5.0 * kRateHz),
                 qPrintable(QString::number(taken)));
        QCOMPARE(rig.run.consumedUntilS(), later[taken - 1].timeS);
        QCOMPARE(rig.run.feed(upright(18.0, 1.0)), std::size_t(0)); // no capture under way
        QCOMPARE(rig.followCues, std::vector<bool>{true});
        QCOMPARE(rig.stoopCues, 0);
    }

    void pairsEachStoopPressureWithTheModelsStrainAndCuesTheStoops()
    {
        Rig rig;
        QVERIFY(rig.run.startBaseline(0.0));
        rig.run.feed(upright(0.0, 6.0));
        QVERIFY(rig.procedure.baseline());
        QVERIFY(rig.run.startFlexion(6.0));
        QVERIFY(rig.run.reference());
        QCOMPARE(rig.run.reference()->baselineKpa(), rig.procedure.baseline()->meanKpa);
        double t = 6.0;
        std::vector<sare::fitting::FittingSample> pairs;
        for (int i = 0; i < 3 && rig.procedure.capturingFlexion(); ++i, t += 4.0)
            rig.run.feed(stoop(t, 90.0), &pairs);
        QCOMPARE(rig.stoopCues, 3);
        QCOMPARE(rig.procedure.stoops()->deepStoops(), 3);
        QVERIFY(!pairs.empty());
        for (const sare::fitting::FittingSample &s : pairs)
            QCOMPARE(s.strainPct, rig.run.reference()->strainPct(s.pressureKpa));
        QCOMPARE(rig.followCues, std::vector<bool>{true}); // told once, at the baseline
        QCOMPARE(rig.procedure.step(), FittingStep::Review);
        rig.run.feed(stoop(t, 90.0));
        QCOMPARE(rig.stoopCues, 3); // nothing is captured now: no more cues
    }

    void reportsTheProceduresRefusalToStart()
    {
        Rig rig;
        QVERIFY(!rig.run.startFlexion(0.0)); // the baseline comes first
        QVERIFY(!rig.procedure.lastRefusal().isEmpty());
        QVERIFY(!rig.run.capturing());
    }

    void drainsTheLiveRing()
    {
        Rig rig;
        sare::devices::LiveSignalBuffer ring(1u << 12);
        QVERIFY(rig.run.startBaseline(0.0));
        for (const LiveSample &s : upright(0.0, 2.0))
            ring.push(s.timeS, s.value);
        QCOMPARE(rig.run.drain(ring), std::size_t(2.0 * kRateHz));
        QCOMPARE(rig.run.drain(ring), std::size_t(0));
        QVERIFY(rig.procedure.capturingBaseline());
    }
};

QTEST_GUILESS_MAIN(TestFittingRun)
#include "tst_fittingrun.moc"
