// Runs the real sare-studio binary offscreen and checks the PNG it writes.
#include <QImage>
#include <QProcess>
#include <QTemporaryDir>
#include <QTest>

class TestStudioScreenshot : public QObject {
    Q_OBJECT
private Q_SLOTS:
    void testWritesPngOffscreen()
    {
        QTemporaryDir dir;
        const QString png = dir.filePath("window.png");
        QProcess p;
        QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
        env.insert("QT_QPA_PLATFORM", "offscreen");
        p.setProcessEnvironment(env);
        p.start(SARE_STUDIO_PATH, {"--simulate", "--screenshot", png, "--quit-after", "300"});
        QVERIFY(p.waitForFinished(60000));
        QCOMPARE(p.exitCode(), 0);
        QImage image(png);
        QVERIFY2(!image.isNull(), "no PNG written");
        QVERIFY(image.width() >= 800);
        QVERIFY(image.height() >= 500);
    }
    void testRejectsBadQuitAfter()
    {
        QProcess p;
        QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
        env.insert("QT_QPA_PLATFORM", "offscreen");
        p.setProcessEnvironment(env);
        p.start(SARE_STUDIO_PATH, {"--quit-after", "soon"});
        QVERIFY(p.waitForFinished(60000));
        QCOMPARE(p.exitCode(), 2);
        QVERIFY(p.readAllStandardError().contains("--quit-after"));
    }
};

QTEST_GUILESS_MAIN(TestStudioScreenshot)
#include "tst_studioscreenshot.moc"
