#pragma once
// Staged parameter edits (DESIGN §6): stage values, validate them all, show a
// diff against the active set, then apply atomically — only when every value
// and cross-check passes, the actor's role may change each parameter, and the
// controller state allows it (requiresDisarmed parameters only while Disarmed).
// apply() produces the audit entries as plain structs; storing them in the
// SQLite audit trail (which no one can edit) is the storage layer's job, a
// later issue.

#include "core/control/ControllerParameters.h"
#include "core/control/ControllerState.h"

#include <QDateTime>
#include <vector>

namespace sare::control {

class AssistController;

struct ParameterChange {
    QString key;
    QString name;
    double oldValue = 0.0;
    double newValue = 0.0;
    QString unit;
    bool requiresDisarmed = false;
    ParameterRole role = ParameterRole::Engineer;
};

struct Actor {
    QString name; // who, as the audit trail records it
    ParameterRole role = ParameterRole::Operator;
};

struct ParameterAuditEntry {
    QString who;
    ParameterRole role = ParameterRole::Operator;
    QDateTime when;
    QString key;
    double oldValue = 0.0;
    double newValue = 0.0;
    QString unit;
};

struct ApplyResult {
    bool applied = false;
    QStringList errors;            // why not, one line each, naming the parameter
    ParameterValues values;        // the active set after the call
    ControllerSettings settings;   // the same as typed settings
    bool requiresDisarmed = false; // some applied change needed the controller disarmed
    std::vector<ParameterAuditEntry> audit;
};

class ParameterChangeSet {
public:
    ParameterChangeSet(ControllerParameters metadata, ParameterValues active);

    // Stages a value; returns the value's validation error, if any (an unknown key is not staged).
    std::optional<QString> stage(const QString &key, double value);
    void unstage(const QString &key);
    void clear() { m_staged.clear(); }
    bool isEmpty() const { return m_staged.isEmpty(); }

    const ParameterValues &active() const { return m_active; }
    const ParameterValues &staged() const { return m_staged; }
    ParameterValues proposed() const; // active with the staged values in place

    QStringList validate(const SubjectContext &subject) const;
    // Staged values that differ from the active set, in metadata order.
    QList<ParameterChange> diff() const;

    // On success the proposed set becomes active and the stage is cleared; on refusal nothing changes.
    ApplyResult apply(const Actor &who, ControllerState state, const QDateTime &when,
                      const SubjectContext &subject);
    // Same, checking against and then updating the controller (call on the controller's thread).
    ApplyResult applyTo(AssistController &controller, const Actor &who, const QDateTime &when,
                        const SubjectContext &subject);

private:
    ControllerParameters m_metadata;
    ParameterValues m_active;
    ParameterValues m_staged;
};

} // namespace sare::control
