#pragma once
// The Reports screen's "Fatigue" tab (docs/reports.md, "Fatigue"): the PDF's Figure 4 (MDF per
// lift, unloaded and loaded, assisted and unassisted; FatigueFigure) painted on screen, and its
// two tables, the MDF slope per subject and scenario and the group's paired comparison.

#include "core/report/TrialResult.h"
#include "ui/report/FatigueTables.h"

#include <QWidget>

class QLabel;

namespace sare::ui {

class ReportTableModel;

// The fatigue figure on screen, drawn by the PDF's painter at the screen's resolution.
class FatigueFigureView : public QWidget {
    Q_OBJECT
public:
    explicit FatigueFigureView(QWidget *parent = nullptr);
    void setCurves(std::vector<report::FatigueCurve> curves);
    const std::vector<report::FatigueCurve> &curves() const { return m_curves; }
    QSize sizeHint() const override { return {720, 260}; }

protected:
    void paintEvent(QPaintEvent *event) override;

private:
    std::vector<report::FatigueCurve> m_curves;
};

class FatiguePanel : public QWidget {
    Q_OBJECT
public:
    explicit FatiguePanel(QWidget *parent = nullptr);

    void setResult(const report::TrialResult &result);

    FatigueFigureView *figure() const { return m_figure; }
    ReportTableModel *slopeModel() const { return m_slopes; }
    ReportTableModel *comparisonModel() const { return m_comparison; }

private:
    FatigueFigureView *m_figure = nullptr;
    ReportTableModel *m_slopes = nullptr;
    ReportTableModel *m_comparison = nullptr;
    QList<QLabel *> m_notes; // in the order of the models
};

} // namespace sare::ui
