// The fitting screen end to end on the simulated subject: the program's own
// session factory (the simulated worker stands still, then stoops), the live
// history the studio drains, an in-memory worker registry.

#include "app/studio/StudioSessionFactory.h"
#include "devices/LiveSignals.h"
#include "devices/runtime/SuitSession.h"
#include "ui/LiveHistory.h"
#include "ui/SuitConnection.h"
#include "ui/WindowCapture.h"
#include "ui/fitting/CalibrationPlot.h"
#include "ui/screens/FittingScreen.h"

#include <QCheckBox>
#include <QComboBox>
#include <QCoreApplication>
#include <QDir>
#include <QDoubleSpinBox>
#include <QLabel>
#include <QLineEdit>
#include <QProgressBar>
#include <QPushButton>
#include <QSignalSpy>
#include <QStandardPaths>
#include <QTableWidget>
#include <QTest>

using namespace sare;
using fitting::FittingStep;

namespace {

// Keeps records in memory, refusing a code already taken like the database does.
class MemoryRegistry : public storage::WorkerRegistry {
public:
    QList<storage::WorkerRecord> workers() const override { return m_workers; }
    std::optional<qint64> addWorker(const storage::WorkerRecord &worker, QString *error) override
    {
        for (const auto &w : m_workers)
            if (w.code == worker.code) {
                *error = QStringLiteral("the code %1 is already taken").arg(worker.code);
                return std::nullopt;
            }
        storage::WorkerRecord stored = worker;
        stored.id = m_workers.size() + 1;
        m_workers << stored;
        return stored.id;
    }
    std::optional<qint64> saveFitting(const storage::FittingRecord &fitting, QString *) override
    {
        storage::FittingRecord stored = fitting;
        stored.id = m_fittings.size() + 1;
        m_fittings << stored;
        return stored.id;
    }
    std::optional<storage::FittingRecord> latestFitting(qint64 workerId) const override
    {
        for (auto it = m_fittings.rbegin(); it != m_fittings.rend(); ++it)
            if (it->workerId == workerId)
                return *it;
        return std::nullopt;
    }
    QList<storage::FittingRecord> m_fittings;

private:
    QList<storage::WorkerRecord> m_workers;
};

// One connected simulated suit, its drained history and the screen.
struct Rig {
    studio::StudioSessionFactory factory;
    devices::LiveSignals live;
    ui::LiveHistory history{live};
    ui::SuitConnection connection{factory, live};
    MemoryRegistry registry;
    std::unique_ptr<ui::FittingScreen> screen;

    explicit Rig(double firstLiftS)
    {
        factory.setSimulatedFirstLiftS(firstLiftS);
        screen = std::make_unique<ui::FittingScreen>(history, connection, &registry);
        screen->resize(1024, 640);
        screen->show();
    }
    bool connect()
    {
        QString error;
        if (!connection.connectTo(QStringLiteral("sim"), &error)) {
            qWarning("%s", qPrintable(error));
            return false;
        }
        history.start();
        return true;
    }
    template <typename T> T *find(const char *name) const
    {
        return screen->findChild<T *>(QLatin1String(name));
    }
    void click(const char *name) const
    {
        auto *button = find<QPushButton>(name);
        QVERIFY2(button, name);
        QVERIFY2(button->isEnabled(), name);
        QTest::mouseClick(button, Qt::LeftButton);
    }
    FittingStep step() const
    {
        return screen->procedure() ? screen->procedure()->step() : FittingStep::ChooseWorker;
    }
    void addWorkerAndDon(const QString &code)
    {
        find<QLineEdit>("fittingWorkerCode")->setText(code);
        find<QDoubleSpinBox>("fittingWorkerHeight")->setValue(1.81);
        find<QDoubleSpinBox>("fittingWorkerMass")->setValue(79.5);
        click("fittingAddWorker");
        QCOMPARE(step(), FittingStep::Donning);
        for (int i = 0;; ++i) {
            auto *box = find<QCheckBox>(qPrintable(QStringLiteral("fittingCheck%1").arg(i)));
            if (!box)
                break;
            QVERIFY(!find<QPushButton>("fittingDonned")->isEnabled());
            box->setChecked(true);
        }
        click("fittingDonned");
        QCOMPARE(step(), FittingStep::Baseline);
    }
};

QString shot(const QString &name)
{
    QDir().mkpath(QCoreApplication::applicationDirPath() + QStringLiteral("/screenshots"));
    return QCoreApplication::applicationDirPath() + QStringLiteral("/screenshots/%1.png").arg(name);
}

} // namespace

