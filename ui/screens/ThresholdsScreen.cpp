#include "ui/screens/ThresholdsScreen.h"

#include "core/control/ControllerState.h"
#include "core/storage/StudioDatabase.h"
#include "devices/runtime/SuitSession.h"
#include "ui/SuitConnection.h"
#include "ui/SuitStateText.h"
#include "ui/preview/ThresholdsPreviewFeed.h"
#include "ui/preview/WhatIfPreview.h"
#include "ui/screens/AuditTrailView.h"
#include "ui/screens/ParameterEditor.h"
#include "ui/screens/ParameterSetBar.h"
#include "ui/screens/ParameterTableModel.h"
#include "ui/screens/ParameterValueDelegate.h"
#include "ui/screens/PendingChangesPanel.h"
#include "ui/widgets/ReservedLines.h"

#include <QAction>
#include <QCheckBox>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QSplitter>
#include <QTabWidget>
#include <QTableView>
#include <QVBoxLayout>

namespace sare::ui {

ThresholdsScreen::ThresholdsScreen(SuitConnection &connection, storage::StudioDatabase *database,
                                   QWidget *parent)
    : QWidget(parent), m_connection(connection), m_database(database),
      m_editor(new ParameterEditor(control::ControllerParameters::loadBuiltIn(), this)),
      m_model(new ParameterTableModel(*m_editor, this)), m_filter(new ParameterFilterModel(*m_editor, this)),
      m_sets(new ParameterSetBar(*m_editor, database, this)), m_audit(new AuditTrailView(database, this)),
      m_table(new QTableView(this)), m_search(new QLineEdit(this)), m_reason(new QLabel(this)),
      m_description(new QLabel(this)), m_controllerState(new QLabel(this)),
      m_pending(new PendingChangesPanel(*m_editor, this)), m_preview(new WhatIfPreview(this)),
      m_previewFeed(new ThresholdsPreviewFeed(*m_editor, *m_preview, this))
{
    setObjectName(QStringLiteral("thresholdsScreen"));
    m_editor->setActor(control::Actor{tr("unnamed operator"), control::ParameterRole::Operator});

    m_filter->setSourceModel(m_model);
    m_table->setObjectName(QStringLiteral("parameterTable"));
    m_table->setModel(m_filter);
    auto *delegate = new ParameterValueDelegate(*m_editor, this);
    m_table->setItemDelegateForColumn(ParameterTableModel::Value, delegate);
    m_table->setSelectionBehavior(QAbstractItemView::SelectRows);
    m_table->setSelectionMode(QAbstractItemView::SingleSelection);
    m_table->setEditTriggers(QAbstractItemView::DoubleClicked | QAbstractItemView::EditKeyPressed |
                             QAbstractItemView::AnyKeyPressed);
    m_table->verticalHeader()->setVisible(false);
    m_table->setWordWrap(false);
    m_table->horizontalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
    m_table->horizontalHeader()->setSectionResizeMode(ParameterTableModel::Description, QHeaderView::Stretch);
    m_table->setTextElideMode(Qt::ElideRight);

    m_search->setObjectName(QStringLiteral("parameterSearch"));
    m_search->setPlaceholderText(tr("Search parameters"));
    m_search->setClearButtonEnabled(true);
    connect(m_search, &QLineEdit::textChanged, m_filter, &QSortFilterProxyModel::setFilterFixedString);
    m_reason->setObjectName(QStringLiteral("editReason"));
    m_description->setObjectName(QStringLiteral("parameterDescription"));
    m_description->setTextInteractionFlags(Qt::TextSelectableByMouse);
    m_description->setText(tr("Select a parameter to read what it does."));
    m_controllerState->setObjectName(QStringLiteral("controllerStateLabel"));

    connect(delegate, &ParameterValueDelegate::typed, this,
            [this](const QString &key, const QString &text, const QString &reason) {
                double value = 0.0;
                m_editor->checkText(key, text, &value);
                showReason(key, reason.isEmpty() ? std::nullopt : std::optional<QString>(reason), value,
                           tr("OK"));
                // Previewed as typed; a text that could not be staged previews the proposed set.
                m_previewFeed->previewTyped(key,
                                            reason.isEmpty() ? std::optional<double>(value) : std::nullopt);
            });
    connect(delegate, &QAbstractItemDelegate::closeEditor, m_previewFeed,
            [this] { m_previewFeed->previewTyped(QString(), std::nullopt); });
    connect(m_model, &ParameterTableModel::editRequested, this, &ThresholdsScreen::onEditRequested);
    connect(m_table->selectionModel(), &QItemSelectionModel::currentRowChanged, this,
            [this](const QModelIndex &current) {
                const int row = m_filter->mapToSource(current).row();
                const auto &params = m_editor->metadata().parameters();
                // A reason about another parameter no longer answers anything on this row.
                if (!m_reasonKey.isEmpty() &&
                    (row < 0 || row >= params.size() || params[row].key != m_reasonKey)) {
                    m_reason->clear();
                    m_reasonKey.clear();
                }
                if (row >= 0 && row < params.size())
                    m_description->setText(
                        QStringLiteral("<b>%1</b> (%2): %3")
                            .arg(params[row].name, params[row].key, params[row].description));
            });
    connect(m_editor, &ParameterEditor::changed, this, &ThresholdsScreen::updateState);
    connect(m_pending, &PendingChangesPanel::applyClicked, this, [this] {
        QString why;
        if (!apply(&why))
            showStatus(why, true);
    });
    connect(m_sets, &ParameterSetBar::message, this, &ThresholdsScreen::showStatus);

    // Undo and redo for the whole screen, the editor's own undo while it has focus.
    QUndoStack &undo = m_editor->undoStack();
    QAction *undoAction = undo.createUndoAction(this, tr("Undo"));
    undoAction->setShortcuts({QKeySequence::Undo});
    QAction *redoAction = undo.createRedoAction(this, tr("Redo"));
    // Ctrl+Shift+Z and Ctrl+Y on every platform, each once: QKeySequence::Redo already is
    // Ctrl+Shift+Z on most desktops, and one key twice on an action is an ambiguous shortcut.
    QList<QKeySequence> redoKeys = QKeySequence::keyBindings(QKeySequence::Redo);
    for (const QKeySequence &key :
         {QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_Z), QKeySequence(Qt::CTRL | Qt::Key_Y)})
        if (!redoKeys.contains(key))
            redoKeys << key;
    redoAction->setShortcuts(redoKeys);
    for (QAction *a : {undoAction, redoAction}) {
        a->setShortcutContext(Qt::WidgetWithChildrenShortcut);
        addAction(a);
    }
    undoAction->setObjectName(QStringLiteral("undoAction"));
    redoAction->setObjectName(QStringLiteral("redoAction"));

