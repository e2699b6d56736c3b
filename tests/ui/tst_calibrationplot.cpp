// The fitting's calibration plot on Qwt, offscreen: captured pairs as dots in
// capture order, the fitted cubic as a line (dashed and red when refused) with
// its R² inside the plot, the hint while nothing is captured, the picker's
// "p kPa, s %" under a real mouse move over the canvas, and colours and fonts
// that follow the widget's palette and font (docs/fitting.md, "The review plot").
#include "core/model/SksCalibration.h"
#include "tests/ui/PlotDarkPalette.h"
#include "ui/WindowCapture.h"
#include "ui/fitting/CalibrationPlot.h"

#include <QDir>
#include <QSignalSpy>
#include <QtTest>
#include <qwt_plot.h>
#include <qwt_plot_curve.h>
#include <qwt_plot_picker.h>
#include <qwt_scale_widget.h>
#include <qwt_symbol.h>
#include <qwt_text.h>

using namespace sare;

namespace {

// A stoop's worth of pairs on strain = (300 - p) / 4.5, so the cubic fits with R² ~ 1.
void stoop(std::vector<double> &pressure, std::vector<double> &strain)
{
    for (int i = 0; i <= 80; ++i) {
        const double p = 300.0 - i;
        pressure.push_back(p);
        strain.push_back((300.0 - p) / 4.5 + ((i % 2) ? 0.05 : -0.05));
    }
}

model::SksCalibration fitted(const std::vector<double> &pressure, const std::vector<double> &strain)
{
    QVector<model::SksCalibrationSample> samples;
    for (std::size_t i = 0; i < pressure.size(); ++i)
        samples.append({pressure[i], strain[i]});
    const model::SksCalibrationResult fit = model::fitSksCalibration(samples);
    return fit.calibration;
}

} // namespace

class TestCalibrationPlot : public QObject {
    Q_OBJECT
private slots:
    void testSamplesAndTheHint()
    {
        ui::CalibrationPlot plot;
        plot.replot();
        QVERIFY(plot.hintShown());
        QCOMPARE(plot.sampleCount(), 0);
        std::vector<double> p, s;
        stoop(p, s);
        plot.addSamples(p, s);
        plot.addSamples({250.0, 251.0, 252.0}, {11.0}); // bad input: lengths differ, only whole pairs count
        QCOMPARE(plot.sampleCount(), int(p.size()) + 1);
        // Capture order kept (pressure falls through the stoop), not sorted by pressure.
        QCOMPARE(plot.samples()->sample(0), QPointF(300.0, s[0]));
        QCOMPARE(plot.samples()->sample(1).x(), 299.0);
        QCOMPARE(plot.samples()->sample(int(p.size())), QPointF(250.0, 11.0));
        plot.replot();
        QVERIFY(!plot.hintShown());
        // The axes take in every dot, with room around them.
        const QwtInterval x = plot.plot()->axisInterval(QwtAxis::XBottom);
        const QwtInterval y = plot.plot()->axisInterval(QwtAxis::YLeft);
        QVERIFY(x.minValue() < 220.0 && x.maxValue() > 300.0);
        QVERIFY(y.minValue() <= -2.0 && y.maxValue() > s.back());
        plot.clear();
        QCOMPARE(plot.sampleCount(), 0);
        plot.replot();
        QVERIFY(plot.hintShown());
    }

    void testCurveAcceptedRefusedAndInvalid()
    {
        ui::CalibrationPlot plot;
        std::vector<double> p, s;
        stoop(p, s);
        const model::SksCalibration cal = fitted(p, s);
        QVERIFY(cal.isValid());
        plot.setCurve(cal, true);
        QCOMPARE(plot.curvePointCount(), 121);
        QCOMPARE(plot.curve()->sample(0).x(), cal.minPressureKpa());
        QCOMPARE(plot.curve()->sample(120).x(), cal.maxPressureKpa());
        QCOMPARE(plot.curve()->sample(60).y(), cal.strainPctAt(plot.curve()->sample(60).x()));
        QCOMPARE(plot.rSquaredText(), QStringLiteral("R² = %1").arg(cal.rSquared(), 0, 'f', 4));
        QCOMPARE(plot.curve()->pen().style(), Qt::SolidLine);
        const QColor accepted = plot.curve()->pen().color();

        plot.setCurve(cal, false);
        QVERIFY(plot.rSquaredText().endsWith(QStringLiteral("(refused)")));
        QCOMPARE(plot.curve()->pen().style(), Qt::DashLine);
        QVERIFY(plot.curve()->pen().color() != accepted);

        plot.setCurve(model::SksCalibration(), true); // bad input: nothing fitted
        QCOMPARE(plot.curvePointCount(), 0);
        QVERIFY(plot.rSquaredText().isEmpty());
        plot.setCurve(cal, true);
        plot.clearCurve();
        QCOMPARE(plot.curvePointCount(), 0);
        QVERIFY(plot.rSquaredText().isEmpty());
    }

