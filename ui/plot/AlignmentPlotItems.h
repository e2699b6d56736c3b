#pragma once
// The EMG alignment plot's data items (docs/trials.md, "Attaching external EMG"):
// a display trace read through an offset, so moving the offset copies nothing,
// and a curve that leaves a gap where a sample is not finite instead of drawing
// through it.

#include "ui/plot/EmgDisplayTrace.h"

#include <qwt_plot_curve.h>
#include <qwt_series_data.h>

#include <utility>
#include <vector>

namespace sare::ui {

// suit time = trace time + offset, added on read. The trace is the plot's and outlives the curve's
// drawing; its times are in order.
class ShiftedTraceData : public QwtSeriesData<QPointF> {
public:
    explicit ShiftedTraceData(const DisplayTrace *trace);
    void setOffset(double offsetS) { m_offsetS = offsetS; }
    double offset() const { return m_offsetS; }
    size_t size() const override { return m_trace->timesS.size(); }
    QPointF sample(size_t i) const override { return {m_trace->timesS[i] + m_offsetS, m_trace->values[i]}; }
    // The values' extent is found once; the times' is shifted on each call.
    QRectF boundingRect() const override;

private:
    const DisplayTrace *m_trace;
    double m_offsetS = 0.0;
    double m_low = 0.0;
    double m_high = -1.0; // below m_low: no finite value
};

// A line through samples in time order: broken where a value is not finite (a gap in the
// recording), and only the samples in view are handed to Qwt's drawing. The finite stretches are
// found when the data is set; a change of the data's values in place needs setData again (an
// offset moves only the times).
class GappedCurve : public QwtPlotCurve {
public:
    explicit GappedCurve(const QString &title) : QwtPlotCurve(title) {}
    void drawSeries(QPainter *painter, const QwtScaleMap &xMap, const QwtScaleMap &yMap,
                    const QRectF &canvasRect, int from, int to) const override;

protected:
    void dataChanged() override;

private:
    std::vector<std::pair<int, int>> m_finiteRuns; // first and last index of each stretch
};

} // namespace sare::ui