    auto *left = new QWidget(this);
    auto *leftLayout = new QVBoxLayout(left);
    leftLayout->setContentsMargins(0, 0, 0, 0);
    leftLayout->addWidget(m_table, 1);
    leftLayout->addWidget(m_reason);
    leftLayout->addWidget(m_description);
    // Reserved lines: a reason or description of another length never moves the table's end.
    reserveLines(m_reason, 2);
    reserveLines(m_description, 2);

    auto *top = new QSplitter(Qt::Horizontal, this);
    // Which parameters Apply can send depends on the controller's state: said above the pending
    // changes, on a line of its own, so its changing length moves nothing.
    auto *right = new QWidget(this);
    auto *rightLayout = new QVBoxLayout(right);
    rightLayout->setContentsMargins(0, 0, 0, 0);
    reserveLines(m_controllerState, 2);
    rightLayout->addWidget(m_controllerState);
    rightLayout->addWidget(m_pending, 1);
    top->addWidget(left);
    top->addWidget(right);
    top->setStretchFactor(0, 3);
    top->setStretchFactor(1, 1);
    top->setSizes({3000, 1000}); // proportions, scaled to the width when shown
    // The audit trail and the what-if preview of the staged values share the lower part: a plot
    // needs the height, and the splitter lets the operator give it (or collapse it).
    auto *bottom = new QTabWidget(this);
    bottom->setObjectName(QStringLiteral("thresholdsBottomTabs"));
    bottom->addTab(m_audit, tr("Audit trail"));
    bottom->addTab(m_preview, tr("What-if preview"));
    auto *split = new QSplitter(Qt::Vertical, this);
    split->setObjectName(QStringLiteral("thresholdsSplit"));
    split->addWidget(top);
    split->addWidget(bottom);
    // The parameter table is the screen's work: it keeps the larger part.
    split->setStretchFactor(0, 3);
    split->setStretchFactor(1, 2);
    split->setSizes({3000, 2000});

