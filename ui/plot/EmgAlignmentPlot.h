#pragma once
// The check an operator makes before attaching an external EMG file to a
// scenario run: the suit recording's strain (left axis) and the external
// channel's rectified envelope or raw signal (right axis), shifted onto suit time by the
// offset being chosen, over the lifts the runner counted (shaded, labelled). When the
// offset is right, the EMG bursts fall inside the shaded lifts. The mouse
// wheel zooms and a drag pans the time axis only; the values under the cursor
// are shown beside it. Drawn with Qwt (docs/trials.md, "Attaching external EMG").

#include "core/storage/Recording.h"
#include "core/storage/TrialStoreRecords.h"
#include "ui/plot/EmgDisplayTrace.h"

#include <QWidget>

#include <vector>

class QwtPlot;
class QwtPlotCurve;
class QwtPlotGrid;
class QwtPlotMarker;
class QwtPlotPanner;
class QwtPlotZoneItem;

namespace sare::ui {

class AlignmentPicker;
class GappedCurve;
class ShiftedTraceData;
class TimeAxisMagnifier;

class EmgAlignmentPlot : public QWidget {
    Q_OBJECT
public:
    explicit EmgAlignmentPlot(QWidget *parent = nullptr);

    // The suit recording's strain, in suit time; nullptr clears it. Shows its whole span.
    void setStrain(const storage::Channel *strain);
    void setLifts(const std::vector<storage::StoredLift> &lifts);
    // The external channel, in its file's time; nullptr clears it.
    void setEmg(const storage::Channel *emg);
    // suit time = external time + offsetS; redraws the EMG (no copy: the curve reads through it).
    void setOffset(double offsetS);
    double offset() const { return m_offsetS; }
    // The raw signal instead of its envelope.
    void setShowRaw(bool raw);
    bool showsRaw() const { return m_showRaw; }

    QwtPlot *plot() const { return m_plot; }
    QwtPlotCurve *strainGraph() const;
    QwtPlotCurve *emgGraph() const;
    AlignmentPicker *picker() const { return m_picker; }
    int liftAreaCount() const { return int(m_liftAreas.size()); }

protected:
    void changeEvent(QEvent *event) override;

private:
    void drawEmg();
    void labelEmg();
    void showAll();
    void applyLook();

    QwtPlot *m_plot = nullptr;
    GappedCurve *m_strain = nullptr;
    GappedCurve *m_emg = nullptr;
    ShiftedTraceData *m_emgData = nullptr; // the curve's, read through m_offsetS
    QwtPlotGrid *m_grid = nullptr;
    TimeAxisMagnifier *m_magnifier = nullptr;
    QwtPlotPanner *m_panner = nullptr;
    AlignmentPicker *m_picker = nullptr;
    std::vector<QwtPlotZoneItem *> m_liftAreas;
    std::vector<QwtPlotMarker *> m_liftLabels;
    std::vector<bool> m_liftValid; // for the shading's colour, with the palette
    DisplayTrace m_envelope;
    DisplayTrace m_raw;
    QString m_emgUnit;
    double m_strainLow = 0.0;
    double m_strainHigh = -1.0; // below m_strainLow: no strain
    double m_offsetS = 0.0;
    bool m_showRaw = false;
};

} // namespace sare::ui
