// The Thresholds screen's what-if preview (issue 21; docs/replay.md) on the whole workstation over
// a simulated suit in lockstep: before any lift it says so in words; once the armed worker has
// lifted, it shows the last N lifts of the live history (N from its spin box), and a value typed
// into the parameter table is replayed (as typed, and once staged): a lower activation pressure activates
// later in every lift (the pressure falls as the spine flexes), exactly where the replay engine puts it for
// the same cut; two edits in quick succession show only the newest; a staged set that fails a cross-check is
// not replayed and says why. Screenshots of the preview at 1024x640 and 1600x1000 in the build tree's
// screenshots/.

#include "OperatorDayRig.h"
#include "core/control/ControllerParameters.h"
#include "tests/ui/ParameterTableEditing.h"
#include "ui/preview/LiveHistorySession.h"
#include "ui/preview/ThresholdsPreviewFeed.h"
#include "ui/preview/WhatIfLiftTable.h"
#include "ui/preview/WhatIfPlot.h"
#include "ui/preview/WhatIfPreview.h"
#include "ui/screens/ParameterEditor.h"
#include "ui/screens/ParameterTableModel.h"
#include "ui/screens/ThresholdsScreen.h"

#include <QElapsedTimer>
#include <QLineEdit>
#include <QSignalSpy>
#include <QSortFilterProxyModel>
#include <QSpinBox>
#include <QTabWidget>
#include <QTableView>

using namespace sare;
using namespace sare::testing;

namespace {

const QString kActivation = QStringLiteral("activation_pressure_kpa");
const QString kHysteresis = QStringLiteral("activation_hysteresis_kpa");

struct PreviewDay {
    OperatorDayRig day;
    ui::ThresholdsScreen *screen = nullptr;

    bool open(const QString &db, double firstLiftS)
    {
        if (!day.open(db, control::Actor{QStringLiteral("Dr Test"), control::ParameterRole::Engineer}))
            return false;
        composition::SimulatedWorker worker;
        worker.lockstep = true;
        worker.firstLiftS = firstLiftS;
        worker.liftPeriodS = 5.0;
        day.studio->workstation.factory().setSimulatedWorker(worker);
        day.studio->window.resize(1600, 1000);
        day.studio->window.show();
        if (!QTest::qWaitForWindowExposed(&day.studio->window) || !day.connect())
            return false;
        screen = day.studio->workstation.thresholdsScreen();
        day.studio->window.showScreen(QStringLiteral("thresholds"));
        auto *tabs = screen->findChild<QTabWidget *>(QStringLiteral("thresholdsBottomTabs"));
        tabs->setCurrentWidget(&screen->preview());
        return true;
    }
    ui::WhatIfPreview &preview() { return screen->preview(); }
    // The preview's answer to everything asked so far (its debounce and its pool thread).
    bool settled()
    {
        return QTest::qWaitFor([this] { return !preview().isPending(); }, 5000);
    }
    // Types into the parameter table's value editor as the operator would, then Enter.
    bool type(const QString &key, const QString &text, bool enter = true)
    {
        QLineEdit *editor =
            test::openValueEditor(screen->findChild<QTableView *>(QStringLiteral("parameterTable")), key);
        if (!editor)
            return false;
        QTest::keyClicks(editor, text);
        if (!enter)
            return true; // the editor stays open, as while the operator is still typing
        QTest::keyClick(editor, Qt::Key_Return);
        QCoreApplication::processEvents(); // the delegate commits Enter through a queued call
        QCoreApplication::sendPostedEvents(nullptr, QEvent::DeferredDelete); // the closed editor goes
        return true;
    }
    void shoot(const QString &name)
    {
        for (const QSize size : {QSize(1024, 640), QSize(1600, 1000)}) {
            day.studio->window.resize(size);
            // The suit answers on only while the test steps it (lockstep), and the strip and the
            // status bar judge it on the wall clock: step it for a moment of both.
            for (int i = 0; i < 15; ++i) {
                day.step();
                QTest::qWait(20);
            }
            const QString file =
                screenshotPath(QStringLiteral("%1-%2x%3").arg(name).arg(size.width()).arg(size.height()));
            const QString error = ui::captureWidgetToPng(&day.studio->window, file);
            QVERIFY2(error.isEmpty(), qPrintable(error));
        }
    }
};

} // namespace