    auto *stagedOnly = new QCheckBox(tr("Staged only"), this);
    stagedOnly->setObjectName(QStringLiteral("stagedOnlyCheck"));
    connect(stagedOnly, &QCheckBox::toggled, m_filter, &ParameterFilterModel::setStagedOnly);
    m_resetDefault = new QPushButton(tr("&Reset to default"), this);
    m_resetDefault->setObjectName(QStringLiteral("resetDefaultButton"));
    connect(m_resetDefault, &QPushButton::clicked, this, &ThresholdsScreen::resetCurrentToDefault);
    // Only with a row to act on: a button that silently does nothing teaches the operator to distrust it.
    const auto followCurrentRow = [this] {
        const QString key = m_table->currentIndex().data(ParameterTableModel::KeyRole).toString();
        const control::ParameterInfo *info = m_editor->metadata().find(key);
        m_resetDefault->setEnabled(info != nullptr);
        m_resetDefault->setToolTip(
            info ? tr("Stage %1's default, %2")
                       .arg(info->name, m_editor->metadata().formatValue(key, info->defaultValue))
                 : tr("Select a parameter in the table to stage its default"));
    };
    connect(m_table->selectionModel(), &QItemSelectionModel::currentChanged, this, followCurrentRow);
    connect(m_filter, &QAbstractItemModel::modelReset, this, followCurrentRow);
    connect(m_filter, &QAbstractItemModel::rowsRemoved, this, followCurrentRow);
    followCurrentRow();
    auto *head = new QHBoxLayout;
    head->addWidget(m_search, 1);
    head->addWidget(stagedOnly);
    head->addWidget(m_resetDefault);
    auto *layout = new QVBoxLayout(this);
    layout->addLayout(head);
    layout->addWidget(m_sets);
    layout->addWidget(split, 1);

    connect(&m_connection, &SuitConnection::sessionOpened, this, &ThresholdsScreen::attach);
    connect(&m_connection, &SuitConnection::sessionClosing, this, &ThresholdsScreen::detach);
    m_editor->setControllerValues(control::ControllerParameters::fromSettings(m_connection.settings()));
    if (m_connection.session())
        attach(m_connection.session());
    updateState();
}

ThresholdsScreen::~ThresholdsScreen() = default;

void ThresholdsScreen::setOperator(const control::Actor &actor)
{
    m_editor->setActor(actor);
    updateState();
}

void ThresholdsScreen::setSubjectContext(const control::SubjectContext &subject)
{
    m_editor->setSubject(subject);
}

void ThresholdsScreen::setWorker(std::optional<qint64> workerId)
{
    m_sets->reloadWorkers();
    m_sets->setWorker(workerId);
}

void ThresholdsScreen::setLiveHistory(LiveHistory *history)
{
    m_previewFeed->setLiveHistory(history);
}

void ThresholdsScreen::showEvent(QShowEvent *event)
{
    QWidget::showEvent(event);
    m_audit->refresh(); // an edit made while the screen was hidden shows at once
    m_sets->reloadWorkers();
}

void ThresholdsScreen::attach(runtime::SuitSession *session)
{
    detach();
    m_session = session;
    connect(session, &runtime::SuitSession::settingsApplied, this, &ThresholdsScreen::onApplied);
    connect(session, &runtime::SuitSession::settingsRefused, this, &ThresholdsScreen::onRefused);
    connect(session, &runtime::SuitSession::controllerStateChanged, this, &ThresholdsScreen::updateState);
    m_editor->setControllerValues(control::ControllerParameters::fromSettings(session->activeSettings()));
    updateState();
}

