#pragma once
// The what-if preview's plot (docs/replay.md, docs/architecture.md "Live view"): the recorded SKS
// pressure over the lifts shown (each lift a shaded span), the activation and release thresholds
// of the active set (solid and dashed, in the palette's highlight) and of the staged set (the
// same in orange), and where each set's controller activated (down triangle) and released (up
// triangle) in every lift. The thresholds' values are in the legend, not on the lines: two sets'
// labels a few kPa apart covered each other. Wheel zooms and a drag pans the time axis; the
// cursor reads t and p.

#include "ui/preview/WhatIfComputation.h"

#include <QWidget>
#include <vector>

class QwtPlot;
class QwtPlotCurve;
class QwtPlotGrid;
class QwtPlotMarker;
class QwtPlotTextLabel;
class QwtPlotZoneItem;

namespace sare::ui {

class WhatIfPlot : public QWidget {
    Q_OBJECT
public:
    explicit WhatIfPlot(QWidget *parent = nullptr);

    void setOutcome(const WhatIfOutcome &outcome);
    void clear();
    // Shown in the canvas' middle, axes hidden, while the outcome has no lift.
    void setEmptyText(const QString &text);
    // The legend's names of the two sets ("active", "staged" until told).
    void setSetNames(const QString &reference, const QString &changed);

    QwtPlot *plot() const { return m_plot; }
    // Marks drawn (tests): activations of the active or the staged set.
    int activationMarks(bool staged) const;
    int liftSpans() const { return int(m_spans.size()); }

protected:
    void changeEvent(QEvent *event) override;

private:
    void restyle();
    void showThresholds(const WhatIfThresholds *t, QwtPlotMarker *activation, QwtPlotMarker *release);
    void nameSets(const WhatIfOutcome &outcome);

    QwtPlot *m_plot;
    QwtPlotGrid *m_grid;
    QwtPlotCurve *m_pressure;
    QwtPlotCurve *m_activeActivation, *m_activeRelease, *m_stagedActivation, *m_stagedRelease;
    QwtPlotMarker *m_activeOn, *m_activeOff, *m_stagedOn, *m_stagedOff;
    QwtPlotTextLabel *m_empty;
    std::vector<QwtPlotZoneItem *> m_spans;
    std::vector<QwtPlotMarker *> m_spanLabels;
    QString m_referenceName, m_changedName;
    bool m_built = false;
};

} // namespace sare::ui
