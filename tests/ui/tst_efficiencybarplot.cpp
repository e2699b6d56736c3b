// The Reports screen's E bar chart on Qwt, offscreen: this trial's bars with
// their SD as intervals and each subject's dot, the paper's bars beside them,
// the categories named on the axis, the legend above the canvas (never over a
// bar), the picker naming the bar under a real mouse move, and colours and
// fonts that follow the widget (docs/reports.md, "The E bar chart").
#include "tests/ui/PlotDarkPalette.h"
#include "ui/WindowCapture.h"
#include "ui/report/EfficiencyBarPlot.h"

#include <QDir>
#include <QSignalSpy>
#include <QtTest>
#include <qwt_abstract_legend.h>
#include <qwt_plot.h>
#include <qwt_plot_barchart.h>
#include <qwt_plot_curve.h>
#include <qwt_plot_intervalcurve.h>
#include <qwt_plot_picker.h>
#include <qwt_scale_draw.h>
#include <qwt_scale_widget.h>
#include <qwt_symbol.h>
#include <qwt_text.h>

using namespace sare;
using namespace sare::report;

namespace {

std::vector<EfficiencyBar> sampleBars()
{
    const PaperEfficiency paper[] = {PaperReference::peakLoaded, PaperReference::peakUnloaded,
                                     PaperReference::iemgLoaded, PaperReference::iemgUnloaded};
    std::vector<EfficiencyBar> bars;
    for (int i = 0; i < 4; ++i) {
        EfficiencyBar b;
        b.measure = kEfficiencyMeasures[i];
        b.paper = paper[i];
        b.subjects = {0.02 + 0.01 * i, 0.07, 0.10 - 0.01 * i};
        emg::SampleSummary s;
        s.mean = 0.067 - 0.01 * i;
        s.sd = 0.04;
        b.trial = s;
        bars.push_back(b);
    }
    bars[1].trial.reset(); // bad input: a measure without group statistics
    bars[1].subjects.clear();
    return bars;
}

void moveMouse(QWidget *canvas, const QPoint &pos)
{
    QMouseEvent move(QEvent::MouseMove, QPointF(pos), canvas->mapToGlobal(QPointF(pos)), Qt::NoButton,
                     Qt::NoButton, Qt::NoModifier);
    QCoreApplication::sendEvent(canvas, &move);
}

} // namespace

class TestEfficiencyBarPlot : public QObject {
    Q_OBJECT
private slots:
    void testBarsIntervalsAndSubjects()
    {
        ui::EfficiencyBarPlot plot;
        const std::vector<EfficiencyBar> bars = sampleBars();
        plot.setBars(bars, 3);
        QCOMPARE(int(plot.paperBars()->dataSize()), 4);
        QCOMPARE(int(plot.trialBars()->dataSize()), 3); // slot 2 has none
        QCOMPARE(plot.paperBars()->sample(2).y(), 24.2);
        QVERIFY(plot.paperBars()->sample(2).x() > 3.0);
        QCOMPARE(plot.trialBars()->sample(0).y(), 6.7);
        QVERIFY(plot.trialBars()->sample(0).x() < 1.0);
        QVERIFY(plot.trialBars()->sample(1).x() > 2.5); // the measure without statistics is skipped
        // ± SD as intervals on the bars' own x.
        QCOMPARE(int(plot.trialSd()->dataSize()), 3);
        QCOMPARE(plot.trialSd()->sample(0).value, plot.trialBars()->sample(0).x());
        QCOMPARE(plot.trialSd()->sample(0).interval.minValue(), 6.7 - 4.0);
        QCOMPARE(plot.trialSd()->sample(0).interval.maxValue(), 6.7 + 4.0);
        QCOMPARE(int(plot.paperSd()->dataSize()), 4);
        QCOMPARE(plot.paperSd()->sample(0).interval.maxValue(), 32.0 + 15.0);
        QCOMPARE(int(plot.subjectPoints()->dataSize()), 9);
        QCOMPARE(plot.subjectPoints()->sample(0).y(), 2.0);
        QCOMPARE(plot.subjectPoints()->symbol()->style(), QwtSymbol::Ellipse);
        QCOMPARE(plot.trialBars()->title().text(), QStringLiteral("This trial, mean ± SD (n = 3)"));
        // Every value inside the value axis.
        const QwtInterval y = plot.plot()->axisInterval(QwtAxis::YLeft);
        QVERIFY(y.minValue() <= 0.0 && y.maxValue() >= 47.0);

        // The categories on the axis, only at their slots.
        const QwtScaleDraw *x = plot.plot()->axisScaleDraw(QwtAxis::XBottom);
        QCOMPARE(x->label(1.0).text(), ReportText::measureName(kEfficiencyMeasures[0]) + QLatin1Char('\n') +
                                           ReportText::conditionName(kEfficiencyMeasures[0]));
        QCOMPARE(x->label(4.0).text(), ReportText::measureName(kEfficiencyMeasures[3]) + QLatin1Char('\n') +
                                           ReportText::conditionName(kEfficiencyMeasures[3]));
        QVERIFY(x->label(2.5).isEmpty());
        QVERIFY(x->label(5.0).isEmpty());
        const QList<double> ticks = plot.plot()->axisScaleDiv(QwtAxis::XBottom).ticks(QwtScaleDiv::MajorTick);
        QCOMPARE(ticks, QList<double>({1.0, 2.0, 3.0, 4.0}));

        plot.setBars({}, 0); // bad input: nothing to show
        QCOMPARE(int(plot.trialBars()->dataSize()), 0);
        QCOMPARE(int(plot.subjectPoints()->dataSize()), 0);
        QVERIFY(plot.barTextAt(1.0 - 0.18).isEmpty());
    }