class TestFittingScreen : public QObject {
    Q_OBJECT
private Q_SLOTS:
    void initTestCase() { QStandardPaths::setTestModeEnabled(true); }

    void workerFormExplainsBadInput()
    {
        Rig rig(30.0);
        rig.find<QLineEdit>("fittingWorkerCode")->setText(QStringLiteral("Alice"));
        QVERIFY(!rig.find<QPushButton>("fittingAddWorker")->isEnabled());
        QVERIFY(rig.find<QLabel>("fittingWorkerProblems")->text().contains(QStringLiteral("digit")));
        rig.find<QLineEdit>("fittingWorkerCode")->setText(QStringLiteral("W-1"));
        rig.find<QDoubleSpinBox>("fittingWorkerHeight")->setValue(2.6);
        QVERIFY(rig.find<QLabel>("fittingWorkerProblems")->text().contains(QStringLiteral("2.60 m")));
        rig.find<QDoubleSpinBox>("fittingWorkerHeight")->setValue(1.7);
        QVERIFY(rig.find<QPushButton>("fittingAddWorker")->isEnabled());
        QVERIFY(captureWidgetToPngOk(rig, QStringLiteral("fitting-worker-1024x640")));
        // No suit connected: the baseline capture is refused in words.
        rig.click("fittingAddWorker");
        for (QCheckBox *box : rig.screen->findChildren<QCheckBox *>())
            box->setChecked(true);
        rig.click("fittingDonned");
        rig.click("fittingCaptureBaseline");
        QVERIFY(!rig.screen->procedure()->capturingBaseline());
        QVERIFY2(rig.screen->refusalText().contains(QStringLiteral("No suit is connected")),
                 qPrintable(rig.screen->refusalText()));
    }

    // The worker of the GUI's default simulated suit lifts every 4.5 s from 1 s after connecting;
    // told to stand from the baseline step on and to stoop while the stoops are captured, as an
    // operator tells a worker, it lets the fitting complete (issue 18's first step).
    void theDefaultSimulatedWorkerStandsAndStoopsWhenTold()
    {
        Rig rig(-1.0); // the simulation's default: lifting from 1 s
        QVERIFY(rig.connect());
        QTest::qWait(1500); // well into its own lifts
        rig.addWorkerAndDon(QStringLiteral("W-102"));
        QTest::qWait(3000); // a lift under way completes, then it stands
        rig.click("fittingCaptureBaseline");
        QTRY_VERIFY_WITH_TIMEOUT(rig.step() == FittingStep::Flexion, 10000);
        QVERIFY(rig.screen->procedure()->baseline()->sdKpa < 1.5);
        rig.click("fittingStartFlexion");
        QTRY_VERIFY_WITH_TIMEOUT(
            rig.step() != FittingStep::Flexion || !rig.screen->procedure()->capturingFlexion(), 25000);
        QVERIFY2(rig.step() == FittingStep::Review, qPrintable(rig.screen->refusalText()));
        QVERIFY(rig.screen->procedure()->stoops()->deepStoops() >= 3);
        QVERIFY2(rig.screen->procedure()->calibration().rSquared() >= 0.98,
                 qPrintable(QString::number(rig.screen->procedure()->calibration().rSquared())));
    }

