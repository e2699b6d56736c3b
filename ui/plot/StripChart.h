#pragma once
// A scrolling time plot of a few live signals sharing one y axis: the last
// windowS seconds, newest at the right. The only place that knows the
// plotting library for live views (DESIGN §3: keep plots behind ui/plot/).

#include <QString>
#include <QWidget>
#include <vector>

class QCustomPlot;
class QCPGraph;
class QCPItemStraightLine;
class QCPItemText;

namespace sare::ui {

struct SeriesPoint {
    double timeS;
    double value;
};

class StripChart : public QWidget {
    Q_OBJECT
public:
    explicit StripChart(const QString &yLabel, QWidget *parent = nullptr);

    // Returns the series index.
    int addSeries(const QString &name, const QColor &color);
    void setWindowSeconds(double seconds);
    double windowSeconds() const { return m_windowS; }
    // Fixed y range; without it the axis follows the data in view.
    void setValueRange(double lower, double upper);
    // Horizontal reference line (e.g. the activation threshold); NaN hides it.
    void setReferenceLine(double value, const QString &label);

    void append(int series, const std::vector<SeriesPoint> &points);
    // Drops points older than the window and redraws; call from a refresh timer.
    void refresh();
    void clear();

    int pointCount(int series) const;
    double lastValue(int series) const;

private:
    QCustomPlot *m_plot = nullptr;
    std::vector<QCPGraph *> m_graphs;
    QCPItemStraightLine *m_reference = nullptr;
    QCPItemText *m_referenceLabel = nullptr;
    double m_windowS = 10.0;
    double m_latestS = 0.0;
    bool m_fixedRange = false;
};

} // namespace sare::ui