    void testPickerNamesTheBarUnderTheCursor()
    {
        ui::EfficiencyBarPlot plot;
        plot.setBars(sampleBars(), 3);
        plot.resize(900, 520);
        plot.show();
        QVERIFY(QTest::qWaitForWindowExposed(&plot));
        QwtPlot *qwt = plot.plot();
        // The legend sits outside the canvas: it never covers a bar.
        QVERIFY(qwt->legend() && qwt->legend()->isVisible());
        QVERIFY(!qwt->legend()->geometry().intersects(qwt->canvas()->geometry()));
        QWidget *canvas = qwt->canvas();
        QVERIFY(canvas->hasMouseTracking());
        const auto pixel = [qwt](double x, double y) {
            return QPoint(int(qwt->transform(QwtAxis::XBottom, x)), int(qwt->transform(QwtAxis::YLeft, y)));
        };
        QSignalSpy moved(plot.picker(), qOverload<const QPointF &>(&QwtPlotPicker::moved));
        moveMouse(canvas, pixel(1.0, 1.0));
        moveMouse(canvas, pixel(1.0 - 0.18, 3.0)); // on this trial's first bar
        QCOMPARE(moved.count(), 1);
        // The tracker as a user sees it, beside the other GUI tests' screenshots.
        const QString shots = QCoreApplication::applicationDirPath() + QStringLiteral("/screenshots");
        QVERIFY(QDir().mkpath(shots));
        const QString error =
            ui::captureWidgetToPng(&plot, shots + QStringLiteral("/efficiencybarplot-picker-900x520.png"));
        QVERIFY2(error.isEmpty(), qPrintable(error));
        QwtPicker *picker = plot.picker();
        QCOMPARE(picker->trackerText(pixel(1.0 - 0.18, 3.0)).text(),
                 QStringLiteral("Peak EMG, %1: this trial 6.7 ± 4.0 % (n = 3)")
                     .arg(ReportText::conditionName(kEfficiencyMeasures[0])));
        QCOMPARE(picker->trackerText(pixel(3.0 + 0.18, 40.0)).text(),
                 QStringLiteral("iEMG, %1: paper 24.2 ± 13.6 %")
                     .arg(ReportText::conditionName(kEfficiencyMeasures[2])));
        QVERIFY(picker->trackerText(pixel(2.0 - 0.18, 3.0)).isEmpty()); // no trial bar in slot 2
        QVERIFY(!picker->trackerText(pixel(2.0 + 0.18, 3.0)).isEmpty());
        QVERIFY(picker->trackerText(pixel(1.5, 3.0)).isEmpty()); // between the slots
    }

    void testFollowsThePaletteAndFont()
    {
        ui::EfficiencyBarPlot plot;
        plot.setBars(sampleBars(), 3);
        const QPalette dark = test::darkPlotPalette();
        plot.setPalette(dark);
        plot.resize(900, 520);
        plot.show();
        QVERIFY(QTest::qWaitForWindowExposed(&plot));
        QCOMPARE(plot.plot()->canvasBackground().color(), dark.color(QPalette::Base));
        // Bars fill part of the canvas; the rest is the palette's base.
        const double base = test::colourShare(plot.plot()->canvas(), dark.color(QPalette::Base));
        QVERIFY2(base > 0.5, qPrintable(QString::number(base)));
        QCOMPARE(plot.subjectPoints()->symbol()->brush().color(), dark.color(QPalette::Base));
        QCOMPARE(plot.subjectPoints()->symbol()->pen().color(), dark.color(QPalette::WindowText));
        QCOMPARE(plot.plot()->axisWidget(QwtAxis::XBottom)->palette().color(QPalette::Text),
                 dark.color(QPalette::Text));
        const QString shots = QCoreApplication::applicationDirPath() + QStringLiteral("/screenshots");
        QVERIFY(QDir().mkpath(shots));
        QVERIFY(ui::captureWidgetToPng(&plot, shots + QStringLiteral("/efficiencybarplot-dark-900x520.png"))
                    .isEmpty());

        QFont big = plot.font();
        big.setPointSizeF(15.0);
        plot.setFont(big);
        QCOMPARE(plot.plot()->axisWidget(QwtAxis::XBottom)->font().pointSizeF(), 15.0);
        QCOMPARE(plot.plot()->axisWidget(QwtAxis::YLeft)->title().font().pointSizeF(), 15.0);
    }
};

QTEST_MAIN(TestEfficiencyBarPlot)
#include "tst_efficiencybarplot.moc"
