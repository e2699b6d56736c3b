// ThresholdsScreen on the simulated suit: an edit refused for its range with
// the reason shown as typed; an edit staged, diffed, applied through the
// session, audited in the database and undone; a change needing the
// controller disarmed refused while armed; parameter sets saved and loaded
// (database and file); the audit chain's state on screen. Each test writes a
// screenshot under the build tree.

#include "ThresholdsScreenRig.h"
#include "core/control/ParameterSetJson.h"
#include "core/storage/StudioDatabase.h"

#include <QCheckBox>
#include <QSqlQuery>

class TestThresholdsScreen : public QObject {
    Q_OBJECT
private Q_SLOTS:
    void initTestCase() { QStandardPaths::setTestModeEnabled(true); }

    void anOutOfRangeEditIsRefusedWithItsReason()
    {
        Rig rig;
        QVERIFY(rig.start());
        auto *table = rig.find<QTableView>("parameterTable");
        QCOMPARE(table->model()->rowCount(), int(rig.screen->editor().metadata().parameters().size()));
        const QString whileTyping = rig.typeValue(activation, QStringLiteral("350"));
        QVERIFY2(whileTyping.contains(QStringLiteral("above the maximum 320 kPa")), qPrintable(whileTyping));
        const QString after = rig.text("editReason");
        QVERIFY2(after.contains(QStringLiteral("Activation pressure refused")), qPrintable(after));
        QVERIFY(!rig.screen->editor().isStaged(activation));
        QCOMPARE(rig.find<QTableWidget>("diffTable")->rowCount(), 0);
        QVERIFY(!rig.find<QPushButton>("applyButton")->isEnabled());
        // Not a number, and a role that may not change it, are refused with their reasons too.
        rig.typeValue(activation, QStringLiteral("2 8 0"));
        QVERIFY2(rig.text("editReason").contains(QStringLiteral("not a number")),
                 qPrintable(rig.text("editReason")));
        rig.screen->setOperator(control::Actor{QStringLiteral("Op"), control::ParameterRole::Operator});
        rig.typeValue(followGain, QStringLiteral("1.5"));
        QVERIFY2(rig.text("editReason").contains(QStringLiteral("clinician role")),
                 qPrintable(rig.text("editReason")));
        rig.typeValue(activation, QStringLiteral("350"));
        rig.screenshot(QStringLiteral("thresholds-refused-range"));
    }