class TestThresholdsPreview : public QObject {
    Q_OBJECT
    QTemporaryDir m_settings;
    QTemporaryDir m_dir;

private Q_SLOTS:
    void initTestCase() { usePrivateSettings(m_settings); }

    void beforeTheFirstLiftItSaysSo()
    {
        PreviewDay p;
        QVERIFY(p.open(m_dir.filePath(QStringLiteral("none.sqlite")), 60.0));
        p.day.advance(3.0);
        QVERIFY(p.settled());
        QCOMPARE(p.preview().statusText(),
                 QStringLiteral("No lifts recorded yet: the preview appears after the first lift"));
        QCOMPARE(p.preview().table()->rowCount(), 0);
        QCOMPARE(p.preview().plot()->liftSpans(), 0);
        // A staged value changes nothing of that.
        QVERIFY(p.type(kActivation, QStringLiteral("260")));
        QVERIFY(p.settled());
        QVERIFY(p.preview().statusText().startsWith(QStringLiteral("No lifts recorded yet")));
        p.shoot(QStringLiteral("thresholds-preview-no-lifts"));
    }

    void stagedValuesAreReplayedOverTheLastLifts()
    {
        PreviewDay p;
        QVERIFY(p.open(m_dir.filePath(QStringLiteral("lifts.sqlite")), 3.0));
        runtime::SuitSession &session = *p.day.studio->connection.session();
        // Armed while upright (before the first lift at 3 s); the request applies at the next step.
        session.arm();
        QVERIFY(p.day.advanceUntil(
            [&] { return session.status().controllerState == control::ControllerState::Armed; }, 3.0));
        p.day.advance(45.0); // eight lifts or so
        QVERIFY(p.settled());
        const ui::WhatIfOutcome &shown = p.preview().outcome();
        QVERIFY2(shown.error.isEmpty(), qPrintable(shown.error));
        QCOMPARE(int(shown.lifts.size()), 5);
        QCOMPARE(p.preview().table()->rowCount(), 5);
        QCOMPARE(p.preview().plot()->liftSpans(), 5);
        QVERIFY2(p.preview().statusText().startsWith(QStringLiteral("The last 5 lifts")),
                 qPrintable(p.preview().statusText()));
        // Nothing staged: both sets are the active one and agree lift by lift.
        for (const ui::WhatIfLift &lift : shown.lifts) {
            QVERIFY2(lift.active.activationS,
                     qPrintable(QStringLiteral("lift %1 never activated").arg(lift.index)));
            QVERIFY(lift.staged);
            QCOMPARE(*lift.staged->activationS, *lift.active.activationS);
        }
        QCOMPARE(p.preview().plot()->activationMarks(false), 5);

        // N lifts from the spin box.
        p.preview().findChild<QSpinBox *>(QStringLiteral("whatIfLiftsShown"))->setValue(3);
        QVERIFY(p.settled());
        QCOMPARE(int(p.preview().outcome().lifts.size()), 3);
        QCOMPARE(p.preview().table()->rowCount(), 3);
        p.preview().findChild<QSpinBox *>(QStringLiteral("whatIfLiftsShown"))->setValue(5);
        QVERIFY(p.settled());

        // A lower activation pressure, typed as the operator types it: activates later (deeper).
        QVERIFY(p.type(kActivation, QStringLiteral("265")));
        QVERIFY(p.screen->editor().isStaged(kActivation));
        QVERIFY(p.settled());
        const ui::WhatIfOutcome lower = p.preview().outcome();
        QVERIFY(lower.staged);
        QCOMPARE(lower.staged->activationKpa, 265.0);
        QCOMPARE(lower.active.activationKpa, 280.0);
        QCOMPARE(int(lower.lifts.size()), 5);
        // What the engine returns for the same cut and the staged set, not a number of the test's.
        const ui::LiveHistoryCut cut = ui::LiveHistorySession::lastLifts(
            p.day.studio->workstation.history(), p.screen->editor().changes().active(), 5);
        const replay::ReplayResult engine = replay::replaySession(
            cut.session, control::ControllerParameters::toSettings(p.screen->editor().changes().proposed()));
        QVERIFY(engine.lifts.size() >= 5);
        for (std::size_t i = 0; i < lower.lifts.size(); ++i) {
            const ui::WhatIfLift &lift = lower.lifts[i];
            const replay::ReplayLift &expected = engine.lifts[engine.lifts.size() - lower.lifts.size() + i];
            QVERIFY(lift.staged && lift.staged->activationS && expected.activationS);
            QCOMPARE(*lift.staged->activationS, *expected.activationS + cut.offsetS);
            QCOMPARE(lift.staged->assistingS, expected.assistingS);
            QVERIFY2(*lift.staged->activationS > *lift.active.activationS,
                     qPrintable(QStringLiteral("lift %1: staged %2 s, active %3 s")
                                    .arg(lift.index)
                                    .arg(*lift.staged->activationS)
                                    .arg(*lift.active.activationS)));
            const QString delta = p.preview().table()->item(int(i), ui::WhatIfLiftTable::Difference)->text();
            QCOMPARE(delta, QString::asprintf("%+.2f", lift.staged->assistingS - lift.active.assistingS));
        }
        QCOMPARE(p.preview().plot()->activationMarks(true), 5);
        p.shoot(QStringLiteral("thresholds-preview"));

        // Two edits before the preview answers: only the newest one is shown, once.
        QSignalSpy shownSpy(&p.preview(), &ui::WhatIfPreview::outcomeShown);
        QElapsedTimer typing;
        typing.start();
        QVERIFY(p.type(kActivation, QStringLiteral("270")));
        // Debounced: nothing is replayed while the operator may still be typing.
        QTest::qWait(50);
        if (typing.elapsed() < ui::WhatIfPreview::kDebounceMs)
            QCOMPARE(shownSpy.count(), 0);
        QVERIFY(p.type(kActivation, QStringLiteral("255")));
        QCOMPARE(p.screen->editor().changes().staged().value(kActivation), 255.0);
        QVERIFY(p.settled());
        QCOMPARE(shownSpy.count(), 1);
        QCOMPARE(p.preview().outcome().staged->activationKpa, 255.0);

        // Previewed as typed, before Enter stages it; a text that cannot be staged previews the
        // proposed set again, and Enter on it stages nothing.
        QVERIFY(p.type(kActivation, QStringLiteral("262"), false));
        QVERIFY(p.settled());
        QCOMPARE(p.preview().outcome().staged->activationKpa, 262.0);
        QCOMPARE(p.screen->editor().changes().staged().value(kActivation), 255.0);
        QVERIFY(p.type(kActivation, QStringLiteral("26x"), true));
        QVERIFY(p.settled());
        QCOMPARE(p.preview().outcome().staged->activationKpa, 255.0);
        QCOMPARE(p.screen->editor().changes().staged().value(kActivation), 255.0);

        // A staged set that fails a cross-check (hysteresis above baseline - activation: 10 kPa
        // over 300 - 295) is not replayed, and the preview says why in the controller's words.
        QVERIFY(p.type(kActivation, QStringLiteral("295")));
        QVERIFY(p.type(kHysteresis, QStringLiteral("10")));
        QVERIFY(p.screen->editor().isStaged(kHysteresis));
        QVERIFY(p.settled());
        QVERIFY(!p.preview().outcome().staged);
        QVERIFY2(p.preview().statusText().contains(
                     QStringLiteral("cannot be replayed: activation_hysteresis_kpa")),
                 qPrintable(p.preview().statusText()));
        QCOMPARE(p.preview().plot()->activationMarks(true), 0);
        QCOMPARE(p.preview().plot()->activationMarks(false), 5);
    }
};

QTEST_MAIN(TestThresholdsPreview)
#include "tst_thresholdspreview.moc"
