// ThresholdsScreen as the operator's keys and eyes meet it: redo on both of
// its keys without an ambiguous shortcut, Reset to default only with a row to
// act on, parameters named by their names in every message, a refusal that
// goes when its cause goes, and status lines that move no button.

#include "ThresholdsScreenRig.h"

#include <QRegularExpression>

class TestThresholdsScreenKeys : public QObject {
    Q_OBJECT
private Q_SLOTS:
    void initTestCase() { QStandardPaths::setTestModeEnabled(true); }

    void redoWorksOnCtrlShiftZAndCtrlY()
    {
        QTest::failOnWarning(QRegularExpression(QStringLiteral("Ambiguous shortcut")));
        Rig rig;
        QVERIFY(rig.start());
        auto *table = rig.find<QTableView>("parameterTable");
        table->setFocus();
        QVERIFY(!rig.screen->editor().stage(activation, 275.0));
        for (const QKeySequence &redo :
             {QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_Z), QKeySequence(Qt::CTRL | Qt::Key_Y)}) {
            QTest::keySequence(table, QKeySequence::Undo);
            QVERIFY(!rig.screen->editor().isStaged(activation));
            QTest::keySequence(table, redo);
            QVERIFY2(rig.screen->editor().isStaged(activation), qPrintable(redo.toString()));
        }
    }

    void resetToDefaultNeedsARow()
    {
        Rig rig;
        QVERIFY(rig.start());
        auto *reset = rig.find<QPushButton>("resetDefaultButton");
        auto *table = rig.find<QTableView>("parameterTable");
        table->setCurrentIndex({});
        QVERIFY(!reset->isEnabled()); // no silent no-op
        QVERIFY(reset->toolTip().contains(QStringLiteral("Select")));
        table->setCurrentIndex(table->model()->index(0, 0));
        QVERIFY(reset->isEnabled());
        QVERIFY2(reset->toolTip().contains(QStringLiteral("Activation pressure")),
                 qPrintable(reset->toolTip()));
    }

    void messagesNameParametersNotKeys()
    {
        Rig rig;
        QVERIFY(rig.start());
        control::SubjectContext subject;
        subject.baselinePressureKpa = 285.0;
        rig.screen->setSubjectContext(subject);
        const QString typing = rig.typeValue(activation, QStringLiteral("290"));
        const QRegularExpression key(QStringLiteral("[a-z]+_[a-z_]+"));
        QVERIFY2(!typing.contains(key), qPrintable(typing));
        QVERIFY2(typing.contains(QStringLiteral("Activation pressure")), qPrintable(typing));
        const QString status = rig.text("applyStatus");
        QVERIFY2(status.contains(QStringLiteral("baseline")) && !status.contains(key), qPrintable(status));
        rig.screenshot(QStringLiteral("thresholds-names-not-keys"));
    }

    void aReasonGoesWithItsRowAndARefusalWhenDisarmed()
    {
        Rig rig;
        QVERIFY(rig.start());
        rig.typeValue(activation, QStringLiteral("350"));
        QVERIFY(rig.text("editReason").contains(QStringLiteral("refused")));
        auto *table = rig.find<QTableView>("parameterTable");
        table->setCurrentIndex(table->model()->index(2, 0)); // another parameter
        QVERIFY2(rig.text("editReason").isEmpty(), qPrintable(rig.text("editReason")));

        rig.session().arm();
        QTRY_VERIFY_WITH_TIMEOUT(rig.session().status().controllerState != control::ControllerState::Disarmed,
                                 3000);
        QVERIFY(!rig.screen->editor().stage(activation, 275.0));
        QVERIFY(rig.screen->apply());
        QTRY_VERIFY_WITH_TIMEOUT(!rig.screen->isWaitingForController(), 3000);
        QVERIFY(rig.text("applyStatus").contains(QStringLiteral("refused")));
        QVERIFY2(!rig.text("applyStatus").contains(activation), qPrintable(rig.text("applyStatus")));
        rig.session().disarm();
        QTRY_VERIFY_WITH_TIMEOUT(rig.session().status().controllerState == control::ControllerState::Disarmed,
                                 5000);
        QTRY_VERIFY(rig.text("applyStatus").isEmpty());
        QVERIFY(rig.screen->editor().isStaged(activation)); // the edit stays for the next Apply
    }

    void aStatusMovesNoButton()
    {
        Rig rig;
        QVERIFY(rig.start());
        rig.screen->resize(1024, 560);
        QApplication::processEvents();
        auto *apply = rig.find<QPushButton>("applyButton");
        auto *reset = rig.find<QPushButton>("resetDefaultButton");
        const QPoint applyAt = apply->mapTo(rig.screen.get(), QPoint());
        const QPoint resetAt = reset->mapTo(rig.screen.get(), QPoint());
        QString why;
        rig.screen->apply(&why); // nothing staged: a one-line status
        rig.screen->parameterSets().setWorker(std::nullopt);
        rig.session().arm(); // the controller-state line grows
        QTRY_VERIFY(rig.text("controllerStateLabel").contains(QStringLiteral("will be refused")));
        rig.typeValue(activation, QStringLiteral("350")); // a refusal line
        QApplication::processEvents();
        QCOMPARE(apply->mapTo(rig.screen.get(), QPoint()), applyAt);
        QCOMPARE(reset->mapTo(rig.screen.get(), QPoint()), resetAt);
        rig.session().disarm();
    }
};

QTEST_MAIN(TestThresholdsScreenKeys)
#include "tst_thresholdsscreenkeys.moc"
