#include "ui/screens/PendingChangesPanel.h"

#include "ui/screens/ParameterEditor.h"
#include "ui/widgets/ReservedLines.h"

#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QPushButton>
#include <QTableWidget>
#include <QVBoxLayout>

namespace sare::ui {

PendingChangesPanel::PendingChangesPanel(ParameterEditor &editor, QWidget *parent)
    : QWidget(parent), m_editor(editor), m_title(new QLabel(this)), m_diff(new QTableWidget(this)),
      m_status(new QLabel(this)), m_apply(new QPushButton(tr("Apply"), this)),
      m_revert(new QPushButton(tr("Revert all"), this))
{
    setObjectName(QStringLiteral("pendingPanel"));
    m_title->setObjectName(QStringLiteral("pendingTitle"));
    m_title->setWordWrap(true);
    m_diff->setObjectName(QStringLiteral("diffTable"));
    m_diff->setColumnCount(3);
    m_diff->setHorizontalHeaderLabels({tr("Parameter"), tr("Controller holds"), tr("Staged")});
    m_diff->setEditTriggers(QAbstractItemView::NoEditTriggers);
    m_diff->verticalHeader()->setVisible(false);
    m_diff->horizontalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
    m_diff->horizontalHeader()->setSectionResizeMode(0, QHeaderView::Stretch);
    m_diff->setTextElideMode(Qt::ElideMiddle);
    m_diff->setWordWrap(false);
    m_status->setObjectName(QStringLiteral("applyStatus"));
    m_status->setTextInteractionFlags(Qt::TextSelectableByMouse);
    m_apply->setObjectName(QStringLiteral("applyButton"));
    m_revert->setObjectName(QStringLiteral("revertButton"));
    m_apply->setDefault(false);
    m_apply->setMinimumWidth(m_apply->fontMetrics().horizontalAdvance(tr("Apply 99 changes")) + 24);
    connect(m_apply, &QPushButton::clicked, this, &PendingChangesPanel::applyClicked);
    connect(m_revert, &QPushButton::clicked, &m_editor, &ParameterEditor::revertAll);
    auto *undo = new QPushButton(tr("Undo"), this);
    undo->setObjectName(QStringLiteral("undoButton"));
    auto *redo = new QPushButton(tr("Redo"), this);
    redo->setObjectName(QStringLiteral("redoButton"));
    QUndoStack &stack = m_editor.undoStack();
    connect(undo, &QPushButton::clicked, &stack, &QUndoStack::undo);
    connect(redo, &QPushButton::clicked, &stack, &QUndoStack::redo);
    connect(&stack, &QUndoStack::canUndoChanged, undo, &QPushButton::setEnabled);
    connect(&stack, &QUndoStack::canRedoChanged, redo, &QPushButton::setEnabled);
    connect(&stack, &QUndoStack::undoTextChanged, undo,
            [undo](const QString &text) { undo->setToolTip(tr("Undo %1 (Ctrl+Z)").arg(text)); });
    connect(&stack, &QUndoStack::redoTextChanged, redo,
            [redo](const QString &text) { redo->setToolTip(tr("Redo %1 (Ctrl+Shift+Z)").arg(text)); });
    undo->setEnabled(false);
    redo->setEnabled(false);

    auto *buttons = new QHBoxLayout;
    buttons->addWidget(undo);
    buttons->addWidget(redo);
    buttons->addStretch(1);
    buttons->addWidget(m_revert);
    buttons->addWidget(m_apply);
    // The buttons above the table and the status under it in reserved lines: a status appearing,
    // growing or going shortens the table, never moves a button.
    reserveLines(m_title, 2);
    reserveLines(m_status, 3);
    auto *layout = new QVBoxLayout(this);
    layout->setContentsMargins(0, 0, 0, 0);
    layout->addWidget(m_title);
    layout->addLayout(buttons);
    layout->addWidget(m_diff, 1);
    layout->addWidget(m_status);
    connect(&m_editor, &ParameterEditor::changed, this, &PendingChangesPanel::refresh);
    refresh();
}

void PendingChangesPanel::setApplyAllowed(bool allowed)
{
    m_applyAllowed = allowed;
    refresh();
}

void PendingChangesPanel::showStatus(const QString &text, bool isError)
{
    m_showingProblems = false;
    m_status->setText(text);
    m_status->setStyleSheet(isError ? QStringLiteral("color: #c62828;") : QStringLiteral("color: #2e7d32;"));
}

void PendingChangesPanel::refresh()
{
    const QList<control::ParameterChange> changes = m_editor.changes().diff();
    const auto &metadata = m_editor.metadata();
    m_diff->setRowCount(int(changes.size()));
    for (int i = 0; i < changes.size(); ++i) {
        const control::ParameterChange &c = changes[i];
        const QStringList cells{c.requiresDisarmed ? c.name + QStringLiteral(" *") : c.name,
                                metadata.formatValue(c.key, c.oldValue),
                                metadata.formatValue(c.key, c.newValue)};
        for (int col = 0; col < cells.size(); ++col) {
            auto *item = new QTableWidgetItem(cells[col]);
            item->setToolTip(c.key);
            m_diff->setItem(i, col, item);
        }
    }
    m_title->setText(changes.isEmpty()
                         ? tr("<b>Pending changes:</b> none; the table shows what the controller holds")
                         : tr("<b>Pending changes (%1)</b>, not yet on the controller (* needs it disarmed):")
                               .arg(changes.size()));
    m_apply->setText(changes.isEmpty()     ? tr("Apply")
                     : changes.size() == 1 ? tr("Apply 1 change")
                                           : tr("Apply %1 changes").arg(changes.size()));
    m_revert->setEnabled(!m_editor.changes().isEmpty());
    const QStringList problems = m_editor.problems();
    if (!changes.isEmpty() && !problems.isEmpty()) {
        showStatus(tr("Cannot apply yet:\n%1").arg(problems.join(QLatin1Char('\n'))), true);
        m_showingProblems = true;
    } else if (m_showingProblems) {
        showStatus(QString(), false); // fixed: the old reasons no longer hold
    }
    m_apply->setEnabled(m_applyAllowed && !changes.isEmpty());
}

} // namespace sare::ui
