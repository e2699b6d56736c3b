#include "ui/plot/ScrollingCanvas.h"

#include <QPaintEvent>
#include <QPainter>
#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <qwt_plot.h>
#include <qwt_plot_curve.h>
#include <qwt_plot_zoneitem.h>
#include <qwt_scale_div.h>
#include <qwt_scale_map.h>
#include <qwt_series_data.h>

namespace sare::ui {

ScrollingCanvas::ScrollingCanvas(QwtPlot *plot) : QwtPlotCanvas(plot)
{
    // Every pixel is painted here, from the layer: nothing needs clearing first, and Qwt's own
    // backing store would be a second full copy per frame.
    setPaintAttribute(QwtPlotCanvas::BackingStore, false);
    setAttribute(Qt::WA_OpaquePaintEvent);
}

ScrollingCanvas::View ScrollingCanvas::currentView() const
{
    View v;
    v.size = size();
    v.pixelRatio = devicePixelRatioF();
    const QwtPlot *p = plot();
    v.t0S = p->axisScaleDiv(QwtAxis::XBottom).lowerBound();
    v.t1S = p->axisScaleDiv(QwtAxis::XBottom).upperBound();
    v.y[0] = p->axisScaleDiv(QwtAxis::YLeft).lowerBound();
    v.y[1] = p->axisScaleDiv(QwtAxis::YLeft).upperBound();
    v.y[2] = p->axisScaleDiv(QwtAxis::YRight).lowerBound();
    v.y[3] = p->axisScaleDiv(QwtAxis::YRight).upperBound();
    return v;
}

bool ScrollingCanvas::canScroll(const View &now, int &shiftPx) const
{
    const View &was = m_layerView;
    if (!m_valid || now.size != was.size || now.pixelRatio != was.pixelRatio ||
        !std::equal(std::begin(now.y), std::end(now.y), std::begin(was.y)))
        return false;
    const double span = now.t1S - now.t0S;
    if (!(span > 0.0) || std::abs(span - (was.t1S - was.t0S)) > 1e-9 * span)
        return false; // zoomed: every pixel moves
    // Whole pixels only: the layer's origin then stays within half a pixel of the axis's.
    const double shift = (now.t0S - m_layerOriginS) * now.size.width() / span;
    shiftPx = int(std::lround(shift));
    return shiftPx >= 0 && shiftPx < now.size.width() / 2;
}

void ScrollingCanvas::paintEvent(QPaintEvent *)
{
    const View now = currentView();
    const qreal ratio = now.pixelRatio;
    const double span = std::max(1e-9, now.t1S - now.t0S);
    const double pxPerS = now.size.width() / span;
    int shift = 0;
    if (canScroll(now, shift)) {
        if (shift > 0) { // the layer moves left by whole device pixels, row by row
            const int bytes = int(std::lround(shift * ratio)) * 4;
            for (int y = 0; y < m_layer.height(); ++y) {
                uchar *row = m_layer.scanLine(y);
                std::memmove(row, row + bytes, std::size_t(m_layer.bytesPerLine() - bytes));
            }
            m_layerOriginS += shift / pxPerS;
        }
        // From just before the newest sample drawn last time (the newest 0.3 s may still fill in)
        // to the right edge: in a following view that is the few pixels time moved; in a view
        // that stands still while data arrive inside it (the first seconds, a pause) it is what
        // the new samples cover.
        const double fromX = std::min((m_layerNewestS - kLateS - m_layerOriginS) * pxPerS,
                                      now.size.width() - shift - kLateS * pxPerS);
        const double left = std::clamp(std::floor(fromX) - 2.0, 0.0, double(now.size.width()));
        const QRectF strip(left, 0.0, now.size.width() - left, now.size.height());
        QPainter layer(&m_layer);
        layer.setClipRect(strip);
        drawLayer(layer, strip, m_layerOriginS, false);
        ++m_scrolled;
    } else {
        m_layer = QImage(now.size * ratio, QImage::Format_RGB32);
        m_layer.setDevicePixelRatio(ratio);
        m_layerOriginS = now.t0S;
        QPainter layer(&m_layer);
        drawLayer(layer, QRectF(rect()), m_layerOriginS, false);
        m_valid = true;
        ++m_whole;
    }
    m_layerView = now;
    m_layerNewestS = newestS();
    QPainter painter(this);
    painter.drawImage(QPointF(0.0, 0.0), m_layer);
    drawLayer(painter, QRectF(rect()), now.t0S, true);
}

double ScrollingCanvas::newestS() const
{
    double newest = -std::numeric_limits<double>::infinity();
    for (const QwtPlotItem *item : plot()->itemList()) {
        if (auto *curve = dynamic_cast<const QwtPlotCurve *>(item); curve && curve->dataSize() > 0)
            newest = std::max(newest, curve->sample(curve->dataSize() - 1).x());
        else if (auto *zone = dynamic_cast<const QwtPlotZoneItem *>(item); zone && zone->isVisible())
            newest = std::max(newest, zone->interval().maxValue());
    }
    return newest;
}

void ScrollingCanvas::drawLayer(QPainter &painter, const QRectF &strip, double originS, bool overlay) const
{
    const QwtPlot *p = plot();
    QwtScaleMap maps[QwtAxis::AxisPositions];
    for (int axis = 0; axis < QwtAxis::AxisPositions; ++axis)
        maps[axis] = p->canvasMap(axis);
    const QwtScaleMap &time = maps[QwtAxis::XBottom];
    maps[QwtAxis::XBottom].setScaleInterval(originS, originS + (time.s2() - time.s1()));
    if (!overlay)
        painter.fillRect(strip, p->canvasBackground());
    // Samples from a pixel left of the strip: a steep line's samples that round into the strip's
    // first column lie up to half a pixel before it, and that column was cleared.
    const double fromS = maps[QwtAxis::XBottom].invTransform(strip.left() - 1.5);
    const QRectF whole(rect());
    for (QwtPlotItem *item : p->itemList()) {
        if (!item->isVisible() || (item->z() >= kOverlayZ) != overlay)
            continue;
        const QwtScaleMap &x = maps[item->xAxis()], &y = maps[item->yAxis()];
        painter.save();
        painter.setRenderHint(QPainter::Antialiasing, item->testRenderHint(QwtPlotItem::RenderAntialiased));
        if (auto *curve = dynamic_cast<const QwtPlotCurve *>(item); curve && curve->dataSize() > 0) {
            // From the sample before the strip: the line reaches into it from the left.
            const int after = qwtUpperSampleIndex<QPointF>(
                *curve->data(), fromS, [](double t, const QPointF &s) { return t < s.x(); });
            const int from = std::max(0, (after < 0 ? int(curve->dataSize()) : after) - 1);
            curve->drawSeries(&painter, x, y, whole, from, int(curve->dataSize()) - 1);
        } else {
            item->draw(&painter, x, y, whole);
        }
        painter.restore();
    }
}

} // namespace sare::ui
