#pragma once
// The controller thresholds screen (issue 10; QGroundControl's parameter
// editor is the model): every controller parameter from its metadata in one
// table, edits checked as typed and staged (highlighted), the pending changes
// listed against what the controller holds, Apply through the suit session
// (the controller refuses what needs it disarmed, and the screen says which
// and why), revert, undo/redo, parameter sets per worker, and the audit trail
// of every applied change with its chain's verification state.

#include "core/control/ParameterChangeSet.h"

#include <QSet>
#include <QWidget>
#include <cstdint>
#include <optional>

class QLabel;
class QLineEdit;
class QPushButton;
class QTableView;
class QCheckBox;

namespace sare::runtime {
class SuitSession;
}
namespace sare::storage {
class StudioDatabase;
}

namespace sare::ui {

class SuitConnection;
class ParameterEditor;
class ParameterTableModel;
class ParameterFilterModel;
class ParameterSetBar;
class AuditTrailView;
class PendingChangesPanel;
class LiveHistory;
class WhatIfPreview;
class ThresholdsPreviewFeed;

class ThresholdsScreen : public QWidget {
    Q_OBJECT
public:
    // database may be null: the audit trail is then kept in memory, and the screen says so.
    ThresholdsScreen(SuitConnection &connection, storage::StudioDatabase *database,
                     QWidget *parent = nullptr);
    ~ThresholdsScreen() override;

    // Who the audit trail names and which parameters they may change (the composition root's).
    void setOperator(const control::Actor &actor);
    // The fitted worker's baseline, for the cross-checks (the fitting screen's).
    void setSubjectContext(const control::SubjectContext &subject);
    void setWorker(std::optional<qint64> workerId);
    // The live history whose last lifts the what-if preview replays (the composition root's).
    void setLiveHistory(LiveHistory *history);

    ParameterEditor &editor() { return *m_editor; }
    ParameterSetBar &parameterSets() { return *m_sets; }
    AuditTrailView &auditTrail() { return *m_audit; }
    WhatIfPreview &preview() { return *m_preview; }
    ThresholdsPreviewFeed &previewFeed() { return *m_previewFeed; }

    // The Apply button: sends the proposed set to the controller. False with *why when it is
    // not sent (nothing staged, not connected, a value or cross-check or role refuses it).
    bool apply(QString *why = nullptr);
    bool isWaitingForController() const { return m_pendingRequest.has_value(); }

Q_SIGNALS:
    void changesApplied(int count);
    void changesRefused(const QStringList &keys);

protected:
    void showEvent(QShowEvent *event) override;

private:
    void attach(runtime::SuitSession *session);
    void detach();
    void onEditRequested(const QString &key, const QString &text);
    void onApplied(std::uint32_t requestId, const control::ControllerSettings &settings);
    void onRefused(std::uint32_t requestId, const QStringList &keys);
    void updateState();
    void showStatus(const QString &text, bool isError);
    // The reason under the table: refused (red), OK, or OK but failing a cross-check (amber).
    void showReason(const QString &key, const std::optional<QString> &reason, double value,
                    const QString &okText);
    void resetCurrentToDefault();

    SuitConnection &m_connection;
    storage::StudioDatabase *m_database;
    ParameterEditor *m_editor;
    ParameterTableModel *m_model;
    ParameterFilterModel *m_filter;
    ParameterSetBar *m_sets;
    AuditTrailView *m_audit;
    QTableView *m_table;
    QLineEdit *m_search;
    QLabel *m_reason;
    QLabel *m_description;
    QLabel *m_controllerState;
    QPushButton *m_resetDefault = nullptr;
    PendingChangesPanel *m_pending;
    WhatIfPreview *m_preview;
    ThresholdsPreviewFeed *m_previewFeed;
    runtime::SuitSession *m_session = nullptr;
    std::optional<std::uint32_t> m_pendingRequest;
    QList<control::ParameterChange> m_sentChanges;
    QString m_reasonKey;         // the parameter the reason line speaks of
    QSet<QString> m_refusedKeys; // what the controller's last refusal named, while it holds
};

} // namespace sare::ui