    void fitsTheSimulatedWorkerEndToEnd()
    {
        Rig rig(7.0); // upright for 7 s, then a stoop lift every 4.5 s
        QVERIFY(rig.connect());
        rig.addWorkerAndDon(QStringLiteral("W-101"));
        rig.click("fittingCaptureBaseline");
        QVERIFY(rig.screen->procedure()->capturingBaseline());
        QTRY_VERIFY_WITH_TIMEOUT(rig.find<QProgressBar>("fittingBaselineProgress")->value() >= 40, 8000);
        QVERIFY(rig.find<QLabel>("fittingBaselineCountdown")->text().contains(QStringLiteral("s left")));
        QVERIFY(captureWidgetToPngOk(rig, QStringLiteral("fitting-baseline-1024x640")));
        QTRY_VERIFY_WITH_TIMEOUT(rig.step() == FittingStep::Flexion, 8000);
        const auto &baseline = *rig.screen->procedure()->baseline();
        QVERIFY2(std::abs(baseline.meanKpa - 300.0) < 3.0, qPrintable(QString::number(baseline.meanKpa)));
        QVERIFY(baseline.sdKpa < 1.5);

        rig.click("fittingStartFlexion");
        QTRY_VERIFY_WITH_TIMEOUT(rig.screen->procedure()->stoops()->deepStoops() >= 1, 15000);
        QVERIFY(rig.find<QLabel>("fittingStoopCount")->text().contains(QStringLiteral("1 of 3")));
        QVERIFY(rig.screen->plot()->sampleCount() > 500);
        rig.screen->resize(1920, 1080);
        QVERIFY(captureWidgetToPngOk(rig, QStringLiteral("fitting-stoops-1920x1080")));
        QTRY_VERIFY_WITH_TIMEOUT(
            rig.step() != FittingStep::Flexion || !rig.screen->procedure()->capturingFlexion(), 20000);
        QVERIFY2(rig.step() == FittingStep::Review, qPrintable(rig.screen->refusalText()));
        const model::SksCalibration &cal = rig.screen->procedure()->calibration();
        QVERIFY2(cal.rSquared() > 0.99, qPrintable(QString::number(cal.rSquared())));
        QVERIFY(rig.screen->plot()->curvePointCount() > 100);
        qInfo("baseline %.2f kPa SD %.2f, R² %.6f over %d samples, %.1f .. %.1f kPa", baseline.meanKpa,
              baseline.sdKpa, cal.rSquared(), cal.sampleCount(), cal.minPressureKpa(), cal.maxPressureKpa());
        QVERIFY(rig.screen->plot()->rSquaredText().contains(QString::number(cal.rSquared(), 'f', 4)));
        QVERIFY(rig.find<QLabel>("fittingSummary")->text().contains(QString::number(cal.rSquared(), 'f', 4)));
        QVERIFY(rig.screen->refusalText().isEmpty());

        auto *table = rig.find<QTableWidget>("fittingSuggestionTable");
        QVERIFY(table->rowCount() >= 3);
        QSignalSpy review(rig.screen.get(), &ui::FittingScreen::reviewThresholdsRequested);
        rig.click("fittingReviewThresholds");
        QCOMPARE(review.count(), 1);
        const auto suggested = review.at(0).at(0).value<QMap<QString, double>>();
        const double activation = suggested.value(QStringLiteral("activation_pressure_kpa"));
        QVERIFY2(activation < baseline.meanKpa - 10.0 && activation > 250.0,
                 qPrintable(QString::number(activation)));
        const auto parameters = control::ControllerParameters::loadBuiltIn();
        control::ParameterValues values =
            control::ControllerParameters::fromSettings(rig.connection.settings());
        for (auto it = suggested.begin(); it != suggested.end(); ++it)
            values[it.key()] = it.value();
        QVERIFY(parameters.validate(values, {baseline.meanKpa}).isEmpty());

        rig.screen->resize(1024, 640);
        QVERIFY(captureWidgetToPngOk(rig, QStringLiteral("fitting-review-1024x640")));
        rig.screen->resize(1920, 1080);
        QVERIFY(captureWidgetToPngOk(rig, QStringLiteral("fitting-review-1920x1080")));

        QSignalSpy saved(rig.screen.get(), &ui::FittingScreen::fittingSaved);
        rig.click("fittingSave");
        QCOMPARE(saved.count(), 1);
        QCOMPARE(rig.step(), FittingStep::Saved);
        const auto stored = rig.registry.latestFitting(rig.registry.workers().first().id);
        QVERIFY(stored.has_value());
        QCOMPARE(stored->rSquared, cal.rSquared());
        QCOMPARE(stored->baselineMeanKpa, baseline.meanKpa);
        QCOMPARE(stored->suggestedParameters, suggested);
        QVERIFY(stored->flexedMinKpa < baseline.meanKpa - 40.0);
        QVERIFY(rig.screen->statusText().contains(QStringLiteral("W-101")));
    }

