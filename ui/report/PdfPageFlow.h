#pragma once
// Lays a report out on the pages of a QPdfWriter from top to bottom: headings
// kept with what follows, wrapped paragraphs, tables that wrap their cells to
// the page width (never clip) and repeat their header row on a new page,
// figures reserved as rectangles; every page gets the report's running header
// and "Page i of N" in its footer. Coordinates are the writer's device units
// (pt() converts from points) so text is laid out at the printer's resolution.

#include "ui/report/ReportTables.h"

#include <QFont>
#include <QPainter>
#include <QRectF>
#include <QString>

class QPdfWriter;

namespace sare::report {

struct PageFrame {
    QString headerLeft;
    QString headerRight;
    QString footerLeft;
    int totalPages = 0; // 0 while counting (the first pass)
};

class PdfPageFlow {
public:
    PdfPageFlow(QPdfWriter &writer, PageFrame frame);
    ~PdfPageFlow();
    PdfPageFlow(const PdfPageFlow &) = delete;
    PdfPageFlow &operator=(const PdfPageFlow &) = delete;

    QPainter &painter() { return m_painter; }
    double pt(double points) const { return points * m_unit; }
    QFont font(double sizePt, bool bold = false, bool italic = false) const;
    QRectF content() const { return m_content; }
    double y() const { return m_y; }
    void advance(double deviceUnits) { m_y += deviceUnits; }
    double remaining() const { return m_content.bottom() - m_y; }
    void ensure(double deviceUnits); // a new page when that much does not fit here
    void newPage();
    int pageCount() const { return m_page; }
    void finish();

    void title(const QString &text);
    void heading(const QString &text, double keepWithNext);
    void paragraph(const QString &text, double sizePt = 9.0, const QColor &color = Qt::black);
    double paragraphHeight(const QString &text, double sizePt, bool bold = false);
    void keyValues(const QList<QStringList> &pairs);
    void table(const ReportTable &table);
    QRectF reserve(double height); // a figure's rectangle, full width, at the cursor

private:
    void drawFrame();
    QList<double> columnWidths(const ReportTable &table, const QFont &body, const QFont &head) const;
    double rowHeight(const QStringList &cells, const QList<double> &widths, const QFont &font);
    void drawRow(const QStringList &cells, const QList<double> &widths, const QFont &font,
                 const QList<int> &numeric, double height, bool shaded);

    QPdfWriter &m_writer;
    QPainter m_painter;
    PageFrame m_frame;
    double m_unit = 1.0;
    QRectF m_page_rect;
    QRectF m_content;
    double m_y = 0.0;
    int m_page = 1;
    bool m_fresh = true; // nothing drawn on this page yet
};

} // namespace sare::report
