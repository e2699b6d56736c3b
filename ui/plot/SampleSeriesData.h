#pragma once
// A QwtPlotCurve's samples, read where they are: either a SampleSource (the
// live history's vectors, nothing copied) or samples the series holds itself.
// Qwt tells the data which time range is on the canvas (setRectOfInterest);
// only the samples in it, plus one beyond each edge so the line reaches the
// border, are handed to the curve. docs/architecture.md, "Live view".

#include "ui/plot/TimePlotStack.h"

#include <qwt_series_data.h>
#include <span>
#include <vector>

namespace sare::ui {

class SampleSeriesData final : public QwtSeriesData<QPointF> {
public:
    SampleSeriesData() = default;

    void setSource(SampleSource source);
    bool hasSource() const { return bool(m_source.window); }
    // The samples the series holds (and no source any more); call changed() after editing.
    std::vector<devices::LiveSample> &held();
    void changed() { m_stale = true; }

    // The time range shown, in seconds.
    void setView(double t0S, double t1S);
    void setRectOfInterest(const QRectF &rect) override;

    size_t size() const override { return inView().size(); }
    QPointF sample(size_t i) const override
    {
        const devices::LiveSample &s = m_inView[i];
        return {s.timeS, s.value};
    }
    QRectF boundingRect() const override;

    // The samples handed to the curve for the current view.
    std::span<const devices::LiveSample> inView() const;
    // Smallest and largest finite value with time in [t0S, t1S]; false when there is none.
    bool valueRange(double t0S, double t1S, double &lower, double &upper) const;
    // The newest sample at or before timeS (NaN when there is none).
    double valueAt(double timeS) const;
    int heldCount() const { return int(m_held.size()); }

private:
    std::span<const devices::LiveSample> span(double t0S, double t1S) const;

    SampleSource m_source;
    std::vector<devices::LiveSample> m_held;
    double m_t0S = 0.0;
    double m_t1S = 0.0;
    mutable std::span<const devices::LiveSample> m_inView;
    mutable std::uint64_t m_revision = 0;
    mutable bool m_stale = true;
};

} // namespace sare::ui
