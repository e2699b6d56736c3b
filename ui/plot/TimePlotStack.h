#pragma once
// Several time plots stacked over one shared time axis: every pane's plot
// area starts and ends at the same x (fixed value-axis extents), only the
// bottom pane carries tick labels and the time title, and one call sets the
// time range of all. A pane has a value axis on the left and, optionally, one
// of its own on the right (% and ° never share an axis). Horizontal levels
// mark thresholds, a band pane shows labelled intervals (the controller
// state), and a vertical cursor follows the mouse. Each pane is a QwtPlot;
// the wheel zooms and a drag pans the time axis (QwtPlotMagnifier,
// QwtPlotPanner), and a QwtPlotPicker names the time and value under the
// mouse (docs/architecture.md, "Live view").

#include "devices/LiveSignalBuffer.h"

#include <QColor>
#include <QHash>
#include <QString>
#include <QWidget>
#include <cstdint>
#include <functional>
#include <span>
#include <vector>

class QwtPlot;
class QwtPlotCurve;
class QwtPlotMarker;
class QwtPlotTextLabel;
class QwtPlotZoneItem;
class QwtPlotGrid;

namespace sare::ui {

class SampleSeriesData;

struct BandSegment {
    double t0S = 0.0;
    double t1S = 0.0;
    QColor color;
    QString text;
};

// Where a series reads its samples from on every paint, without a copy: window(t0, t1) returns
// the samples with time in [t0, t1] in time order, valid until revision() changes (the live
// history's drain). docs/architecture.md, "Live view".
struct SampleSource {
    std::function<std::span<const devices::LiveSample>(double t0S, double t1S)> window;
    std::function<std::uint64_t()> revision;
};

class TimePlotStack : public QWidget {
    Q_OBJECT
public:
    enum class Side { Left, Right };

    explicit TimePlotStack(QWidget *parent = nullptr);
    ~TimePlotStack() override;

    // Returns the pane index. rightLabel empty: no right value axis.
    int addPane(const QString &leftLabel, const QString &rightLabel = {}, int stretch = 4);
    // A thin pane of labelled intervals under the plots; returns its pane index.
    int addBandPane(const QString &label);
    // Returns the series id.
    int addSeries(int pane, Side side, const QString &name, const QColor &color,
                  Qt::PenStyle style = Qt::SolidLine);
    // Fixed value range; otherwise the axis follows the data in view, never narrower than minSpan.
    void setValueRange(int pane, Side side, double lower, double upper);
    void setMinimumSpan(int pane, Side side, double span);
    // The right axis reads offset + factor × the left one: one signal in two units (strain in %,
    // flexion in °), drawn once instead of twice on top of itself.
    void linkRightAxis(int pane, double offset, double factor);
    // A labelled horizontal line (a threshold); returns its id. setLevel(NaN) hides it.
    // below: the label sits under the line (two close levels keep their labels apart).
    int addLevel(int pane, const QString &label, const QColor &color, Qt::PenStyle style, bool below = false);
    void setLevel(int level, double value, const QString &label);
    double levelValue(int level) const;
    bool isLevelShown(int level) const;

    // A series either reads a source (the live history: nothing is copied) or holds its own
    // samples (appendData / replaceData / removeDataBefore); setting one replaces the other.
    void setSource(int series, SampleSource source);
    void appendData(int series, std::span<const devices::LiveSample> samples);
    void replaceData(int series, std::span<const devices::LiveSample> samples);
    void removeDataBefore(int series, double timeS);
    // Samples the series holds, or for a source those it reads for the shown time range.
    int pointCount(int series) const;
    // The value of the newest sample at or before timeS (NaN when there is none).
    double valueAt(int series, double timeS) const;
    void setBand(int pane, const std::vector<BandSegment> &segments);
    int bandSegmentsShown(int pane) const;

    void setTimeRange(double t0S, double t1S);
    double timeFromS() const { return m_fromS; }
    double timeToS() const { return m_toS; }
    // NaN hides the cursor.
    void setCursorTime(double timeS);
    double cursorTime() const { return m_cursorS; }

