#include "ui/AboutDialog.h"
#include "ui/BuildInfo.h"
#include "ui/MainWindow.h"

#include <QAction>
#include <QApplication>
#include <QFile>
#include <QGuiApplication>
#include <QLabel>
#include <QMenuBar>
#include <QPushButton>
#include <QScreen>
#include <QSettings>
#include <QStandardPaths>
#include <QTabWidget>
#include <QTableWidget>
#include <QTemporaryDir>
#include <QTest>
#include <QTimer>

class TestMainWindow : public QObject {
    Q_OBJECT
    QTemporaryDir m_settings;
private Q_SLOTS:
    void initTestCase()
    {
        QStandardPaths::setTestModeEnabled(true);
        QCoreApplication::setOrganizationName("SARE Studio Test");
        QCoreApplication::setApplicationName("mainwindow");
        QSettings::setDefaultFormat(QSettings::IniFormat);
        QSettings::setPath(QSettings::IniFormat, QSettings::UserScope, m_settings.path());
    }
    void testHasMenusAndStatus()
    {
        sare::ui::MainWindow w;
        w.show();
        QVERIFY(QTest::qWaitForWindowExposed(&w));
        QStringList menus;
        for (QAction *a : w.menuBar()->actions())
            menus << a->text().remove('&');
        QCOMPARE(menus, (QStringList{"File", "View", "Help"}));
        auto *status = w.findChild<QLabel *>("connectionStatus");
        QVERIFY(status);
        QVERIFY(status->text().contains("not connected"));
        w.setConnectionText("Suit: simulated", true);
        QCOMPARE(status->text(), QString("Suit: simulated"));
    }
    void testAboutListsLibraryVersions()
    {
        sare::ui::AboutDialog dialog;
        auto *table = dialog.findChild<QTableWidget *>("libraryVersions");
        QVERIFY(table);
        QStringList libs;
        for (int r = 0; r < table->rowCount(); ++r) {
            libs << table->item(r, 0)->text();
            QVERIFY2(!table->item(r, 1)->text().isEmpty(), qPrintable(libs.last()));
        }
        for (const char *lib : {"Qt", "Qwt", "Eigen", "EDFlib"})
            QVERIFY2(libs.contains(QString::fromLatin1(lib)), lib);
        const auto versions = sare::ui::buildLibraryVersions();
        for (const auto &v : versions) {
            if (v.library == "Eigen")
                QVERIFY(v.version.startsWith("3."));
            if (v.library == "Qwt") {
                QVERIFY(v.version.startsWith("6."));
                QVERIFY(v.licence.contains("Qwt licence"));
            }
        }
    }
    void testShowScreenById()
    {
        sare::ui::MainWindow w;
        w.addScreen("connection", new QWidget, "Connection");
        w.addScreen("faults", new QWidget, "Faults");
        QCOMPARE(w.screenIds(), (QStringList{"connection", "faults"}));
        QVERIFY(w.showScreen("faults"));
        QCOMPARE(w.currentScreenId(), QString("faults"));
        QVERIFY(!w.showScreen("nonsense"));
        QCOMPARE(w.currentScreenId(), QString("faults"));
    }
    void testConnectActionOpensTheConnectionScreen()
    {
        sare::ui::MainWindow w;
        w.addScreen("connection", new QWidget, "Connection");
        w.addScreen("live", new QWidget, "Live");
        w.show();
        QVERIFY(QTest::qWaitForWindowExposed(&w));
        w.showScreen("live");
        auto *connect = w.findChild<QAction *>("actionConnect");
        QVERIFY(connect);
        QCOMPARE(connect->shortcut(), QKeySequence(Qt::CTRL | Qt::Key_K));
        connect->trigger();
        QCOMPARE(w.currentScreenId(), QString("connection"));
    }
    void testRemembersGeometryAndScreen()
    {
        {
            sare::ui::MainWindow w;
            w.addScreen("connection", new QWidget, "Connection");
            w.addScreen("faults", new QWidget, "Faults");
            w.show();
            QVERIFY(QTest::qWaitForWindowExposed(&w));
            w.resize(1100, 700);
            w.showScreen("faults");
            QVERIFY(w.close()); // closing saves
        }
        QCOMPARE(sare::ui::MainWindow::lastScreen(), QString("faults"));
        sare::ui::MainWindow w;
        w.restoreSettings();
        QCOMPARE(w.size(), QSize(1100, 700));
    }
    void testFitsAGeometryToTheScreen()
    {
        using sare::ui::MainWindow;
        const QRect screen(0, 0, 1024, 640);
        const QSize minimum(1000, 600);
        // Inside already: kept.
        QCOMPARE(MainWindow::fittedToScreen({10, 20, 1010, 610}, screen, minimum), QRect(10, 20, 1010, 610));
        // Saved on a 4K monitor: shrunk to the screen.
        QCOMPARE(MainWindow::fittedToScreen({0, 0, 3000, 2000}, screen, minimum), screen);
        // Off the right and bottom edges (a monitor that is gone): moved back, right edge visible.
        QCOMPARE(MainWindow::fittedToScreen({2500, 1500, 1100, 620}, screen, minimum),
                 QRect(0, 20, 1024, 620));
        // Above and left of the screen: the strip at the top must not hide under the edge.
        QCOMPARE(MainWindow::fittedToScreen({-400, -300, 1000, 600}, screen, minimum),
                 QRect(0, 0, 1000, 600));
        // A second screen to the right keeps its offset.
        QCOMPARE(MainWindow::fittedToScreen({1500, 0, 2000, 900}, {1024, 0, 1280, 800}, minimum),
                 QRect(1024, 0, 1280, 800));
    }
    void testRestoredGeometryFitsTheScreen()
    {
        // This test's screen is 1280x800 (main below); save a window that overhangs its right and
        // bottom edges (Qt only moves a restored window that lies wholly off the screen).
        {
            sare::ui::MainWindow w;
            w.setGeometry(600, 300, 1200, 700);
            QSettings().setValue("window/geometry", w.saveGeometry());
        }
        sare::ui::MainWindow w;
        w.restoreSettings();
        const QRect available = QGuiApplication::primaryScreen()->availableGeometry();
        QCOMPARE(available.size(), QSize(1280, 800));
        QVERIFY2(available.contains(w.frameGeometry()), qPrintable(QString("%1,%2 %3x%4")
                                                                       .arg(w.frameGeometry().x())
                                                                       .arg(w.frameGeometry().y())
                                                                       .arg(w.frameGeometry().width())
                                                                       .arg(w.frameGeometry().height())));
        w.show();
        QVERIFY(QTest::qWaitForWindowExposed(&w));
        QVERIFY2(available.contains(w.frameGeometry()), qPrintable(QString("%1,%2 %3x%4")
                                                                       .arg(w.frameGeometry().x())
                                                                       .arg(w.frameGeometry().y())
                                                                       .arg(w.frameGeometry().width())
                                                                       .arg(w.frameGeometry().height())));
    }
    void testReturnPressesTheFocusedButton()
    {
        sare::ui::MainWindow w;
        auto *screen = new QWidget;
        auto *first = new QPushButton("First", screen);
        auto *second = new QPushButton("Second", screen);
        second->move(0, 40);
        w.addScreen("buttons", screen, "Buttons");
        w.show();
        QVERIFY(QTest::qWaitForWindowExposed(&w));
        int firstClicks = 0, secondClicks = 0;
        connect(first, &QPushButton::clicked, this, [&] { ++firstClicks; });
        connect(second, &QPushButton::clicked, this, [&] { ++secondClicks; });
        second->setFocus();
        QTest::keyClick(second, Qt::Key_Return);
        QTest::keyClick(second, Qt::Key_Enter);
        QCOMPARE(secondClicks, 2);
        QCOMPARE(firstClicks, 0);
    }
    void testFitsA1024x640Screen()
    {
        sare::ui::MainWindow w;
        QVERIFY(w.minimumSize().width() <= 1024);
        QVERIFY(w.minimumSize().height() <= 640);
        QVERIFY(w.minimumSizeHint().width() <= 1024);
    }
    void testNextScreenShortcutCycles()
    {
        sare::ui::MainWindow w;
        w.addScreen("first", new QWidget, "First");
        w.addScreen("extra", new QWidget, "Extra");
        w.show();
        QVERIFY(QTest::qWaitForWindowExposed(&w));
        auto *tabs = w.findChild<QTabWidget *>("screens");
        QCOMPARE(tabs->currentIndex(), 0);
        QTest::keyClick(&w, Qt::Key_PageDown, Qt::ControlModifier);
        QCOMPARE(tabs->currentIndex(), 1);
        QTest::keyClick(&w, Qt::Key_PageDown, Qt::ControlModifier);
        QCOMPARE(tabs->currentIndex(), 0);
    }
};

// A screen of known size (the offscreen platform's default is 800x600, below the window's minimum).
int main(int argc, char **argv)
{
    QTemporaryDir dir;
    QFile config(dir.filePath("screens.json"));
    if (!config.open(QIODevice::WriteOnly) ||
        config.write(R"({"screens":[{"name":"test","x":0,"y":0,"width":1280,"height":800,)"
                     R"("logicalDpi":96,"logicalBaseDpi":96,"dpr":1}]})") < 0)
        return 1;
    config.close();
    qputenv("QT_QPA_PLATFORM", ("offscreen:configfile=" + config.fileName()).toLocal8Bit());
    QApplication app(argc, argv);
    TestMainWindow test;
    return QTest::qExec(&test, argc, argv);
}
#include "tst_mainwindow.moc"
