// ScrollingCanvas (docs/architecture.md, "Live view"): what a view that follows
// paints by shifting the last frame and drawing the newest strip is what a
// whole repaint paints; samples arriving inside a view that stands still (the
// first seconds, a pause) are drawn; a threshold that moves repaints whole.

#include "ui/plot/TimePlotStack.h"

#include <QImage>
#include <QTest>
#include <cmath>
#include <vector>

using sare::devices::LiveSample;
using sare::ui::TimePlotStack;

namespace {
constexpr double kRateHz = 500.0;
std::vector<LiveSample> wave(double fromS, double toS)
{
    std::vector<LiveSample> s;
    for (double t = std::ceil(fromS * kRateHz) / kRateHz; t < toS; t += 1.0 / kRateHz)
        s.push_back({t, 50.0 + 40.0 * std::sin(2.0 * M_PI * 0.4 * t)});
    return s;
}
QImage paintedCanvas(TimePlotStack &plot, int pane)
{
    plot.redraw();
    QWidget *canvas = plot.canvas(pane);
    QImage image(canvas->size(), QImage::Format_RGB32);
    canvas->render(&image);
    return image;
}
// Pixels of a that match none of b's at the same place or one pixel away: the shifted layer's
// origin is within half a pixel of the axis's and a strip's polyline is thinned on its own, so a
// line may land one pixel over, but nothing may be missing or left behind.
int differing(const QImage &a, const QImage &b)
{
    const auto close = [](const QColor &p, const QColor &q) {
        return std::abs(p.red() - q.red()) + std::abs(p.green() - q.green()) +
                   std::abs(p.blue() - q.blue()) <=
               24;
    };
    int n = 0;
    for (int y = 0; y < a.height(); ++y)
        for (int x = 0; x < a.width(); ++x) {
            bool matched = false;
            for (int dx = -1; dx <= 1 && !matched; ++dx)
                for (int dy = -1; dy <= 1 && !matched; ++dy)
                    matched = close(a.pixelColor(x, y), b.pixelColor(std::clamp(x + dx, 0, b.width() - 1),
                                                                     std::clamp(y + dy, 0, b.height() - 1)));
            n += !matched;
        }
    return n;
}
int pixelsOf(const QImage &image, const QColor &color, int fromX, int toX)
{
    int n = 0;
    for (int y = 0; y < image.height(); ++y)
        for (int x = fromX; x < toX; ++x)
            n += image.pixelColor(x, y) == color;
    return n;
}
} // namespace

class TestScrollingCanvas : public QObject {
    Q_OBJECT
private Q_SLOTS:
    void aFollowingViewLooksAsIfDrawnWhole_data()
    {
        QTest::addColumn<int>("width");
        QTest::addColumn<double>("spanS");
        QTest::newRow("the Live screen's 10 s") << 800 << 10.0;
        QTest::newRow("the Trials screen's 20 s, narrow: under a pixel a frame") << 380 << 20.0;
    }
    void aFollowingViewLooksAsIfDrawnWhole()
    {
        QFETCH(int, width);
        QFETCH(double, spanS);
        TimePlotStack plot;
        const int pane = plot.addPane(QStringLiteral("kPa"));
        const int s = plot.addSeries(pane, TimePlotStack::Side::Left, QStringLiteral("p"), Qt::blue);
        plot.setValueRange(pane, TimePlotStack::Side::Left, 0.0, 100.0);
        const int level = plot.addLevel(pane, QStringLiteral("lift"), Qt::red, Qt::DashLine);
        plot.setLevel(level, 20.0, QStringLiteral("lift 20"));
        plot.addBandPane(QStringLiteral("state"));
        plot.resize(width, 400);
        plot.show();
        QVERIFY(QTest::qWaitForWindowExposed(&plot));
        // 3 s of a window following the newest sample, 60 frames a second.
        double newest = spanS + 2.0;
        plot.replaceData(s, wave(0.0, newest));
        plot.setTimeRange(newest - spanS, newest);
        paintedCanvas(plot, pane);
        const int whole0 = plot.wholeFrames(), scrolled0 = plot.scrolledFrames();
        for (int frame = 0; frame < 180; ++frame) {
            const double next = newest + 1.0 / 60.0;
            plot.appendData(s, wave(newest, next));
            newest = next;
            plot.setTimeRange(newest - spanS, newest);
            paintedCanvas(plot, pane);
        }
        QVERIFY2(plot.scrolledFrames() - scrolled0 >= 170, // the pane rendered here
                 qPrintable(QStringLiteral("%1 scrolled, %2 whole")
                                .arg(plot.scrolledFrames() - scrolled0)
                                .arg(plot.wholeFrames() - whole0)));
        const QImage scrolled = paintedCanvas(plot, pane);
        plot.invalidateCanvases();
        const QImage whole = paintedCanvas(plot, pane);
        // Nothing missing or left behind: at most a grid line a pixel or two over here and there.
        const int off = differing(scrolled, whole);
        QVERIFY2(off < scrolled.width() * scrolled.height() / 500,
                 qPrintable(QStringLiteral("%1 pixels differ").arg(off)));
        // The trace as whole as a whole repaint draws it (a steep line's columns lost their ends:
        // it looked dashed), and a dashed threshold still dashed (shifted a pixel at a time, it
        // smeared solid).
        const int blue = pixelsOf(whole, Qt::blue, 0, whole.width());
        QVERIFY(blue > whole.width() / 2);
        QVERIFY2(std::abs(pixelsOf(scrolled, Qt::blue, 0, scrolled.width()) - blue) * 50 < blue,
                 qPrintable(QStringLiteral("%1 trace pixels, %2 drawn whole")
                                .arg(pixelsOf(scrolled, Qt::blue, 0, scrolled.width()))
                                .arg(blue)));
        const int red = pixelsOf(whole, Qt::red, 0, whole.width());
        QVERIFY2(std::abs(pixelsOf(scrolled, Qt::red, 0, scrolled.width()) - red) * 20 < red,
                 qPrintable(QStringLiteral("%1 threshold pixels, %2 drawn whole")
                                .arg(pixelsOf(scrolled, Qt::red, 0, scrolled.width()))
                                .arg(red)));
    }

