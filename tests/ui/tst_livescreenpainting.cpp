// What the Live screen paints each frame on a live simulated suit, armed, at
// the sizes operators use: the panes keep their geometry from frame to frame
// and a following view is drawn by shifting the last frame (ScrollingCanvas),
// not whole. A canvas whose height changed by a tick label's half height every
// frame was repainted whole every frame, and the live view cost a third more.

#include "LiveScreenRig.h"

using namespace live_rig;

class TestLiveScreenPainting : public QObject {
    Q_OBJECT
private Q_SLOTS:
    void aFollowingViewIsDrawnByShifting_data()
    {
        QTest::addColumn<QSize>("size");
        QTest::newRow("1024x640") << QSize(1024, 640);
        QTest::newRow("1600x1000") << QSize(1600, 1000);
    }
    void aFollowingViewIsDrawnByShifting()
    {
        QFETCH(QSize, size);
        Rig rig;
        rig.window.resize(size);
        QString error;
        QVERIFY2(rig.connection.connectTo(QStringLiteral("sim"), &error), qPrintable(error));
        rig.history.start();
        QVERIFY(rig.showAndWait());
        rig.connection.session()->arm();
        QTRY_VERIFY_WITH_TIMEOUT(rig.history.latestTimeS() > 11.0, 20000); // past the first window
        const ui::TimePlotStack *plot = rig.screen->plot();
        const int scrolled0 = plot->scrolledFrames(), whole0 = plot->wholeFrames();
        QTest::qWait(4000); // 4 s of frames, about 240 per pane
        const int scrolled = plot->scrolledFrames() - scrolled0, whole = plot->wholeFrames() - whole0;
        qInfo("%d pane frames shifted, %d drawn whole", scrolled, whole);
        QVERIFY(scrolled > 100);
        // Whole repaints only where a value axis rescaled or a state scrolled out.
        QVERIFY2(whole * 10 < scrolled,
                 qPrintable(QStringLiteral("%1 whole, %2 shifted").arg(whole).arg(scrolled)));
        rig.connection.disconnectSuit();
    }
};

QTEST_MAIN(TestLiveScreenPainting)
#include "tst_livescreenpainting.moc"
