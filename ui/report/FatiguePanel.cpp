#include "ui/report/FatiguePanel.h"

#include "ui/report/FatigueFigure.h"
#include "ui/report/ReportTableModel.h"

#include <QHeaderView>
#include <QLabel>
#include <QPainter>
#include <QSplitter>
#include <QTableView>
#include <QVBoxLayout>

namespace sare::ui {

FatigueFigureView::FatigueFigureView(QWidget *parent) : QWidget(parent)
{
    setObjectName(QStringLiteral("reportsFatigueFigure"));
    setMinimumHeight(200);
    setSizePolicy(QSizePolicy::Expanding, QSizePolicy::Expanding);
}

void FatigueFigureView::setCurves(std::vector<report::FatigueCurve> curves)
{
    m_curves = std::move(curves);
    update();
}

void FatigueFigureView::paintEvent(QPaintEvent *)
{
    QPainter p(this);
    p.setRenderHint(QPainter::Antialiasing);
    p.fillRect(rect(), Qt::white);
    // Points to pixels, so the chart's fonts and lines read as in the PDF.
    const double unit = logicalDpiY() / 72.0;
    report::paintFatigueFigure(p, QRectF(rect()).adjusted(6 * unit, 6 * unit, -6 * unit, -4 * unit), unit,
                               m_curves);
}

FatiguePanel::FatiguePanel(QWidget *parent) : QWidget(parent)
{
    setObjectName(QStringLiteral("reportsFatigue"));
    auto *layout = new QVBoxLayout(this);
    auto *splitter = new QSplitter(Qt::Vertical, this);
    m_figure = new FatigueFigureView(splitter);
    splitter->addWidget(m_figure);
    auto *tables = new QWidget(splitter);
    auto *tableLayout = new QVBoxLayout(tables);
    tableLayout->setContentsMargins(0, 0, 0, 0);
    m_slopes = new ReportTableModel(this);
    m_comparison = new ReportTableModel(this);
    const QList<QPair<ReportTableModel *, QString>> models{
        {m_comparison, QStringLiteral("reportsFatigueComparisonTable")},
        {m_slopes, QStringLiteral("reportsFatigueSlopeTable")}};
    for (const auto &[model, name] : models) {
        auto *view = new QTableView(tables);
        view->setObjectName(name);
        view->setModel(model);
        view->verticalHeader()->hide();
        view->setAlternatingRowColors(true);
        view->setWordWrap(true);
        // Columns as wide as their headers and numbers; the first (what a row is, left-aligned
        // text) takes what is left, so no right-aligned number drifts away from its header.
        view->horizontalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
        view->horizontalHeader()->setStretchLastSection(false);
        connect(model, &QAbstractItemModel::modelReset, view, [view] {
            if (view->model()->columnCount() > 0)
                view->horizontalHeader()->setSectionResizeMode(0, QHeaderView::Stretch);
        });
        view->verticalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
        auto *note = new QLabel(tables);
        note->setWordWrap(true);
        note->setObjectName(name + QStringLiteral("Note"));
        // The group's four rows as tall as they are; the per-run slopes take the rest.
        const bool slopes = model == m_slopes;
        if (!slopes)
            view->setSizeAdjustPolicy(QAbstractScrollArea::AdjustToContents);
        tableLayout->addWidget(view, slopes ? 1 : 0);
        tableLayout->addWidget(note);
        m_notes.append(note);
    }
    splitter->addWidget(tables);
    splitter->setStretchFactor(0, 1);
    splitter->setStretchFactor(1, 2);
    layout->addWidget(splitter);
}

void FatiguePanel::setResult(const report::TrialResult &result)
{
    using report::FatigueText;
    m_figure->setCurves(FatigueText::mdfCurves(result));
    const QList<report::ReportTable> tables{FatigueText::comparisonTable(result),
                                            FatigueText::slopeTable(result)};
    const QList<ReportTableModel *> models{m_comparison, m_slopes};
    for (int i = 0; i < models.size(); ++i) {
        models[i]->setTable(tables[i]);
        m_notes[i]->setText(tables[i].title + QStringLiteral(". ") + tables[i].note);
    }
}

} // namespace sare::ui