    // Rescales the value axes to the data in view and replots every pane.
    void redraw();
    // Frames painted (the bottom pane's canvas).
    int replotCount() const { return m_replots; }
    // Pane frames drawn by shifting what was drawn and adding the newest strip, and drawn whole
    // (ScrollingCanvas); a following view should be nearly all of the first kind.
    int scrolledFrames() const;
    int wholeFrames() const;
    // Everything drawn is drawn again at the next frame (what was shown changed in the past).
    void invalidateCanvases();
    int paneCount() const { return int(m_panes.size()); }
    // A pane's plot area (its canvas) in this widget's pixels; aligned panes share left and right.
    int plotAreaLeft(int pane) const;
    int plotAreaRight(int pane) const;
    QRect plotArea(int pane) const;
    // The canvas widget of a pane: where the mouse zooms, pans and points.
    QWidget *canvas(int pane) const;
    QString paneLabel(int pane, Side side) const;
    // The value axis's range, and where a value lands on the pane's canvas (y in canvas pixels).
    double valueLower(int pane, Side side) const;
    double valueUpper(int pane, Side side) const;
    double valueToCanvasY(int pane, Side side, double value) const;
    double canvasXToTime(int pane, double x) const;

Q_SIGNALS:
    // The operator dragged or zoomed the time axis.
    void timeRangeChangedByUser(double t0S, double t1S);
    // The mouse moved over the plots (NaN when it left them).
    void cursorMoved(double timeS);

protected:
    void changeEvent(QEvent *event) override;
    bool eventFilter(QObject *watched, QEvent *event) override;

private:
    struct Pane {
        QwtPlot *plot = nullptr;
        bool band = false;
        bool hasRight = false;
        bool fixed[2] = {false, false};
        // The value axes' ranges as set: Qwt divides a scale only at the next replot.
        double lower[2] = {0.0, 0.0};
        double upper[2] = {1000.0, 1000.0};
        double minSpan[2] = {1.0, 1.0};
        QwtPlotMarker *cursor = nullptr;
        QwtPlotGrid *grid = nullptr;
        std::vector<QwtPlotZoneItem *> bandZones;
        std::vector<QwtPlotMarker *> bandTexts;
        int bandShown = 0;
        std::vector<BandSegment> bandSegments; // as last set
        // The axis titles, written level inside the plot's top left corner: a rotated label is
        // longer than a short pane is high and runs into its neighbours' (1024x640).
        QString label[2];
        QwtPlotTextLabel *title = nullptr;
        bool linked = false;
        double linkOffset = 0.0;
        double linkFactor = 1.0;
    };
    struct Series {
        QwtPlotCurve *curve = nullptr;
        SampleSeriesData *data = nullptr; // owned by the curve
        int pane = 0;
        Side side = Side::Left;
    };
    struct Level {
        QwtPlotMarker *line = nullptr;
        QwtPlotMarker *text = nullptr;
        double value = 0.0;
        int pane = 0;
        bool below = false;
    };
    void rescale(int pane, Side side);
    void setValueAxis(Pane &pane, Side side, double lower, double upper);
    void setPaneTimeRange(Pane &pane);
    void alignCanvases();
    void userChangedTime(int pane);
    void applyLook();
    void addTitle(Pane &pane);
    int titleWidth(const Pane &pane) const;
    void placeLevelLabels();
    void relabelTimeAxes();
    int textWidth(const QString &text);
    bool validSeries(int series) const { return series >= 0 && series < int(m_series.size()); }

    std::vector<Pane> m_panes;
    std::vector<Series> m_series;
    std::vector<Level> m_levels;
    QHash<QString, int> m_textWidths;
    double m_fromS = 0.0;
    double m_toS = 10.0;
    double m_cursorS;
    int m_replots = 0;
    int m_leftExtent = 0;
    int m_rightExtent = 0;
};

} // namespace sare::ui
