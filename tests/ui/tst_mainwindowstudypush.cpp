// File ▸ Push to study database… in the workstation as sare-studio composes it (issue 22;
// docs/architecture.md "Pushing from the GUI"): enabled, with Ctrl+Shift+P, when the studio has its
// database open, and then opening one push dialog on that database (raised, not doubled, when
// asked again); disabled without a database. In the dialog Esc stays the suit's E-stop: it
// stops the suit and leaves the dialog open, whose own note says so, and Close (Alt+L) closes it.

#include "StudioTestRig.h"
#include "core/storage/StudioDatabase.h"
#include "ui/StudyPushDialog.h"

#include <QAction>
#include <QLabel>
#include <QMenu>
#include <QMenuBar>
#include <QPushButton>

using namespace sare;

namespace {

QAction *pushAction(ui::MainWindow &window)
{
    return window.findChild<QAction *>(QStringLiteral("actionPushToStudy"));
}

} // namespace

class TestMainWindowStudyPush : public QObject {
    Q_OBJECT
    QTemporaryDir m_dir;

private Q_SLOTS:
    void initTestCase()
    {
        QVERIFY(m_dir.isValid());
        testing::usePrivateSettings(m_dir);
        qputenv("SARE_AUDIT_KEY_DIR", m_dir.filePath(QStringLiteral("keys")).toLocal8Bit());
    }

    void testTheFileMenuOffersThePushWithADatabase()
    {
        QString error;
        const QString file = m_dir.filePath(QStringLiteral("studio.sqlite"));
        auto db = storage::StudioDatabase::open(file, &error);
        QVERIFY2(db, qPrintable(error));
        control::Actor actor;
        actor.name = QStringLiteral("Dr Test");
        testing::StudioTestRig rig(db.get(), actor);
        rig.window.show();
        QVERIFY(QTest::qWaitForWindowExposed(&rig.window));
        QAction *action = pushAction(rig.window);
        QVERIFY(action);
        QCOMPARE(action->text(), QStringLiteral("&Push to study database…"));
        QVERIFY(action->isEnabled());
        QCOMPARE(action->shortcut(), QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_P));
        auto *fileMenu = rig.window.findChild<QMenu *>(QStringLiteral("menuFile"));
        QVERIFY(fileMenu && fileMenu->actions().contains(action));

        QTest::keyClick(&rig.window, Qt::Key_P, Qt::ControlModifier | Qt::ShiftModifier);
        auto *dialog = rig.window.findChild<ui::StudyPushDialog *>();
        QVERIFY(dialog);
        QVERIFY(QTest::qWaitForWindowExposed(dialog));
        auto *site = dialog->findChild<QLabel *>(QStringLiteral("siteDatabaseLabel"));
        QVERIFY(site);
        QCOMPARE(site->text(), db->path());
        action->trigger();
        QCOMPARE(rig.window.findChildren<ui::StudyPushDialog *>().size(), 1);

        // Esc is the E-stop here too: the dialog stays open, and says how to close it instead.
        auto *note = dialog->findChild<QLabel *>(QStringLiteral("escapeNote"));
        QVERIFY(note && note->text().contains(QStringLiteral("Esc is the suit's E-stop")));
        QCOMPARE(dialog->findChildren<QLabel *>(QStringLiteral("escapeNote")).size(), 1);
        const int stops = rig.estop.stopsRequested();
        QTest::keyClick(dialog, Qt::Key_Escape);
        QCOMPARE(rig.estop.stopsRequested(), stops + 1);
        QVERIFY(dialog->isVisible());
        QPointer<ui::StudyPushDialog> gone(dialog);
        QTest::keyClick(dialog, Qt::Key_L, Qt::AltModifier);
        QVERIFY(QTest::qWaitFor([&] { return gone.isNull(); }, 5000)); // closed and deleted
    }

    void testWithoutADatabaseThereIsNothingToPush()
    {
        testing::StudioTestRig rig;
        QAction *action = pushAction(rig.window);
        QVERIFY(action);
        QVERIFY(!action->isEnabled());
        QVERIFY(action->statusTip().contains(QStringLiteral("--database")));
        QVERIFY(!rig.window.openStudyPush());
    }
};

QTEST_MAIN(TestMainWindowStudyPush)
#include "tst_mainwindowstudypush.moc"
