// HeadlessFitting (app/cli, `sare fit`'s captures) on a lockstep simulated suit: what it refuses
// and stops for, with the procedure's own words where the procedure refused: a worker moving
// during the baseline, too few full stoops in the time given, an armed controller, a stop asked
// for mid-capture; and a fitting that completes, its pressures paired by FittingRun.

#include "app/cli/HeadlessFitting.h"
#include "app/session/ComposedSuitSession.h"
#include "core/control/ControllerParameters.h"
#include "devices/LiveSignals.h"
#include "devices/runtime/SuitSession.h"

#include <QTest>
#include <memory>

using sare::fitting::FittingStep;

namespace {

// One lockstep simulated suit, its procedure at the Baseline step and the driver.
struct Rig {
    explicit Rig(sare::cli::HeadlessFittingOptions options = {})
        : metadata(sare::control::ControllerParameters::loadBuiltIn()),
          procedure(metadata, sare::control::ControllerParameters::fromSettings({}))
    {
        sare::composition::SimulatedWorker worker;
        worker.lockstep = true;
        worker.followsCues = true;
        composed = std::make_unique<sare::composition::ComposedSuitSession>(
            QStringLiteral("sim"), sare::control::ControllerSettings{}, &live, worker);
        sare::storage::WorkerRecord w;
        w.id = 1;
        w.code = QStringLiteral("W-001");
        w.heightM = 1.75;
        w.massKg = 75.0;
        if (!procedure.chooseWorker(w))
            qFatal("worker refused: %s", qPrintable(procedure.lastRefusal()));
        for (int i = 0; i < procedure.checklist().size(); ++i)
            procedure.checklist().setTicked(i, true);
        procedure.confirmDonning();
        fitting =
            std::make_unique<sare::cli::HeadlessFitting>(*composed, live, procedure, std::move(options));
    }

    sare::control::ControllerParameters metadata;
    sare::fitting::FittingProcedure procedure;
    sare::devices::LiveSignals live;
    std::unique_ptr<sare::composition::ComposedSuitSession> composed;
    std::unique_ptr<sare::cli::HeadlessFitting> fitting; // goes first: it disconnects the session
};

} // namespace

class TestHeadlessFitting : public QObject {
    Q_OBJECT
private Q_SLOTS:
    void fitsTheSimulatedWorker()
    {
        Rig rig;
        QString why;
        QVERIFY2(rig.fitting->connect(&why), qPrintable(why));
        QVERIFY2(rig.fitting->capture(&why), qPrintable(why));
        QCOMPARE(rig.procedure.step(), FittingStep::Review);
        QVERIFY(rig.procedure.calibration().rSquared() >= 0.98);
        QCOMPARE(rig.procedure.stoops()->deepStoops(), 3);
        // The 5 s baseline, then three stoops 4.5 s apart (the third ends as the worker is nearly up),
        // on the simulated clock.
        const double sessionS = rig.fitting->sessionS();
        QVERIFY2(sessionS > 5.0 + 2 * 4.5 && sessionS < 30.0, qPrintable(QString::number(sessionS)));
    }

    void refusesTheBaselineWhenTheWorkerMoves()
    {
        Rig rig;
        QString why;
        QVERIFY2(rig.fitting->connect(&why), qPrintable(why));
        rig.composed->cueSimulatedLift(); // stoops 0.3 s from now, inside the baseline
        QVERIFY(!rig.fitting->capture(&why));
        QVERIFY2(why.contains(QLatin1String("not still")), qPrintable(why));
        QCOMPARE(why, rig.procedure.lastRefusal());
        QCOMPARE(rig.procedure.step(), FittingStep::Baseline);
    }

    void refusesTooFewFullStoopsInTheTimeGiven()
    {
        sare::cli::HeadlessFittingOptions options;
        options.flexionTimeoutS = 5.0; // the first stoop fits in, the second does not end
        Rig rig(options);
        QString why;
        QVERIFY2(rig.fitting->connect(&why), qPrintable(why));
        QVERIFY(!rig.fitting->capture(&why));
        QVERIFY2(why.contains(QLatin1String("1 full stoops of the 3 needed")), qPrintable(why));
        QVERIFY(!rig.procedure.capturingFlexion());
        QVERIFY(!rig.procedure.suggestion());
    }

    void refusesWhileTheControllerIsArmed()
    {
        Rig rig;
        QString why;
        QVERIFY2(rig.fitting->connect(&why), qPrintable(why));
        rig.composed->session().arm();
        for (int i = 0; i < 10; ++i) {
            rig.composed->advance(0.02);
            rig.composed->session().pollEvents();
        }
        QVERIFY(sare::control::isAssistActive(rig.composed->session().status().controllerState));
        QVERIFY(!rig.fitting->capture(&why));
        QVERIFY2(why.contains(QLatin1String("armed")), qPrintable(why));
        QVERIFY(!rig.procedure.capturingBaseline());
    }

    void stopsWhenAskedAndDropsTheCapture()
    {
        int polls = 0;
        sare::cli::HeadlessFittingOptions options;
        options.stopRequested = [&polls] {
            // Some 80 polls in: connected, and well inside the baseline's 250 steps of 20 ms.
            return ++polls > 80 ? QStringLiteral("EMERGENCY STOP (Esc)") : QString();
        };
        Rig rig(options);
        QString why;
        QVERIFY2(rig.fitting->connect(&why), qPrintable(why));
        QVERIFY(!rig.fitting->capture(&why));
        QCOMPARE(why, QStringLiteral("EMERGENCY STOP (Esc)"));
        QCOMPARE(rig.procedure.step(), FittingStep::Baseline);
        QVERIFY(!rig.procedure.capturingBaseline());
        QVERIFY(!rig.procedure.baseline());
    }
};

QTEST_GUILESS_MAIN(TestHeadlessFitting)
#include "tst_headlessfitting.moc"
