// The EMG alignment plot on its own (ui/plot/EmgAlignmentPlot, Qwt), offscreen:
// a drag pans the time axis only; the picker reads time, strain and the EMG's
// unit under the cursor; moving the offset shifts the EMG curve without a new
// copy of its samples; a gap (NaN) in the strain is left open, not bridged;
// the time axis labels as many decimals as its step needs, never "-0".
// Screenshot of the readout: screenshots/emgalignment-picker.png.

#include "tests/ui/EmgAttachFixture.h"
#include "ui/WindowCapture.h"
#include "ui/plot/AlignmentPlotTools.h"
#include "ui/plot/EmgAlignmentPlot.h"

#include <QDir>
#include <QElapsedTimer>
#include <QLocale>
#include <QPen>
#include <QtTest>
#include <qwt_plot.h>
#include <qwt_plot_curve.h>
#include <qwt_scale_div.h>
#include <qwt_text.h>

#include <cmath>
#include <limits>
#include <optional>

using namespace sare;
using namespace sare::storage;
using namespace sare::test;

namespace {

Channel flatStrain()
{
    Channel strain;
    strain.sampleRateHz = 100;
    strain.samples.assign(2000, 5.0); // 0 to 20 s
    return strain;
}

Channel labEmg(double seconds)
{
    Channel emg;
    emg.sampleRateHz = 1000;
    emg.unit = QStringLiteral("mV");
    for (int i = 0; i < int(seconds * 1000); ++i)
        emg.samples.push_back(emgAt(i / 1000.0));
    return emg;
}

int distance(const QColor &a, const QColor &b)
{
    return std::abs(a.red() - b.red()) + std::abs(a.green() - b.green()) + std::abs(a.blue() - b.blue());
}

// Does the canvas hold a pixel of the colour (antialiased: nearer it than the background) in the
// column at time t (t NaN: in any column), above the left axis' value `above` (none: anywhere)?
bool canvasHolds(QwtPlot *p, const QColor &colour, double t, std::optional<double> above = {})
{
    const QImage image = p->canvas()->grab().toImage();
    const QColor background = p->canvasBackground().color();
    const double line = above ? p->transform(QwtAxis::YLeft, *above) - 3.0 : double(image.height());
    const int top = int(std::clamp(line, 0.0, double(image.height())));
    const int x0 = std::isnan(t) ? 0 : int(std::lround(p->transform(QwtAxis::XBottom, t)));
    const int x1 = std::isnan(t) ? image.width() : x0 + 1;
    for (int x = x0; x < x1; ++x)
        for (int y = 0; y < top; ++y)
            if (2 * distance(QColor(image.pixel(x, y)), colour) < distance(background, colour))
                return true;
    return false;
}

} // namespace

class TestEmgAlignmentPlot : public QObject {
    Q_OBJECT
private Q_SLOTS:
    void initTestCase() { QLocale::setDefault(QLocale::c()); }

    void dragPansTheTimeAxisOnly()
    {
        ui::EmgAlignmentPlot plot;
        const Channel strain = flatStrain();
        plot.setStrain(&strain);
        plot.setLifts(kLifts);
        plot.resize(800, 300);
        plot.show();
        QVERIFY(QTest::qWaitForWindowExposed(&plot));
        QwtPlot *p = plot.plot();
        const QwtInterval time = p->axisInterval(QwtAxis::XBottom);
        const QwtInterval strainAxis = p->axisInterval(QwtAxis::YLeft);
        const QwtInterval emgAxis = p->axisInterval(QwtAxis::YRight);
        QWidget *canvas = p->canvas();
        const QPoint from = canvas->rect().center();
        const QPoint to = from - QPoint(200, 60); // left: later times; up: nothing
        QTest::mousePress(canvas, Qt::LeftButton, Qt::NoModifier, from);
        QTest::mouseMove(canvas, from - QPoint(100, 30));
        QTest::mouseMove(canvas, to);
        QTest::mouseRelease(canvas, Qt::LeftButton, Qt::NoModifier, to);
        const QwtInterval moved = p->axisInterval(QwtAxis::XBottom);
        QVERIFY2(moved.minValue() > time.minValue() + 1.0, qPrintable(QString::number(moved.minValue())));
        QVERIFY(std::abs(moved.width() - time.width()) < 1e-9 * time.width());
        QCOMPARE(p->axisInterval(QwtAxis::YLeft), strainAxis);
        QCOMPARE(p->axisInterval(QwtAxis::YRight), emgAxis);
    }

