#include "ui/report/PdfPageFlow.h"

#include <QPdfWriter>
#include <QTextOption>

#include <algorithm>
#include <numeric>

namespace sare::report {

namespace {
constexpr double kMarginPt = 50.0;
constexpr double kHeaderPt = 22.0; // running header band inside the top margin
constexpr double kCellPadPt = 3.0;
const QColor kRule(90, 90, 90);
const QColor kShade(242, 244, 247);

QTextOption wrapping(Qt::Alignment align)
{
    QTextOption o(align);
    o.setWrapMode(QTextOption::WrapAtWordBoundaryOrAnywhere);
    return o;
}
} // namespace

PdfPageFlow::PdfPageFlow(QPdfWriter &writer, PageFrame frame) : m_writer(writer), m_frame(std::move(frame))
{
    m_unit = writer.resolution() / 72.0;
    m_painter.begin(&writer);
    m_painter.setRenderHint(QPainter::Antialiasing);
    m_page_rect = QRectF(0, 0, writer.width(), writer.height());
    m_content = m_page_rect.adjusted(pt(kMarginPt), pt(kMarginPt), -pt(kMarginPt), -pt(kMarginPt));
    m_y = m_content.top();
    drawFrame();
}

PdfPageFlow::~PdfPageFlow()
{
    finish();
}

QFont PdfPageFlow::font(double sizePt, bool bold, bool italic) const
{
    QFont f(QStringLiteral("DejaVu Sans"));
    f.setStyleHint(QFont::SansSerif);
    f.setPointSizeF(sizePt);
    f.setBold(bold);
    f.setItalic(italic);
    return f;
}

void PdfPageFlow::finish()
{
    if (m_painter.isActive())
        m_painter.end();
}

void PdfPageFlow::ensure(double deviceUnits)
{
    if (!m_fresh && m_y + deviceUnits > m_content.bottom())
        newPage();
}

void PdfPageFlow::newPage()
{
    m_writer.newPage();
    ++m_page;
    m_y = m_content.top();
    m_fresh = true;
    drawFrame();
}

void PdfPageFlow::drawFrame()
{
    QPainter &p = m_painter;
    p.save();
    p.setPen(QColor(80, 80, 80));
    p.setFont(font(7.5));
    const double top = m_content.top() - pt(kHeaderPt);
    const QRectF header(m_content.left(), top, m_content.width(), pt(12));
    p.drawText(header, Qt::AlignLeft | Qt::AlignVCenter, m_frame.headerLeft);
    p.drawText(header, Qt::AlignRight | Qt::AlignVCenter, m_frame.headerRight);
    p.setPen(QPen(QColor(170, 170, 170), pt(0.5)));
    p.drawLine(QPointF(m_content.left(), top + pt(14)), QPointF(m_content.right(), top + pt(14)));
    const QRectF footer(m_content.left(), m_content.bottom() + pt(14), m_content.width(), pt(12));
    p.setPen(QColor(80, 80, 80));
    p.drawText(footer, Qt::AlignLeft | Qt::AlignVCenter, m_frame.footerLeft);
    const QString number = m_frame.totalPages > 0
                               ? ReportText::tr("Page %1 of %2").arg(m_page).arg(m_frame.totalPages)
                               : ReportText::tr("Page %1").arg(m_page);
    p.drawText(footer, Qt::AlignRight | Qt::AlignVCenter, number);
    p.restore();
}

void PdfPageFlow::title(const QString &text)
{
    m_painter.setFont(font(17, true));
    m_painter.setPen(Qt::black);
    const QRectF r(m_content.left(), m_y, m_content.width(), m_content.height());
    const QRectF used = m_painter.boundingRect(r, text, wrapping(Qt::AlignLeft));
    m_painter.drawText(r, text, wrapping(Qt::AlignLeft));
    m_y += used.height() + pt(8);
    m_fresh = false;
}

void PdfPageFlow::heading(const QString &text, double keepWithNext)
{
    // Measured in the bold face it is drawn in: a title that fits in the regular face may wrap in bold.
    const double h = paragraphHeight(text, 11.5, true) + pt(6);
    ensure(pt(10) + h + keepWithNext);
    if (!m_fresh)
        m_y += pt(10);
    m_painter.setFont(font(11.5, true));
    m_painter.setPen(QColor(20, 50, 90));
    const QRectF r(m_content.left(), m_y, m_content.width(), h);
    m_painter.drawText(r, text, wrapping(Qt::AlignLeft));
    m_y += h;
    m_fresh = false;
}

double PdfPageFlow::paragraphHeight(const QString &text, double sizePt, bool bold)
{
    QPainter &p = m_painter;
    p.save();
    p.setFont(font(sizePt, bold));
    const QRectF r = p.boundingRect(QRectF(0, 0, m_content.width(), m_content.height() * 4), text,
                                    wrapping(Qt::AlignLeft));
    p.restore();
    return r.height();
}

void PdfPageFlow::paragraph(const QString &text, double sizePt, const QColor &color)
{
    if (text.isEmpty())
        return;
    const double h = paragraphHeight(text, sizePt);
    ensure(h);
    m_painter.setFont(font(sizePt));
    m_painter.setPen(color);
    m_painter.drawText(QRectF(m_content.left(), m_y, m_content.width(), h), text, wrapping(Qt::AlignLeft));
    m_y += h + pt(4);
    m_fresh = false;
}

void PdfPageFlow::keyValues(const QList<QStringList> &pairs)
{
    const QFont key = font(9, true);
    const QFont value = font(9);
    double keyWidth = 0.0;
    {
        const QFontMetricsF fm(key, &m_writer);
        for (const QStringList &row : pairs)
            keyWidth = std::max(keyWidth, fm.horizontalAdvance(row.value(0)));
    }
    keyWidth += pt(12);
    const double valueWidth = m_content.width() - keyWidth;
    for (const QStringList &row : pairs) {
        m_painter.setFont(value);
        const QRectF vr = m_painter.boundingRect(QRectF(0, 0, valueWidth, m_content.height()), row.value(1),
                                                 wrapping(Qt::AlignLeft));
        const double h = vr.height() + pt(2);
        ensure(h);
        m_painter.setPen(Qt::black);
        m_painter.setFont(key);
        m_painter.drawText(QRectF(m_content.left(), m_y, keyWidth, h), row.value(0), wrapping(Qt::AlignLeft));
        m_painter.setFont(value);
        m_painter.drawText(QRectF(m_content.left() + keyWidth, m_y, valueWidth, h), row.value(1),
                           wrapping(Qt::AlignLeft));
        m_y += h;
        m_fresh = false;
    }
    m_y += pt(4);
}

QList<double> PdfPageFlow::columnWidths(const ReportTable &table, const QFont &body, const QFont &head) const
{
    const QFontMetricsF fb(body, &m_writer);
    const QFontMetricsF fh(head, &m_writer);
    const int columns = int(table.headers.size());
    QList<double> natural(columns, 0.0);
    for (int c = 0; c < columns; ++c) {
        natural[c] = fh.horizontalAdvance(table.headers[c]);
        for (const QStringList &row : table.rows)
            for (const QString &line : row.value(c).split(QLatin1Char('\n'))) // a cell's widest line
                natural[c] = std::max(natural[c], fb.horizontalAdvance(line));
        natural[c] += 2 * pt(kCellPadPt);
    }
    const double available = m_content.width();
    double total = std::accumulate(natural.begin(), natural.end(), 0.0);
    if (total <= available) {
        // Spread the spare width evenly, so the table spans the text block.
        const double extra = (available - total) / columns;
        for (double &w : natural)
            w += extra;
        return natural;
    }
    // Too wide: the columns wider than their fair share give way (their cells wrap).
    QList<double> widths = natural;
    for (int round = 0; round < columns && total > available; ++round) {
        double fixed = 0.0;
        int flexible = 0;
        const double share = available / columns;
        for (double w : widths) {
            if (w <= share)
                fixed += w;
            else
                ++flexible;
        }
        if (flexible == 0)
            break;
        const double each = (available - fixed) / flexible;
        for (double &w : widths)
            if (w > share)
                w = std::max(each, share);
        total = std::accumulate(widths.begin(), widths.end(), 0.0);
    }
    const double scale = available / total;
    for (double &w : widths)
        w *= scale;
    return widths;
}

double PdfPageFlow::rowHeight(const QStringList &cells, const QList<double> &widths, const QFont &font)
{
    QPainter &p = m_painter;
    p.save();
    p.setFont(font);
    double h = 0.0;
    for (int c = 0; c < widths.size(); ++c) {
        const QRectF r = p.boundingRect(QRectF(0, 0, widths[c] - 2 * pt(kCellPadPt), m_content.height()),
                                        cells.value(c), wrapping(Qt::AlignLeft));
        h = std::max(h, r.height());
    }
    p.restore();
    return h + 2 * pt(kCellPadPt);
}

void PdfPageFlow::drawRow(const QStringList &cells, const QList<double> &widths, const QFont &font,
                          const QList<int> &numeric, double height, bool shaded)
{
    QPainter &p = m_painter;
    if (shaded)
        p.fillRect(QRectF(m_content.left(), m_y, m_content.width(), height), kShade);
    p.setFont(font);
    p.setPen(Qt::black);
    double x = m_content.left();
    for (int c = 0; c < widths.size(); ++c) {
        const QRectF cell(x + pt(kCellPadPt), m_y + pt(kCellPadPt), widths[c] - 2 * pt(kCellPadPt),
                          height - 2 * pt(kCellPadPt));
        const Qt::Alignment align = numeric.contains(c) ? Qt::AlignRight : Qt::AlignLeft;
        p.drawText(cell, cells.value(c), wrapping(align | Qt::AlignTop));
        x += widths[c];
    }
    m_y += height;
}

void PdfPageFlow::table(const ReportTable &table)
{
    if (table.rows.isEmpty()) {
        // No rows: the title and the note say so; an empty grid would only look like lost data.
        if (!table.title.isEmpty())
            heading(table.title, paragraphHeight(table.note, 8.5));
        paragraph(table.note, 8.5);
        return;
    }
    const QFont body = font(8.5);
    const QFont head = font(8.5, true);
    const QList<double> widths = columnWidths(table, body, head);
    const double headerHeight = rowHeight(table.headers, widths, head);
    const double firstRow = table.rows.isEmpty() ? 0.0 : rowHeight(table.rows.first(), widths, body);
    // A short table is kept on one page; a long one starts once its header and first row fit.
    double whole = headerHeight;
    for (const QStringList &row : table.rows)
        whole += rowHeight(row, widths, body);
    const double keep = whole <= m_content.height() * 0.5 ? whole : headerHeight + firstRow;
    if (!table.title.isEmpty())
        heading(table.title, keep);
    const auto drawHeader = [&] {
        m_painter.setPen(QPen(kRule, pt(0.8)));
        m_painter.drawLine(QPointF(m_content.left(), m_y), QPointF(m_content.right(), m_y));
        drawRow(table.headers, widths, head, table.numericColumns, headerHeight, false);
        m_painter.setPen(QPen(kRule, pt(0.5)));
        m_painter.drawLine(QPointF(m_content.left(), m_y), QPointF(m_content.right(), m_y));
        m_fresh = false;
    };
    ensure(keep);
    drawHeader();
    bool shaded = false;
    for (const QStringList &row : table.rows) {
        const double h = rowHeight(row, widths, body);
        if (m_y + h > m_content.bottom()) {
            newPage();
            drawHeader();
        }
        drawRow(row, widths, body, table.numericColumns, h, shaded);
        shaded = !shaded;
    }
    m_painter.setPen(QPen(kRule, pt(0.8)));
    m_painter.drawLine(QPointF(m_content.left(), m_y), QPointF(m_content.right(), m_y));
    m_y += pt(4);
    if (!table.note.isEmpty())
        paragraph(table.note, 7.5, QColor(60, 60, 60));
}

QRectF PdfPageFlow::reserve(double height)
{
    ensure(height);
    const QRectF r(m_content.left(), m_y, m_content.width(), height);
    m_y += height + pt(6); // the caption below keeps clear of the axis labels
    m_fresh = false;
    return r;
}

} // namespace sare::report
