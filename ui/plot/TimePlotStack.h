#pragma once
// Several time plots stacked over one shared time axis: every pane's plot
// area starts and ends at the same x (one margin group), only the bottom pane
// carries tick labels and the "time (s)" label, and one call sets the time
// range of all. A pane has a value axis on the left and, optionally, one of
// its own on the right (% and ° never share an axis). Horizontal levels mark
// thresholds, a band pane shows labelled intervals (the controller state),
// and a vertical cursor follows the mouse. Drawn by one QCustomPlot, so a
// frame is one replot (DESIGN §3: the plotting library stays behind ui/plot/).

#include "devices/LiveSignalBuffer.h"

#include <QColor>
#include <QHash>
#include <QString>
#include <QWidget>
#include <span>
#include <vector>

class QCustomPlot;
class QCPAxis;
class QCPAxisRect;
class QCPGraph;
class QCPItemRect;
class QCPItemStraightLine;
class QCPItemText;
class QCPMarginGroup;

namespace sare::ui {

struct BandSegment {
    double t0S = 0.0;
    double t1S = 0.0;
    QColor color;
    QString text;
};

class TimePlotStack : public QWidget {
    Q_OBJECT
public:
    enum class Side { Left, Right };

    explicit TimePlotStack(QWidget *parent = nullptr);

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

    void appendData(int series, std::span<const devices::LiveSample> samples);
    void replaceData(int series, std::span<const devices::LiveSample> samples);
    void removeDataBefore(int series, double timeS);
    int pointCount(int series) const;
    // The value of the newest sample at or before timeS (NaN when there is none).
    double valueAt(int series, double timeS) const;
    void setBand(int pane, const std::vector<BandSegment> &segments);
    int bandSegmentsShown(int pane) const;

    void setTimeRange(double t0S, double t1S);
    double timeFromS() const;
    double timeToS() const;
    // NaN hides the cursor.
    void setCursorTime(double timeS);
    double cursorTime() const { return m_cursorS; }

    // Rescales the value axes to the data in view and replots (once per event loop pass).
    void redraw();
    int replotCount() const { return m_replots; }
    int paneCount() const { return int(m_panes.size()); }
    // Left and right edge of a pane's plot area in widget pixels (aligned panes share both).
    int plotAreaLeft(int pane) const;
    int plotAreaRight(int pane) const;
    QString paneLabel(int pane, Side side) const;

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
        QCPAxisRect *rect = nullptr;
        bool band = false;
        bool hasRight = false;
        bool fixed[2] = {false, false};
        double minSpan[2] = {1.0, 1.0};
        QCPItemStraightLine *cursor = nullptr;
        std::vector<QCPItemRect *> bandRects;
        std::vector<QCPItemText *> bandTexts;
        int bandShown = 0;
        // The axis titles, written level inside the plot's top corners: a rotated label is
        // longer than a short pane is high and runs into its neighbours' (1024x640).
        QString label[2];
        QCPItemText *title[2] = {nullptr, nullptr};
        bool linked = false;
        double linkOffset = 0.0;
        double linkFactor = 1.0;
    };
    struct Series {
        QCPGraph *graph = nullptr;
        int pane = 0;
        Side side = Side::Left;
    };
    struct Level {
        QCPItemStraightLine *line = nullptr;
        QCPItemText *text = nullptr;
        double value = 0.0;
        int pane = 0;
        bool below = false;
    };
    QCPAxis *valueAxis(int pane, Side side) const;
    void rescale(int pane, Side side);
    void applyLook();
    void addTitles(Pane &pane);
    void placeLevelLabels();
    void relabelTimeAxes();
    int textWidth(const QString &text);

    QCustomPlot *m_plot = nullptr;
    QCPMarginGroup *m_margins = nullptr;
    QCPItemRect *m_background = nullptr;
    std::vector<Pane> m_panes;
    std::vector<Series> m_series;
    std::vector<Level> m_levels;
    QHash<QString, int> m_textWidths;
    double m_cursorS;
    int m_replots = 0;
    bool m_settingRange = false;
};

} // namespace sare::ui