void ThresholdsScreen::detach()
{
    if (m_session)
        disconnect(m_session, nullptr, this, nullptr);
    m_session = nullptr;
    if (m_pendingRequest)
        showStatus(tr("The connection closed before the controller answered: nothing was applied."), true);
    m_pendingRequest.reset();
    updateState();
}

void ThresholdsScreen::onEditRequested(const QString &key, const QString &text)
{
    double value = 0.0;
    auto reason = m_editor->checkText(key, text, &value);
    if (!reason)
        reason = m_editor->stage(key, value);
    const QString shown = m_editor->metadata().formatValue(key, value);
    showReason(key, reason, value,
               m_editor->isStaged(key) ? tr("staged %1 (not yet on the controller)").arg(shown)
                                       : tr("%1 is what the controller holds; nothing staged").arg(shown));
}

void ThresholdsScreen::showReason(const QString &key, const std::optional<QString> &reason, double value,
                                  const QString &okText)
{
    const control::ParameterInfo *info = m_editor->metadata().find(key);
    const QString name = info ? info->name : key;
    m_reasonKey = key;
    if (!reason) {
        // A value in range may still fail a cross-check: say so now, in amber, and let it be staged
        // (fixing two related values takes two edits); Apply refuses until it passes.
        const QStringList problems = m_editor->crossCheckWith(key, value);
        m_reason->setText(problems.isEmpty() ? tr("%1: %2").arg(name, okText)
                                             : tr("%1: %2, but Apply will refuse until this is fixed: %3")
                                                   .arg(name, okText, problems.join(QStringLiteral("; "))));
        m_reason->setStyleSheet(problems.isEmpty() ? QString() : QStringLiteral("color: #b26a00;"));
        return;
    }
    QString why = *reason; // the editor's reasons start with the parameter's name, said once here
    for (const QString &prefix : {name, key})
        if (why.startsWith(prefix + QStringLiteral(": ")))
            why = why.mid(prefix.size() + 2);
    m_reason->setText(tr("%1 refused: %2").arg(name, why));
    m_reason->setStyleSheet(QStringLiteral("color: #c62828;"));
}

void ThresholdsScreen::resetCurrentToDefault()
{
    const QString key = m_table->currentIndex().data(ParameterTableModel::KeyRole).toString();
    if (const control::ParameterInfo *info = m_editor->metadata().find(key))
        showReason(
            key, m_editor->stage(key, info->defaultValue), info->defaultValue,
            tr("staged its default %1").arg(m_editor->metadata().formatValue(key, info->defaultValue)));
}

void ThresholdsScreen::updateState()
{
    if (!m_session) {
        m_controllerState->setText(tr("Not connected: edits can be staged and saved, not applied"));
    } else {
        const control::ControllerState state = m_session->status().controllerState;
        const QString name = displayName(state).toLower();
        m_controllerState->setText(
            state == control::ControllerState::Disarmed
                ? tr("Controller: %1 (every parameter can be applied)").arg(name)
                : tr("Controller: %1 (parameters that need it disarmed will be refused)").arg(name));
    }
    m_pending->setApplyAllowed(m_session && !m_pendingRequest);
    // The refusal's cause is gone once the controller is disarmed (or gone), or the refused edits are
    // no longer staged: the red line and the marked rows go with it.
    if (!m_refusedKeys.isEmpty()) {
        bool stillStaged = false;
        for (const QString &key : std::as_const(m_refusedKeys))
            stillStaged = stillStaged || m_editor->isStaged(key);
        if (!m_session || !stillStaged ||
            m_session->status().controllerState == control::ControllerState::Disarmed) {
            m_refusedKeys.clear();
            m_model->setRefused({});
            showStatus(QString(), false);
        }
    }
}

void ThresholdsScreen::showStatus(const QString &text, bool isError)
{
    m_pending->showStatus(text, isError);
}

} // namespace sare::ui
