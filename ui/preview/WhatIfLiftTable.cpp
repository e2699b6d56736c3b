#include "ui/preview/WhatIfLiftTable.h"

#include <QHeaderView>

namespace sare::ui {

namespace {

QString secondsAfter(const std::optional<double> &timeS, double startS)
{
    return timeS ? QString::number(*timeS - startS, 'f', 2) : WhatIfLiftTable::tr("never");
}

QString pair(const QString &active, const std::optional<QString> &staged)
{
    return staged ? WhatIfLiftTable::tr("%1 → %2").arg(active, *staged) : active;
}

} // namespace

WhatIfLiftTable::WhatIfLiftTable(QWidget *parent) : QTableWidget(0, ColumnCount, parent)
{
    setObjectName(QStringLiteral("whatIfLiftTable"));
    setHorizontalHeaderLabels(
        {tr("Lift"), tr("Activation (s)"), tr("Release (s)"), tr("Assisting (s)"), tr("Δ (s)")});
    horizontalHeaderItem(Activation)->setToolTip(tr("Seconds after the lift's start: active → staged"));
    horizontalHeaderItem(Release)->setToolTip(tr("Seconds after the lift's start: active → staged"));
    horizontalHeaderItem(Assisting)->setToolTip(tr("Time in Assisting within the lift: active → staged"));
    horizontalHeaderItem(Difference)->setToolTip(tr("Staged minus active time assisting"));
    verticalHeader()->hide();
    // Rows one line high: five lifts fit beside the plot at 1024x640.
    verticalHeader()->setDefaultSectionSize(fontMetrics().height() + 6);
    setEditTriggers(QAbstractItemView::NoEditTriggers);
    setSelectionBehavior(QAbstractItemView::SelectRows);
    setAlternatingRowColors(true);
    setWordWrap(false);
    horizontalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
    horizontalHeader()->setStretchLastSection(true);
}

void WhatIfLiftTable::setOutcome(const WhatIfOutcome &outcome)
{
    setRowCount(int(outcome.lifts.size()));
    int row = 0;
    for (const WhatIfLift &lift : outcome.lifts) {
        const auto staged = [&](auto text) -> std::optional<QString> {
            return lift.staged ? std::optional<QString>(text(*lift.staged)) : std::nullopt;
        };
        const QStringList cells{
            tr("%1 at %2 s").arg(lift.index).arg(lift.startS, 0, 'f', 1),
            pair(secondsAfter(lift.active.activationS, lift.startS), staged([&](const replay::ReplayLift &l) {
                     return secondsAfter(l.activationS, lift.startS);
                 })),
            pair(secondsAfter(lift.active.releaseS, lift.startS),
                 staged([&](const replay::ReplayLift &l) { return secondsAfter(l.releaseS, lift.startS); })),
            pair(QString::number(lift.active.assistingS, 'f', 2),
                 staged([](const replay::ReplayLift &l) { return QString::number(l.assistingS, 'f', 2); })),
            lift.staged ? QString::asprintf("%+.2f", lift.staged->assistingS - lift.active.assistingS)
                        : tr("not replayed")};
        for (int c = 0; c < ColumnCount; ++c) {
            auto *item = new QTableWidgetItem(cells[c]);
            item->setTextAlignment(c == Lift ? Qt::AlignLeft | Qt::AlignVCenter
                                             : Qt::AlignRight | Qt::AlignVCenter);
            setItem(row, c, item);
        }
        ++row;
    }
}

} // namespace sare::ui
