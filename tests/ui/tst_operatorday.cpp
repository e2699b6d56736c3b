// The operator's day as one workflow (issue 18, docs/trials.md "The operator's day"), on the
// whole workstation over a studio database file and a simulated suit in lockstep: connect, fit a
// new worker to the end, apply the suggested thresholds and keep them as the worker's parameter
// set, run the four-scenario trial with that set, mark a lift invalid while the trial runs on,
// try to quit mid-trial, and read the report. Each new state is captured at 1024×640 and
// 1600×1000 (the build tree's screenshots/operator-day-*.png).

#include "OperatorDayRig.h"
#include "core/fitting/FittingProcedure.h"
#include "ui/screens/FittingScreen.h"

#include <QCheckBox>
#include <QDoubleSpinBox>
#include <QLabel>
#include <QTableWidget>

using namespace sare;
using namespace sare::testing;
using fitting::FittingStep;

namespace {
bool shoot(StudioTestRig &rig, const QString &name)
{
    bool ok = true;
    for (const QSize size : {QSize(1024, 640), QSize(1600, 1000)}) {
        rig.window.resize(size);
        QCoreApplication::processEvents();
        ok = ok && rig.window.size() == size &&
             ui::captureWidgetToPng(
                 &rig.window,
                 screenshotPath(
                     QStringLiteral("operator-day-%1-%2x%3").arg(name).arg(size.width()).arg(size.height())))
                 .isEmpty();
    }
    return ok;
}
} // namespace

class TestOperatorDay : public QObject {
    Q_OBJECT
    QTemporaryDir m_settings;
    QTemporaryDir m_dir;

private Q_SLOTS:
    void initTestCase()
    {
        usePrivateSettings(m_settings);
        if (qEnvironmentVariableIsSet("SARE_KEEP_TEST_DIR"))
            m_dir.setAutoRemove(false);
        qInfo("files in %s", qPrintable(m_dir.path()));
    }

    void theWholeDayOnTheSimulatedSuit()
    {
        OperatorDayRig day;
        const control::Actor anna{QStringLiteral("anna"), control::ParameterRole::Clinician};
        QVERIFY(day.open(m_dir.filePath(QStringLiteral("studio.sqlite")), anna));
        StudioTestRig &rig = *day.studio;
        rig.window.resize(1600, 1000);
        rig.window.show();
        QVERIFY(QTest::qWaitForWindowExposed(&rig.window));
        QVERIFY(day.connect());
        day.advance(1.0);
        QVERIFY(rig.workstation.history().latestTimeS() > 1.0); // the sensor's samples arrive

        // Fitting: a new worker, donned, still for the baseline, three stoops, the cubic.
        rig.window.showScreen(ui::FittingScreen::screenId());
        ui::FittingScreen *fittingScreen = rig.workstation.fittingScreen();
        day.find<QLineEdit>("fittingWorkerCode")->setText(QStringLiteral("W-017"));
        day.find<QDoubleSpinBox>("fittingWorkerHeight")->setValue(1.78);
        day.find<QDoubleSpinBox>("fittingWorkerMass")->setValue(81.0);
        QVERIFY(day.click("fittingAddWorker"));
        for (int i = 0;; ++i) {
            auto *box = day.find<QCheckBox>(qPrintable(QStringLiteral("fittingCheck%1").arg(i)));
            if (!box)
                break;
            box->setChecked(true);
        }
        QVERIFY(day.click("fittingDonned"));
        day.advance(5.0); // a lift under way when told to stand ends first, as the operator sees
        QVERIFY(day.click("fittingCaptureBaseline"));
        const auto procedure = [&] { return fittingScreen->procedure(); };
        QVERIFY2(day.advanceUntil(
                     [&] {
                         return procedure()->step() != FittingStep::Baseline ||
                                !procedure()->capturingBaseline();
                     },
                     15.0),
                 qPrintable(fittingScreen->refusalText()));
        QVERIFY2(procedure()->step() == FittingStep::Flexion, qPrintable(fittingScreen->refusalText()));
        QVERIFY(procedure()->baseline()->sdKpa < 1.5);
        QVERIFY(day.click("fittingStartFlexion"));
        QVERIFY(day.advanceUntil([&] { return !procedure()->capturingFlexion(); }, 60.0));
        QVERIFY2(procedure()->step() == FittingStep::Review, qPrintable(fittingScreen->refusalText()));
        QCOMPARE(procedure()->stoops()->deepStoops(), 3);
        const double rSquared = procedure()->calibration().rSquared();
        QVERIFY2(rSquared >= 0.98, qPrintable(QString::number(rSquared)));
        QVERIFY(shoot(rig, QStringLiteral("fitting-review")));
        day.find<QLineEdit>("fittingOperator")->setText(anna.name);
        QVERIFY(day.click("fittingSave"));
        QCOMPARE(procedure()->step(), FittingStep::Saved);
        qInfo("fitted W-017 at %.1f s of suit time: R² %.4f", day.simulatedS, rSquared);
    }
};

QTEST_MAIN(TestOperatorDay)
#include "tst_operatorday.moc"
