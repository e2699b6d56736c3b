#pragma once
// The check an operator makes before attaching an external EMG file to a
// scenario run: the suit recording's strain (left axis) and the external
// channel's rectified envelope or raw signal (right axis), shifted onto suit time by the
// offset being chosen, over the lifts the runner counted (shaded). When the
// offset is right, the EMG bursts fall inside the shaded lifts. The mouse
// wheel zooms and a drag pans the time axis only.

#include "core/storage/Recording.h"
#include "core/storage/TrialStoreRecords.h"
#include "ui/plot/EmgDisplayTrace.h"

#include <QWidget>

#include <vector>

class QCustomPlot;
class QCPGraph;
class QCPItemRect;
class QCPItemText;

namespace sare::ui {

class EmgAlignmentPlot : public QWidget {
    Q_OBJECT
public:
    explicit EmgAlignmentPlot(QWidget *parent = nullptr);

    // The suit recording's strain, in suit time; nullptr clears it. Shows its whole span.
    void setStrain(const storage::Channel *strain);
    void setLifts(const std::vector<storage::StoredLift> &lifts);
    // The external channel, in its file's time; nullptr clears it.
    void setEmg(const storage::Channel *emg);
    // suit time = external time + offsetS; redraws the EMG.
    void setOffset(double offsetS);
    double offset() const { return m_offsetS; }
    // The raw signal instead of its envelope.
    void setShowRaw(bool raw);
    bool showsRaw() const { return m_showRaw; }

    QCustomPlot *plot() const { return m_plot; }
    QCPGraph *strainGraph() const { return m_strain; }
    QCPGraph *emgGraph() const { return m_emg; }
    int liftAreaCount() const { return int(m_liftAreas.size()); }

private:
    void drawEmg();
    void labelEmg();
    void showAll();

    QCustomPlot *m_plot = nullptr;
    QCPGraph *m_strain = nullptr;
    QCPGraph *m_emg = nullptr;
    std::vector<QCPItemRect *> m_liftAreas;
    std::vector<QCPItemText *> m_liftLabels;
    DisplayTrace m_envelope;
    DisplayTrace m_raw;
    QString m_emgUnit;
    double m_offsetS = 0.0;
    bool m_showRaw = false;
};

} // namespace sare::ui
