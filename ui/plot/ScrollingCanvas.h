#pragma once
// A QwtPlotCanvas that paints only what is new while the time axis scrolls
// (docs/architecture.md, "Live view"). The plot's scrolling layer (grid,
// zones, curves, level lines: items below kOverlayZ) is kept in an image;
// when the next frame shows the same span moved on by a few pixels, the image
// is shifted and only the strip where new samples arrived (from shortly before
// the newest one drawn last time to the right edge) is drawn again from the data. Anything else (another
// size, value range or span, a jump back, invalidate()) repaints the layer whole. The overlay (titles,
// labels, the cursor: items at kOverlayZ and above) is drawn over the image every frame, so it never moves
// with the traces.

#include <QImage>
#include <qwt_plot_canvas.h>

namespace sare::ui {

class ScrollingCanvas final : public QwtPlotCanvas {
    Q_OBJECT
public:
    static constexpr double kOverlayZ = 40.0;
    // Samples may arrive up to this late (the history drains in batches, each node at its own
    // rate): the strip drawn again reaches this far back, so no late sample is left out.
    static constexpr double kLateS = 0.3;

    explicit ScrollingCanvas(QwtPlot *plot = nullptr);

    // The scrolling layer changed other than by time moving on (a level, new data in the past).
    void invalidate() { m_valid = false; }
    // Frames drawn by shifting the layer, and by drawing it whole.
    int scrolledFrames() const { return m_scrolled; }
    int wholeFrames() const { return m_whole; }

protected:
    void paintEvent(QPaintEvent *event) override;

private:
    struct View {
        QSize size;
        qreal pixelRatio = 1.0;
        double t0S = 0.0;
        double t1S = 0.0;
        double y[4] = {0.0, 0.0, 0.0, 0.0}; // left and right value ranges
    };
    View currentView() const;
    bool canScroll(const View &now, int &shiftPx) const;
    void drawLayer(QPainter &painter, const QRectF &strip, double originS, bool overlay) const;
    // The newest time any curve or zone reaches.
    double newestS() const;

    QImage m_layer;
    View m_layerView;
    double m_layerOriginS = 0.0; // the time at the layer's left edge
    double m_layerNewestS = 0.0; // the newest sample the layer holds
    bool m_valid = false;
    int m_scrolled = 0;
    int m_whole = 0;
};

} // namespace sare::ui
