#pragma once
// The fitting's plot: captured (pressure, reference strain) pairs as dots and
// the fitted SKS cubic (DESIGN §4) as a line, with its R², on Qwt (docs/fitting.md,
// "The review plot"). The only place the fitting screen knows the plotting library.

#include <QPointF>
#include <QVector>
#include <QWidget>
#include <vector>

class QwtPlot;
class QwtPlotCurve;
class QwtPlotGrid;
class QwtPlotLegendItem;
class QwtPlotMarker;
class QwtPlotPicker;
class QwtPlotTextLabel;

namespace sare::model {
class SksCalibration;
}

namespace sare::ui {

class CalibrationPlot : public QWidget {
    Q_OBJECT
public:
    explicit CalibrationPlot(QWidget *parent = nullptr);

    // Adds captured pairs (drawn at the next replot()).
    void addSamples(const std::vector<double> &pressureKpa, const std::vector<double> &strainPct);
    // The fitted curve over its pressure range; accepted=false draws it as refused.
    void setCurve(const model::SksCalibration &calibration, bool accepted);
    void clearCurve();
    void clear();
    void replot();

    int sampleCount() const;
    int curvePointCount() const;
    QString rSquaredText() const;
    bool hintShown() const; // "pairs appear here", while nothing is captured

    QwtPlot *plot() const { return m_plot; }
    const QwtPlotCurve *samples() const { return m_samples; }
    const QwtPlotCurve *curve() const { return m_curve; }
    // Shows "p kPa, s %" under the cursor.
    QwtPlotPicker *picker() const { return m_picker; }
    static QString valueText(const QPointF &pressureStrain);

protected:
    void changeEvent(QEvent *event) override;

private:
    void restyle(); // colours and fonts from this widget's palette and font
    void styleCurve();

    QwtPlot *m_plot = nullptr;
    QwtPlotCurve *m_samples = nullptr;
    QwtPlotCurve *m_curve = nullptr;
    QwtPlotGrid *m_grid = nullptr;
    QwtPlotMarker *m_zeroStrain = nullptr;
    QwtPlotLegendItem *m_legend = nullptr;
    QwtPlotTextLabel *m_rSquared = nullptr;
    QwtPlotTextLabel *m_hint = nullptr;
    QwtPlotPicker *m_picker = nullptr;
    QVector<QPointF> m_points; // the captured pairs, in capture order
    bool m_accepted = true;
};

} // namespace sare::ui