    void samplesArrivingInsideAStillViewAreDrawn()
    {
        TimePlotStack plot;
        const int pane = plot.addPane(QStringLiteral("kPa"));
        const int s = plot.addSeries(pane, TimePlotStack::Side::Left, QStringLiteral("p"), Qt::blue);
        plot.setValueRange(pane, TimePlotStack::Side::Left, 0.0, 100.0);
        plot.resize(800, 300);
        plot.show();
        QVERIFY(QTest::qWaitForWindowExposed(&plot));
        plot.setTimeRange(0.0, 10.0); // the first seconds: the view stays at 0..10
        plot.replaceData(s, wave(0.0, 2.0));
        QImage image = paintedCanvas(plot, pane);
        const int w = image.width();
        QCOMPARE(pixelsOf(image, Qt::blue, w / 2, w), 0);
        for (double t = 2.0; t < 8.0; t += 0.05) {
            plot.appendData(s, wave(t, t + 0.05));
            image = paintedCanvas(plot, pane);
        }
        QVERIFY2(pixelsOf(image, Qt::blue, int(0.3 * w), int(0.75 * w)) > w / 4,
                 "the samples from 3 to 7.5 s are on the canvas");
        QCOMPARE(pixelsOf(image, Qt::blue, int(0.82 * w), w), 0);
    }

    void aMovedThresholdIsRedrawnWhole()
    {
        TimePlotStack plot;
        const int pane = plot.addPane(QStringLiteral("kPa"));
        plot.setValueRange(pane, TimePlotStack::Side::Left, 0.0, 100.0);
        const int level = plot.addLevel(pane, QStringLiteral("activation"), Qt::red, Qt::SolidLine);
        plot.setLevel(level, 30.0, QStringLiteral("activation 30"));
        plot.resize(600, 300);
        plot.show();
        QVERIFY(QTest::qWaitForWindowExposed(&plot));
        plot.setTimeRange(0.0, 10.0);
        paintedCanvas(plot, pane);
        plot.setLevel(level, 70.0, QStringLiteral("activation 70"));
        const QImage image = paintedCanvas(plot, pane);
        const int y30 = int(std::lround(plot.valueToCanvasY(pane, TimePlotStack::Side::Left, 30.0)));
        const int y70 = int(std::lround(plot.valueToCanvasY(pane, TimePlotStack::Side::Left, 70.0)));
        const auto redAcross = [&image](int y) {
            int n = 0;
            for (int dy = -1; dy <= 1; ++dy)
                for (int x = image.width() / 2; x < image.width() * 3 / 4; ++x)
                    n += image.pixelColor(x, std::clamp(y + dy, 0, image.height() - 1)) == QColor(Qt::red);
            return n;
        };
        QVERIFY(redAcross(y70) > image.width() / 5);
        QCOMPARE(redAcross(y30), 0); // not left behind in the middle of the canvas
    }
};

QTEST_MAIN(TestScrollingCanvas)
#include "tst_scrollingcanvas.moc"
