// Scrolling back through the live view's history while the data keep coming:
// a drag of the scroll bar's slider, a press that holds it, and a page click
// each hold the view through the refresh ticks (they pause following); the
// Follow live button and the End key return to the newest data.

#include "LiveScreenRig.h"

#include <QStyle>
#include <QStyleOptionSlider>

namespace {
QPoint sliderCentre(QScrollBar *bar)
{
    QStyleOptionSlider option;
    option.initFrom(bar);
    option.orientation = bar->orientation();
    option.minimum = bar->minimum();
    option.maximum = bar->maximum();
    option.sliderPosition = bar->sliderPosition();
    option.sliderValue = bar->value();
    option.singleStep = bar->singleStep();
    option.pageStep = bar->pageStep();
    option.upsideDown = bar->invertedAppearance();
    option.subControls = QStyle::SC_All;
    return bar->style()
        ->subControlRect(QStyle::CC_ScrollBar, &option, QStyle::SC_ScrollBarSlider, bar)
        .center();
}

// One refresh tick's worth of new samples (1/60 s at 240 Hz), then the screen's refresh.
void tick(Rig &rig, double &nowS, int ticks)
{
    for (int i = 0; i < ticks; ++i) {
        rig.push(nowS + 1.0 / 240.0, nowS + 1.0 / 60.0, 240.0);
        nowS += 1.0 / 60.0;
        rig.screen->refresh();
    }
    rig.settle();
}
} // namespace

class TestLiveScreenScrollBack : public QObject {
    Q_OBJECT
    QScrollBar *scroll(Rig &rig)
    {
        return rig.screen->findChild<QScrollBar *>(QStringLiteral("liveScrollBar"));
    }

private Q_SLOTS:
    void initTestCase() { QStandardPaths::setTestModeEnabled(true); }

    void draggingTheSliderHoldsTheViewWhileDataArrive()
    {
        Rig rig;
        QVERIFY(rig.showAndWait());
        double now = 120.0;
        rig.push(0.0, now, 240.0);
        rig.screen->refresh();
        rig.settle();
        QScrollBar *bar = scroll(rig);
        QVERIFY(rig.screen->isFollowing());
        QCOMPARE(bar->value(), bar->maximum());
        const QPoint grip = sliderCentre(bar);
        QTest::mousePress(bar, Qt::LeftButton, {}, grip);
        tick(rig, now, 10); // holding the slider already stops the view running away
        QVERIFY(!rig.screen->isFollowing());
        QTest::mouseMove(bar, grip - QPoint(bar->width() / 3, 0));
        const int dragged = bar->value();
        const ui::TimeSpan span = rig.screen->shownSpan();
        QVERIFY2(dragged < bar->maximum() - 100, qPrintable(QString::number(dragged)));
        tick(rig, now, 30); // half a second of 60 Hz refreshes with the mouse still down
        QCOMPARE(bar->value(), dragged);
        QCOMPARE(bar->sliderPosition(), dragged);
        QCOMPARE(rig.screen->shownSpan().fromS, span.fromS);
        QTest::mouseRelease(bar, Qt::LeftButton, {}, grip - QPoint(bar->width() / 3, 0));
        tick(rig, now, 30); // and after letting go: still where the operator left it
        QCOMPARE(rig.screen->shownSpan().fromS, span.fromS);
        QVERIFY(!rig.screen->isFollowing());
        QVERIFY(rig.screen->findChild<QPushButton *>(QStringLiteral("liveFollowButton"))
                    ->text()
                    .contains(QStringLiteral("Follow live")));
    }

    void aHeldSliderStaysUnderTheMouseWhenTheHistoryIsFull()
    {
        // 15 minutes kept: each refresh drops the oldest samples as it adds new ones, so the same
        // moment moves left on the bar; the slider held by the operator must not move with it.
        Rig rig;
        QVERIFY(rig.showAndWait());
        double now = 0.0;
        for (; now < rig.history.retentionS() + 30.0; now += 60.0)
            rig.push(now + 0.02, now + 60.0, 50.0);
        rig.screen->refresh();
        rig.settle();
        QScrollBar *bar = scroll(rig);
        const QPoint grip = sliderCentre(bar);
        QTest::mousePress(bar, Qt::LeftButton, {}, grip);
        QTest::mouseMove(bar, grip - QPoint(bar->width() / 2, 0));
        const int held = bar->value();
        const int position = bar->sliderPosition();
        tick(rig, now, 60); // a second of refreshes
        QCOMPARE(bar->value(), held);
        QCOMPARE(bar->sliderPosition(), position);
        QTest::mouseRelease(bar, Qt::LeftButton, {}, grip - QPoint(bar->width() / 2, 0));
        QVERIFY(!rig.screen->isFollowing());
    }

    void pagingBackHoldsTheView()
    {
        Rig rig;
        QVERIFY(rig.showAndWait());
        double now = 120.0;
        rig.push(0.0, now, 240.0);
        rig.screen->refresh();
        rig.settle();
        QScrollBar *bar = scroll(rig);
        // A click in the trough left of the slider: one page (one window) back.
        const QPoint grip = sliderCentre(bar);
        QTest::mouseClick(bar, Qt::LeftButton, {}, QPoint(grip.x() - 40, grip.y()));
        QVERIFY(!rig.screen->isFollowing());
        const ui::TimeSpan span = rig.screen->shownSpan();
        QVERIFY2(rig.history.latestTimeS() - span.toS > 5.0, qPrintable(QString::number(span.toS)));
        tick(rig, now, 30);
        QCOMPARE(rig.screen->shownSpan().fromS, span.fromS);
        // PageUp on the screen goes back another window, End returns to live.
        rig.screen->setFocus();
        QTest::keyClick(rig.screen, Qt::Key_PageUp);
        QVERIFY(rig.screen->shownSpan().toS < span.toS - 5.0);
        tick(rig, now, 5);
        QTest::keyClick(rig.screen, Qt::Key_End);
        QVERIFY(rig.screen->isFollowing());
        tick(rig, now, 5);
        QCOMPARE(bar->value(), bar->maximum());
        QVERIFY(qAbs(rig.screen->shownSpan().toS - rig.history.latestTimeS()) < 1e-9);
    }

    void theFollowButtonReturnsToLive()
    {
        Rig rig;
        QVERIFY(rig.showAndWait());
        double now = 60.0;
        rig.push(0.0, now, 240.0);
        rig.screen->refresh();
        QScrollBar *bar = scroll(rig);
        bar->setValue(bar->maximum() / 2);
        QVERIFY(!rig.screen->isFollowing());
        tick(rig, now, 10);
        auto *follow = rig.screen->findChild<QPushButton *>(QStringLiteral("liveFollowButton"));
        QTest::mouseClick(follow, Qt::LeftButton);
        QVERIFY(rig.screen->isFollowing());
        tick(rig, now, 10);
        QVERIFY(qAbs(rig.screen->shownSpan().toS - rig.history.latestTimeS()) < 1e-9);
    }
};

QTEST_MAIN(TestLiveScreenScrollBack)
#include "tst_livescreenscrollback.moc"
