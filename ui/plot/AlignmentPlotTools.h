#pragma once
// The EMG alignment plot's interaction and axis (docs/trials.md, "Attaching
// external EMG"): time labels with as many decimals as the tick step needs, a
// wheel zoom of the time axis about the cursor, and the readout under the
// cursor.

#include <qwt_plot_magnifier.h>
#include <qwt_plot_picker.h>
#include <qwt_scale_draw.h>

#include <limits>

namespace sare::ui {

// Seconds: "2.5, 3.0, 3.5" at a 0.5 s step, "0, 5, 10" at 5 s, never "-0".
class SecondsScaleDraw : public QwtScaleDraw {
public:
    QwtText label(double value) const override;
};

// QwtPlotMagnifier on the time axis only, zooming about the point under the wheel (as the
// plot did before Qwt: the lift being looked at stays put) rather than the axis' middle.
class TimeAxisMagnifier : public QwtPlotMagnifier {
    Q_OBJECT
public:
    explicit TimeAxisMagnifier(QWidget *canvas);

protected:
    void widgetWheelEvent(QWheelEvent *event) override;
    void rescale(double factor) override;

private:
    double m_anchorPx = std::numeric_limits<double>::quiet_NaN(); // canvas x of the wheel, or NaN
};

// "t s, strain %, EMG unit" at the cursor, on the time axis and both value axes.
class AlignmentPicker : public QwtPlotPicker {
    Q_OBJECT
public:
    explicit AlignmentPicker(QWidget *canvas);
    // The EMG axis' unit; showsEmg false: no EMG part (no channel chosen).
    void setEmg(bool showsEmg, const QString &unit);
    // The readout for a canvas position.
    QString readout(const QPoint &canvasPos) const;

protected:
    QwtText trackerText(const QPoint &canvasPos) const override;

private:
    bool m_showsEmg = false;
    QString m_emgUnit;
};

} // namespace sare::ui