    void anEditIsStagedDiffedAppliedAuditedAndUndone()
    {
        Rig rig;
        QVERIFY(rig.start());
        QCOMPARE(rig.session().activeSettings().activationPressureKpa, 280.0);
        const QString typing = rig.typeValue(activation, QStringLiteral("270"));
        QVERIFY2(typing.contains(QStringLiteral("OK")), qPrintable(typing));
        QVERIFY(rig.screen->editor().isStaged(activation));
        auto *diff = rig.find<QTableWidget>("diffTable");
        QCOMPARE(diff->rowCount(), 1);
        QCOMPARE(diff->item(0, 1)->text(), QStringLiteral("280 kPa"));
        QCOMPARE(diff->item(0, 2)->text(), QStringLiteral("270 kPa"));
        auto *table = rig.find<QTableView>("parameterTable");
        auto *proxy = qobject_cast<QSortFilterProxyModel *>(table->model());
        auto *model = qobject_cast<ui::ParameterTableModel *>(proxy->sourceModel());
        QVERIFY(model->index(model->rowOf(activation), 1).data(Qt::BackgroundRole).isValid()); // highlighted
        QVERIFY(!model->index(model->rowOf(followGain), 1).data(Qt::BackgroundRole).isValid());
        // The controller does not have it until Apply.
        QTest::qWait(100);
        QCOMPARE(rig.session().activeSettings().activationPressureKpa, 280.0);
        rig.screenshot(QStringLiteral("thresholds-staged"));

        auto *apply = rig.find<QPushButton>("applyButton");
        QVERIFY(apply->isEnabled());
        QTest::mouseClick(apply, Qt::LeftButton);
        QTRY_VERIFY_WITH_TIMEOUT(!rig.screen->isWaitingForController(), 3000);
        QCOMPARE(rig.session().activeSettings().activationPressureKpa, 270.0);
        QVERIFY2(rig.text("applyStatus").contains(QStringLiteral("Applied")),
                 qPrintable(rig.text("applyStatus")));
        QCOMPARE(diff->rowCount(), 0);
        QList<storage::AuditRecord> trail = rig.db->auditTrail();
        QCOMPARE(trail.size(), 1);
        QCOMPARE(trail[0].who, QStringLiteral("Dr Test"));
        QCOMPARE(trail[0].role, QStringLiteral("engineer"));
        QCOMPARE(trail[0].key, activation);
        QCOMPARE(trail[0].oldValue, 280.0);
        QCOMPARE(trail[0].newValue, 270.0);
        QVERIFY(trail[0].context.contains(QStringLiteral("sim")));
        QVERIFY(rig.db->verifyAuditChain().intact);
        QCOMPARE(rig.find<QTableWidget>("auditTable")->rowCount(), 1);
        QVERIFY2(rig.text("auditChainState").contains(QStringLiteral("verified")),
                 qPrintable(rig.text("auditChainState")));
        rig.screenshot(QStringLiteral("thresholds-applied"));
        for (const QSize size : {QSize(1024, 640), QSize(1920, 1080)}) {
            rig.screen->resize(size);
            rig.screenshot(QStringLiteral("thresholds-%1x%2").arg(size.width()).arg(size.height()));
        }
        rig.screen->resize(1280, 800);

        // Ctrl+Z stages the value the controller had; Apply sends it; the trail has both.
        table->setFocus();
        QTest::keySequence(table, QKeySequence::Undo);
        QVERIFY(rig.screen->editor().isStaged(activation));
        QCOMPARE(rig.screen->editor().changes().staged().value(activation), 280.0);
        QCOMPARE(rig.session().activeSettings().activationPressureKpa, 270.0);
        QCOMPARE(diff->rowCount(), 1);
        QTest::keySequence(table,
                           QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_Z)); // redo: back to none staged
        QVERIFY(!rig.screen->editor().isStaged(activation));
        QTest::keySequence(table, QKeySequence::Undo);
        QVERIFY(rig.screen->apply());
        QTRY_VERIFY_WITH_TIMEOUT(!rig.screen->isWaitingForController(), 3000);
        QCOMPARE(rig.session().activeSettings().activationPressureKpa, 280.0);
        trail = rig.db->auditTrail();
        QCOMPARE(trail.size(), 2);
        QCOMPARE(trail[1].oldValue, 270.0);
        QCOMPARE(trail[1].newValue, 280.0);
        rig.screenshot(QStringLiteral("thresholds-undone"));
    }

    void aChangeNeedingDisarmIsRefusedWhileArmed()
    {
        Rig rig;
        QVERIFY(rig.start());
        rig.session().arm();
        QTRY_VERIFY_WITH_TIMEOUT(rig.session().status().controllerState != control::ControllerState::Disarmed,
                                 3000);
        QTRY_VERIFY(rig.text("controllerStateLabel").contains(QStringLiteral("will be refused")));
        QVERIFY(!rig.screen->editor().stage(activation, 275.0));
        QVERIFY(!rig.screen->editor().stage(followGain, 1.5)); // tunable while armed, but sent with it
        QVERIFY(rig.screen->apply());
        QTRY_VERIFY_WITH_TIMEOUT(!rig.screen->isWaitingForController(), 3000);
        const QString status = rig.text("applyStatus");
        QVERIFY2(status.contains(QStringLiteral("refused")) &&
                     status.contains(QStringLiteral("Activation pressure")) &&
                     status.contains(QStringLiteral("disarmed")),
                 qPrintable(status));
        QVERIFY2(!status.contains(QStringLiteral("Follow gain")), qPrintable(status));
        QCOMPARE(rig.session().activeSettings().activationPressureKpa, 280.0);
        QCOMPARE(rig.session().activeSettings().followGainMmPerPct, 1.805);
        QVERIFY(rig.screen->editor().isStaged(activation)); // kept for after disarming
        QCOMPARE(rig.db->auditTrail().size(), 0);
        rig.screenshot(QStringLiteral("thresholds-refused-armed"));

        // The gain alone may change while armed.
        rig.screen->editor().undoStack().undo(); // the gain edit
        rig.screen->editor().undoStack().undo(); // the activation edit
        QVERIFY(!rig.screen->editor().stage(followGain, 1.5));
        QVERIFY(rig.screen->apply());
        QTRY_VERIFY_WITH_TIMEOUT(!rig.screen->isWaitingForController(), 3000);
        QCOMPARE(rig.session().activeSettings().followGainMmPerPct, 1.5);
        QCOMPARE(rig.db->auditTrail().size(), 1);
        rig.session().disarm();
    }

    void parameterSetsSaveAndLoad()
    {
        Rig rig;
        QVERIFY(rig.start());
        storage::WorkerRecord w;
        w.code = QStringLiteral("W-017");
        w.heightM = 1.8;
        w.massKg = 80;
        QString error;
        const auto workerId = rig.db->addWorker(w, &error);
        QVERIFY2(workerId, qPrintable(error));
        rig.screen->setWorker(*workerId);
        ui::ParameterSetBar &sets = rig.screen->parameterSets();
        QCOMPARE(sets.workerCode(), QStringLiteral("W-017"));
        QVERIFY(!rig.screen->editor().stage(activation, 265.0));
        const auto setId = sets.saveToDatabase(QStringLiteral("after fitting"), &error);
        QVERIFY2(setId, qPrintable(error));
        const auto stored = rig.db->parameterSet(*setId);
        QVERIFY(stored);
        QCOMPARE(stored->workerId, workerId);
        QCOMPARE(stored->schemaVersion, control::parameterSetSchemaVersion);
        const auto parsed =
            control::parseParameterSetJson(stored->json, rig.screen->editor().metadata(), &error);
        QVERIFY2(parsed, qPrintable(error));
        QCOMPARE(parsed->values.value(activation), 265.0);
        QCOMPARE(parsed->values.size(), rig.screen->editor().metadata().parameters().size());
        QCOMPARE(parsed->workerCode, QStringLiteral("W-017"));

        rig.screen->editor().revertAll();
        QVERIFY(!rig.screen->editor().isStaged(activation));
        QVERIFY2(sets.loadFromDatabase(*setId, &error), qPrintable(error));
        QCOMPARE(rig.screen->editor().changes().staged().value(activation), 265.0);
        QCOMPARE(rig.screen->editor().changes().diff().size(), 1); // only what differs is staged
        rig.screenshot(QStringLiteral("thresholds-set-loaded"));
        rig.screen->editor().undoStack().undo(); // loading is one undo step
        QVERIFY(rig.screen->editor().changes().isEmpty());

        // A file round trip, and files it must refuse.
        const QString file = rig.dir.filePath(QStringLiteral("w017.json"));
        QVERIFY(!rig.screen->editor().stage(followGain, 1.25));
        QVERIFY2(sets.exportToFile(file, QStringLiteral("w017"), &error), qPrintable(error));
        rig.screen->editor().revertAll();
        QVERIFY2(sets.importFromFile(file, &error), qPrintable(error));
        QCOMPARE(rig.screen->editor().changes().staged().value(followGain), 1.25);
        rig.screen->editor().revertAll();

        QFile f(file);
        QVERIFY(f.open(QIODevice::ReadOnly));
        QByteArray json = f.readAll();
        f.close();
        const auto writeAndImport = [&](const QByteArray &bytes) {
            QFile out(file);
            out.open(QIODevice::WriteOnly | QIODevice::Truncate);
            out.write(bytes);
            out.close();
            return sets.importFromFile(file, &error);
        };
        QVERIFY(!writeAndImport(QByteArray(json).replace("\"schemaVersion\": 1", "\"schemaVersion\": 9")));
        QVERIFY2(error.contains(QStringLiteral("newer")), qPrintable(error));
        QVERIFY(!writeAndImport(
            QByteArray(json).replace("\"follow_gain_mm_per_pct\": 1.25", "\"follow_gain_mm_per_pct\": 7")));
        QVERIFY2(error.contains(QStringLiteral("above the maximum")), qPrintable(error));
        QVERIFY(!rig.screen->editor().isStaged(followGain));
        QVERIFY(!writeAndImport("{ not json"));
        QVERIFY(!sets.importFromFile(rig.dir.filePath(QStringLiteral("missing.json")), &error));
    }

    void searchStagedOnlyAndResetToDefault()
    {
        Rig rig;
        QVERIFY(rig.start());
        auto *table = rig.find<QTableView>("parameterTable");
        const int all = table->model()->rowCount();
        rig.find<QLineEdit>("parameterSearch")->setText(QStringLiteral("timeout_ms")); // keys are searchable
        QVERIFY(table->model()->rowCount() >= 2);
        QVERIFY(table->model()->rowCount() < all);
        rig.find<QLineEdit>("parameterSearch")->clear();
        QCOMPARE(table->model()->rowCount(), all);
        QVERIFY(!rig.screen->editor().stage(activation, 290.0));
        QVERIFY(!rig.screen->editor().stage(followGain, 1.5));
        rig.find<QCheckBox>("stagedOnlyCheck")->setChecked(true);
        QCOMPARE(table->model()->rowCount(), 2);
        rig.screenshot(QStringLiteral("thresholds-staged-only"));
        // Reset to default on the selected row stages the default, which here unstages it.
        table->setCurrentIndex(table->model()->index(0, 0));
        QCOMPARE(table->currentIndex().data(ui::ParameterTableModel::KeyRole).toString(), activation);
        QTest::mouseClick(rig.find<QPushButton>("resetDefaultButton"), Qt::LeftButton);
        QVERIFY(!rig.screen->editor().isStaged(activation));
        QCOMPARE(table->model()->rowCount(), 1); // the filter follows the stage
        rig.screen->editor().undoStack().undo();
        QCOMPARE(table->model()->rowCount(), 2);
    }

    void aCrossCheckIsShownAsTypedAndBlocksApply()
    {
        Rig rig;
        QVERIFY(rig.start());
        control::SubjectContext subject;
        subject.baselinePressureKpa = 285.0; // this worker reads lower upright
        rig.screen->setSubjectContext(subject);
        const QString typing = rig.typeValue(activation, QStringLiteral("290"));
        QVERIFY2(typing.contains(QStringLiteral("below the subject's upright baseline 285 kPa")),
                 qPrintable(typing));
        QVERIFY(rig.screen->editor().isStaged(activation)); // staged, so a second edit can fix it
        QString why;
        QVERIFY(!rig.screen->apply(&why));
        QVERIFY2(why.contains(QStringLiteral("baseline")), qPrintable(why));
        QVERIFY2(rig.text("applyStatus").contains(QStringLiteral("baseline")),
                 qPrintable(rig.text("applyStatus")));
        QVERIFY(!rig.screen->isWaitingForController());
        rig.screenshot(QStringLiteral("thresholds-cross-check"));
        rig.typeValue(activation, QStringLiteral("270"));
        QVERIFY(rig.screen->editor().problems().isEmpty());
        QVERIFY2(!rig.text("applyStatus").contains(QStringLiteral("baseline")),
                 qPrintable(rig.text("applyStatus")));
        QVERIFY(rig.screen->apply(&why));
        QTRY_VERIFY_WITH_TIMEOUT(!rig.screen->isWaitingForController(), 3000);
        QCOMPARE(rig.session().activeSettings().activationPressureKpa, 270.0);
    }

    void withoutADatabaseTheAuditIsKeptInMemoryAndSaysSo()
    {
        Rig rig;
        QVERIFY(rig.start(false, false)); // the screen exists before the suit is connected
        QVERIFY2(rig.text("auditChainState").contains(QStringLiteral("No studio database")),
                 qPrintable(rig.text("auditChainState")));
        QVERIFY(!rig.find<QPushButton>("saveSetButton")->isEnabled());
        QVERIFY(rig.text("controllerStateLabel").contains(QStringLiteral("Not connected")));
        QVERIFY(!rig.screen->editor().stage(activation, 276.0));
        QString why;
        QVERIFY(!rig.screen->apply(&why));
        QVERIFY2(why.contains(QStringLiteral("Not connected")), qPrintable(why));
        QVERIFY(!rig.find<QPushButton>("applyButton")->isEnabled());
        QVERIFY(rig.connectSuit());
        QVERIFY(rig.text("controllerStateLabel").contains(QStringLiteral("disarmed")));
        QVERIFY(rig.screen->editor().isStaged(activation)); // the staged edit survives connecting
        QVERIFY(rig.find<QPushButton>("applyButton")->isEnabled());
        QVERIFY(rig.screen->apply());
        QTRY_VERIFY_WITH_TIMEOUT(!rig.screen->isWaitingForController(), 3000);
        QCOMPARE(rig.screen->auditTrail().entries().size(), 1);
        QCOMPARE(rig.find<QTableWidget>("auditTable")->rowCount(), 1);
        rig.screenshot(QStringLiteral("thresholds-no-database"));
    }

    void anEditedAuditRowShowsAsABrokenChain()
    {
        Rig rig;
        QVERIFY(rig.start());
        QVERIFY(!rig.screen->editor().stage(activation, 272.0));
        QVERIFY(rig.screen->apply());
        QTRY_VERIFY_WITH_TIMEOUT(!rig.screen->isWaitingForController(), 3000);
        QSqlQuery q(rig.db->connection());
        QVERIFY(q.exec(QStringLiteral("DROP TRIGGER audit_trail_no_update")));
        QVERIFY(q.exec(QStringLiteral("UPDATE audit_trail SET who = 'someone else' WHERE seq = 1")));
        QTest::mouseClick(rig.find<QPushButton>("verifyAuditButton"), Qt::LeftButton);
        QVERIFY2(rig.text("auditChainState").contains(QStringLiteral("BROKEN")) &&
                     rig.text("auditChainState").contains(QStringLiteral("1")),
                 qPrintable(rig.text("auditChainState")));
        rig.screenshot(QStringLiteral("thresholds-chain-broken"));
    }
};

QTEST_MAIN(TestThresholdsScreen)
#include "tst_thresholdsscreen.moc"