    void pickerReadsTimeStrainAndEmgAtTheCursor()
    {
        ui::EmgAlignmentPlot plot;
        const Channel strain = flatStrain();
        const Channel emg = labEmg(20.0);
        plot.setStrain(&strain);
        plot.setEmg(&emg);
        plot.resize(800, 300);
        plot.show();
        QVERIFY(QTest::qWaitForWindowExposed(&plot));
        QwtPlot *p = plot.plot();
        const QPoint at(int(std::lround(p->transform(QwtAxis::XBottom, 10.0))),
                        int(std::lround(p->transform(QwtAxis::YLeft, 6.0))));
        QTest::mouseMove(p->canvas(), at);
        ui::AlignmentPicker *picker = plot.picker();
        QTRY_COMPARE(picker->trackerPosition(), at);
        QVERIFY(!picker->trackerRect(picker->trackerFont()).isEmpty()); // shown beside the cursor
        const QStringList parts = picker->readout(at).split(QStringLiteral(", "));
        QCOMPARE(parts.size(), 3);
        QVERIFY2(parts[0].endsWith(QStringLiteral(" s")), qPrintable(parts[0]));
        QVERIFY2(parts[1].endsWith(QStringLiteral(" %")), qPrintable(parts[1]));
        QVERIFY2(parts[2].endsWith(QStringLiteral(" mV")), qPrintable(parts[2]));
        const double perPixelS = p->axisInterval(QwtAxis::XBottom).width() / p->canvas()->width();
        const double perPixelStrain = p->axisInterval(QwtAxis::YLeft).width() / p->canvas()->height();
        QVERIFY(std::abs(parts[0].chopped(2).toDouble() - 10.0) <= perPixelS);
        QVERIFY(std::abs(parts[1].chopped(2).toDouble() - 6.0) <= std::max(perPixelStrain, 0.05));
        const double emgAtCursor = p->invTransform(QwtAxis::YRight, at.y());
        QVERIFY(std::abs(parts[2].chopped(3).toDouble() - emgAtCursor) <= 0.01 * std::abs(emgAtCursor));

        const QString shots = QCoreApplication::applicationDirPath() + QStringLiteral("/screenshots");
        QDir().mkpath(shots);
        QVERIFY(ui::captureWidgetToPng(&plot, shots + QStringLiteral("/emgalignment-picker.png")).isEmpty());

        plot.setEmg(nullptr); // no channel: no EMG part
        QCOMPARE(picker->readout(at).split(QStringLiteral(", ")).size(), 2);
    }

    void offsetShiftsTheEmgWithoutCopyingIt()
    {
        ui::EmgAlignmentPlot plot;
        const Channel emg = labEmg(3600.0); // an hour at 1 kHz
        plot.setEmg(&emg);
        plot.setShowRaw(true);
        plot.resize(800, 300);
        plot.show();
        QVERIFY(QTest::qWaitForWindowExposed(&plot));
        QwtPlotCurve *curve = plot.emgGraph();
        const QwtSeriesData<QPointF> *series = curve->data();
        const size_t n = curve->dataSize();
        const double last = curve->sample(n - 1).x();
        QElapsedTimer timer;
        timer.start();
        constexpr int kChanges = 50;
        for (int i = 1; i <= kChanges; ++i) {
            plot.setOffset(i * 0.001);        // as typed into the spin box
            plot.plot()->canvas()->repaint(); // drawn now, not when the event loop gets to it
        }
        const double perChangeMs = double(timer.nsecsElapsed()) / 1e6 / kChanges;
        qInfo("offset change drawn, an hour of raw EMG (%zu points): %.2f ms", n, perChangeMs);
        QCOMPARE(curve->data(), series); // the same reader, nothing copied
        QCOMPARE(curve->dataSize(), n);
        QCOMPARE(curve->sample(0).x(), kChanges * 0.001);
        QCOMPARE(curve->sample(n - 1).x(), last + kChanges * 0.001);
        plot.setShowRaw(false); // the envelope at the same offset
        QCOMPARE(curve->sample(0).x(), kChanges * 0.001);
    }

    void aGapInTheStrainIsLeftOpen()
    {
        ui::EmgAlignmentPlot plot;
        Channel strain = flatStrain();
        for (int i = 800; i < 1200; ++i) // 8 to 12 s not recorded
            strain.samples[std::size_t(i)] = std::numeric_limits<double>::quiet_NaN();
        plot.setStrain(&strain);
        plot.resize(800, 300);
        plot.show();
        QVERIFY(QTest::qWaitForWindowExposed(&plot));
        const QColor pen = plot.strainGraph()->pen().color();
        QVERIFY(canvasHolds(plot.plot(), pen, 5.0));
        QVERIFY(!canvasHolds(plot.plot(), pen, 10.0));
        QVERIFY(canvasHolds(plot.plot(), pen, 15.0));
        // Nor a stroke off towards the gap's NaN at its edges: nothing above the flat line.
        QVERIFY(!canvasHolds(plot.plot(), pen, std::numeric_limits<double>::quiet_NaN(), 5.0));
    }

    void timeLabelsShowTheStepsDecimals()
    {
        ui::SecondsScaleDraw draw;
        draw.setScaleDiv(QwtScaleDiv(0.0, 1.0, {}, {}, {0.0, 0.25, 0.5, 0.75, 1.0}));
        QCOMPARE(draw.label(0.25).text(), QStringLiteral("0.25"));
        QCOMPARE(draw.label(0.5).text(), QStringLiteral("0.50"));
        QCOMPARE(draw.label(-1e-17).text(), QStringLiteral("0.00")); // not "-0.00"
        draw.setScaleDiv(QwtScaleDiv(-10.0, 10.0, {}, {}, {-10.0, -5.0, 0.0, 5.0, 10.0}));
        QCOMPARE(draw.label(-5.0).text(), QStringLiteral("-5"));
        QCOMPARE(draw.label(10.0).text(), QStringLiteral("10"));
    }
};

QTEST_MAIN(TestEmgAlignmentPlot)
#include "tst_emgalignmentplot.moc"