    // A mouse move over the canvas goes through the picker's own event filter.
    void testPickerShowsPressureAndStrainUnderTheCursor()
    {
        ui::CalibrationPlot plot;
        std::vector<double> p, s;
        stoop(p, s);
        plot.addSamples(p, s);
        plot.replot();
        plot.resize(640, 480);
        plot.show();
        QVERIFY(QTest::qWaitForWindowExposed(&plot));
        QwtPlot *qwt = plot.plot();
        const QPoint at(int(qwt->transform(QwtAxis::XBottom, 250.0)),
                        int(qwt->transform(QwtAxis::YLeft, 10.0)));
        QSignalSpy moved(plot.picker(), qOverload<const QPointF &>(&QwtPlotPicker::moved));
        QWidget *canvas = qwt->canvas();
        QVERIFY(canvas->hasMouseTracking()); // moves arrive without a button held
        // The first move starts the tracking (appended), the next one is a move.
        for (const QPoint pos : {at - QPoint(7, 5), at}) {
            QMouseEvent move(QEvent::MouseMove, QPointF(pos), canvas->mapToGlobal(QPointF(pos)), Qt::NoButton,
                             Qt::NoButton, Qt::NoModifier);
            QCoreApplication::sendEvent(canvas, &move);
        }
        QVERIFY(moved.count() >= 1);
        const QPointF value = moved.last().at(0).toPointF();
        QVERIFY(std::abs(value.x() - 250.0) < 0.5);
        QVERIFY(std::abs(value.y() - 10.0) < 0.2);
        const QString text = static_cast<QwtPicker *>(plot.picker())->trackerText(at).text();
        QCOMPARE(text, ui::CalibrationPlot::valueText(value));
        // The tracker as a user sees it, beside the other GUI tests' screenshots.
        const QString shots = QCoreApplication::applicationDirPath() + QStringLiteral("/screenshots");
        QVERIFY(QDir().mkpath(shots));
        const QString error =
            ui::captureWidgetToPng(&plot, shots + QStringLiteral("/calibrationplot-picker-640x480.png"));
        QVERIFY2(error.isEmpty(), qPrintable(error));
        QVERIFY2(text.contains(QStringLiteral(" kPa, ")) && text.endsWith(QStringLiteral(" %")),
                 qPrintable(text));
        QCOMPARE(ui::CalibrationPlot::valueText(QPointF(251.26, 9.84)), QStringLiteral("251.3 kPa, 9.8 %"));
    }

    void testFollowsThePaletteAndFont()
    {
        ui::CalibrationPlot plot;
        std::vector<double> p, s;
        stoop(p, s);
        plot.addSamples(p, s);
        plot.setCurve(fitted(p, s), true);
        plot.replot();
        const QColor lightDot = plot.samples()->symbol()->brush().color();
        const QPalette dark = test::darkPlotPalette();
        plot.setPalette(dark);
        plot.resize(640, 480);
        plot.show();
        QVERIFY(QTest::qWaitForWindowExposed(&plot));
        QCOMPARE(plot.plot()->canvasBackground().color(), dark.color(QPalette::Base));
        // The dots lighter on a dark base, so they stand out from it.
        QVERIFY(plot.samples()->symbol()->brush().color().lightness() > lightDot.lightness() + 40);
        const double base = test::colourShare(plot.plot()->canvas(), dark.color(QPalette::Base));
        QVERIFY2(base > 0.75, qPrintable(QString::number(base)));
        QCOMPARE(plot.plot()->axisWidget(QwtAxis::XBottom)->palette().color(QPalette::Text),
                 dark.color(QPalette::Text));
        const QString shots = QCoreApplication::applicationDirPath() + QStringLiteral("/screenshots");
        QVERIFY(QDir().mkpath(shots));
        QVERIFY(ui::captureWidgetToPng(&plot, shots + QStringLiteral("/calibrationplot-dark-640x480.png"))
                    .isEmpty());

        QFont big = plot.font();
        big.setPointSizeF(17.0);
        plot.setFont(big);
        QwtScaleWidget *x = plot.plot()->axisWidget(QwtAxis::XBottom);
        QCOMPARE(x->font().pointSizeF(), 17.0);
        QCOMPARE(x->title().font().pointSizeF(), 17.0);
        QVERIFY(!x->title().font().bold());
        QCOMPARE(plot.plot()->axisWidget(QwtAxis::YLeft)->font().pointSizeF(), 17.0);
    }
};

QTEST_MAIN(TestCalibrationPlot)
#include "tst_calibrationplot.moc"
