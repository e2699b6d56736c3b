#pragma once
// The Reports screen's bar chart of E (eq. 9) per measure and condition:
// this trial's mean +- SD with each subject's value, and the paper's values
// beside it for reference (Qwt; the same data as the PDF's figure,
// docs/reports.md "The E bar chart").

#include "ui/report/ReportFigureData.h"

#include <QWidget>

class QwtPlot;
class QwtPlotBarChart;
class QwtPlotCurve;
class QwtPlotGrid;
class QwtPlotIntervalCurve;
class QwtPlotPicker;

namespace sare::ui {

class EfficiencyBarPlot : public QWidget {
    Q_OBJECT
public:
    explicit EfficiencyBarPlot(QWidget *parent = nullptr);

    void setBars(const std::vector<report::EfficiencyBar> &bars, int groupSize);

    QwtPlot *plot() const { return m_plot; }
    // Samples (slot -+ offset, E in %): slot i + 1 is bars[i].
    QwtPlotBarChart *trialBars() const { return m_trial; }
    QwtPlotBarChart *paperBars() const { return m_paper; }
    QwtPlotIntervalCurve *trialSd() const { return m_trialSd; }
    QwtPlotIntervalCurve *paperSd() const { return m_paperSd; }
    QwtPlotCurve *subjectPoints() const { return m_subjects; }
    // Names the bar under the cursor and its value.
    QwtPlotPicker *picker() const { return m_picker; }
    // The bar whose column holds x ("Peak EMG, loaded: this trial 6.7 ± 4.0 %"); empty between bars.
    QString barTextAt(double x) const;

protected:
    void changeEvent(QEvent *event) override;

private:
    void restyle();

    std::vector<report::EfficiencyBar> m_bars;
    int m_groupSize = 0;
    QwtPlot *m_plot = nullptr;
    QwtPlotGrid *m_grid = nullptr;
    QwtPlotBarChart *m_trial = nullptr;
    QwtPlotBarChart *m_paper = nullptr;
    QwtPlotIntervalCurve *m_trialSd = nullptr;
    QwtPlotIntervalCurve *m_paperSd = nullptr;
    QwtPlotCurve *m_subjects = nullptr;
    QwtPlotPicker *m_picker = nullptr;
};

} // namespace sare::ui