    void aDisconnectDuringTheCaptureDropsIt()
    {
        Rig rig(30.0);
        QVERIFY(rig.connect());
        rig.addWorkerAndDon(QStringLiteral("W-103"));
        rig.click("fittingCaptureBaseline");
        QTRY_VERIFY_WITH_TIMEOUT(rig.screen->procedure()->baselineCapture().progress() > 0.1, 5000);
        rig.connection.disconnectSuit();
        QVERIFY(!rig.screen->procedure()->capturingBaseline());
        QCOMPARE(rig.step(), FittingStep::Baseline);
        QVERIFY2(rig.screen->refusalText().contains(QStringLiteral("disconnected")),
                 qPrintable(rig.screen->refusalText()));
        QVERIFY(rig.screen->statusText().contains(QStringLiteral("No suit connected")));
    }

    void refusesAPoorFit()
    {
        // The suit's decoded strain behind a 200 ms low-pass lags the pressure through each
        // stoop: the pairs trace a loop, not one curve, and the fit is refused for its R².
        Rig rig(7.0);
        QVERIFY(rig.connect());
        control::ControllerSettings lagging = rig.connection.settings();
        lagging.strainFilterMs = 200.0;
        QSignalSpy applied(rig.connection.session(), &runtime::SuitSession::settingsApplied);
        rig.connection.session()->applySettings(lagging);
        QTRY_COMPARE_WITH_TIMEOUT(applied.count(), 1, 3000);
        rig.addWorkerAndDon(QStringLiteral("W-102"));
        rig.click("fittingCaptureBaseline");
        QTRY_VERIFY_WITH_TIMEOUT(rig.step() == FittingStep::Flexion, 8000);
        rig.screen->setStrainSource(ui::FittingScreen::StrainSource::SuitDecoded);
        rig.click("fittingStartFlexion");
        QTRY_VERIFY_WITH_TIMEOUT(!rig.screen->procedure()->capturingFlexion(), 30000);
        QCOMPARE(rig.step(), FittingStep::Flexion);
        const double r2 = rig.screen->procedure()->calibration().rSquared();
        QVERIFY2(r2 < 0.98, qPrintable(QString::number(r2)));
        qInfo("decoded strain behind a 200 ms filter: R² %.4f", r2);
        const QString refusal = rig.screen->refusalText();
        QVERIFY2(refusal.contains(QStringLiteral("too poor")) &&
                     refusal.contains(QString::number(r2, 'f', 4)) &&
                     refusal.contains(QStringLiteral("0.980")),
                 qPrintable(refusal));
        QVERIFY(rig.screen->plot()->rSquaredText().contains(QStringLiteral("refused")));
        QVERIFY(!rig.find<QPushButton>("fittingSave")->isEnabled());
        QVERIFY(rig.find<QPushButton>("fittingStartFlexion")->isEnabled()); // capture again
        QVERIFY(captureWidgetToPngOk(rig, QStringLiteral("fitting-refused-1024x640")));
        QVERIFY(rig.registry.m_fittings.isEmpty());
    }

private:
    static bool captureWidgetToPngOk(Rig &rig, const QString &name)
    {
        QCoreApplication::processEvents();
        const QString error = ui::captureWidgetToPng(rig.screen.get(), shot(name));
        if (!error.isEmpty())
            qWarning("%s", qPrintable(error));
        return error.isEmpty();
    }
};

QTEST_MAIN(TestFittingScreen)
#include "tst_fittingscreen.moc"
