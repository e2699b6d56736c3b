#pragma once
// The thresholds screen's editing state without widgets: what the controller
// holds, the staged edits over it (control::ParameterChangeSet), and the undo
// stack of those edits. Every edit is a command, so Ctrl+Z walks back through
// stage, revert and load; an applied change becomes one command whose undo
// stages the previous values again (nothing reaches the controller without
// an explicit Apply).

#include "core/control/ParameterChangeSet.h"

#include <QObject>
#include <QUndoStack>

namespace sare::ui {

class ParameterEditor : public QObject {
    Q_OBJECT
public:
    explicit ParameterEditor(control::ControllerParameters metadata, QObject *parent = nullptr);

    const control::ControllerParameters &metadata() const { return m_metadata; }
    const control::ParameterChangeSet &changes() const { return m_changes; }
    QUndoStack &undoStack() { return m_undo; }

    void setActor(const control::Actor &actor) { m_actor = actor; }
    const control::Actor &actor() const { return m_actor; }
    void setSubject(const control::SubjectContext &subject);
    const control::SubjectContext &subject() const { return m_subject; }

    // Why the operator may not stage this value (not a number, out of range, role), else nullopt.
    std::optional<QString> checkText(const QString &key, const QString &text, double *value) const;
    std::optional<QString> check(const QString &key, double value) const;
    // Stages through the undo stack when check() passes; a value equal to the controller's unstages.
    std::optional<QString> stage(const QString &key, double value);
    // One undo step for many values; those check() refuses are listed in *refused, not staged.
    void stageMany(const control::ParameterValues &values, const QString &description, QStringList *refused);
    void revertAll();

    // What the controller holds now (a new session, a change applied elsewhere). Staged edits
    // stay; those now equal to the controller's value are dropped.
    void setControllerValues(const control::ParameterValues &values);
    // After the controller accepted: the new values become active and the undo history before
    // them is closed by one command whose undo stages the old values again.
    void commitApplied(const control::ParameterValues &active,
                       const QList<control::ParameterChange> &applied);

    // The cross-checks the proposed set would fail with this value in it (staging is still
    // allowed: fixing two related values takes two edits; Apply refuses until they pass).
    QStringList crossCheckWith(const QString &key, double value) const;
    // The proposed set's problems: cross-checks and the actor's role, one line each.
    QStringList problems() const;
    // message with every parameter key in it replaced by that parameter's display name.
    QString withNames(QString message) const;
    bool isStaged(const QString &key) const { return m_changes.staged().contains(key); }

    // For the undo commands: sets or clears one staged value without a command.
    void setStagedDirectly(const QString &key, std::optional<double> value);

Q_SIGNALS:
    void changed();

private:
    control::ControllerParameters m_metadata;
    control::ParameterChangeSet m_changes;
    control::Actor m_actor;
    control::SubjectContext m_subject;
    QUndoStack m_undo;
};

} // namespace sare::ui
