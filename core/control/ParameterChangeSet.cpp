#include "core/control/ParameterChangeSet.h"

#include "core/control/AssistController.h"

#include <utility>

namespace sare::control {

namespace {

// An incomplete active set (never produced by apply) falls back to the built-in defaults.
ControllerSettings settingsOrDefaults(const ParameterValues &values)
{
    try {
        return ControllerParameters::toSettings(values);
    } catch (const ParameterError &) {
        return ControllerSettings{};
    }
}

} // namespace

ParameterChangeSet::ParameterChangeSet(ControllerParameters metadata, ParameterValues active)
    : m_metadata(std::move(metadata)), m_active(std::move(active))
{
}

std::optional<QString> ParameterChangeSet::stage(const QString &key, double value)
{
    if (!m_metadata.find(key))
        return QStringLiteral("unknown parameter '%1'").arg(key);
    m_staged.insert(key, value);
    return m_metadata.validateValue(key, value);
}

void ParameterChangeSet::unstage(const QString &key)
{
    m_staged.remove(key);
}

ParameterValues ParameterChangeSet::proposed() const
{
    ParameterValues values = m_active;
    for (auto it = m_staged.cbegin(); it != m_staged.cend(); ++it)
        values.insert(it.key(), it.value());
    return values;
}

QStringList ParameterChangeSet::validate(const SubjectContext &subject) const
{
    return m_metadata.validate(proposed(), subject);
}

QList<ParameterChange> ParameterChangeSet::diff() const
{
    QList<ParameterChange> changes;
    for (const ParameterInfo &info : m_metadata.parameters()) {
        const auto staged = m_staged.constFind(info.key);
        if (staged == m_staged.cend())
            continue;
        const auto active = m_active.constFind(info.key);
        // Bit-exact comparison: a value re-entered unchanged is not a change.
        if (active != m_active.cend() && active.value() == staged.value())
            continue;
        const double oldValue = active != m_active.cend() ? active.value() : info.defaultValue;
        changes.append(ParameterChange{info.key, info.name, oldValue, staged.value(), info.unit,
                                       info.requiresDisarmed, info.role});
    }
    return changes;
}

ApplyResult ParameterChangeSet::apply(const Actor &who, ControllerState state, const QDateTime &when,
                                      const SubjectContext &subject)
{
    ApplyResult result;
    result.values = m_active;
    const QList<ParameterChange> changes = diff();
    result.errors = validate(subject);
    for (const ParameterChange &change : changes) {
        if (!mayChange(who.role, change.role))
            result.errors << QStringLiteral("%1: changing it needs the %2 role (%3 has the %4 role)")
                                 .arg(change.key, QLatin1String(toString(change.role)), who.name,
                                      QLatin1String(toString(who.role)));
        if (change.requiresDisarmed && state != ControllerState::Disarmed)
            result.errors << QStringLiteral(
                                 "%1: can only be changed while the controller is disarmed (it is %2)")
                                 .arg(change.key, QLatin1String(toString(state)));
        result.requiresDisarmed = result.requiresDisarmed || change.requiresDisarmed;
    }
    if (!result.errors.isEmpty()) {
        result.settings = settingsOrDefaults(m_active);
        return result;
    }
    for (const ParameterChange &change : changes)
        result.audit.push_back(ParameterAuditEntry{who.name, who.role, when, change.key, change.oldValue,
                                                   change.newValue, change.unit});
    m_active = proposed();
    m_staged.clear();
    result.applied = true;
    result.values = m_active;
    result.settings = ControllerParameters::toSettings(m_active);
    return result;
}

ApplyResult ParameterChangeSet::applyTo(AssistController &controller, const Actor &who, const QDateTime &when,
                                        const SubjectContext &subject)
{
    const ParameterValues before = m_active;
    const ParameterValues staged = m_staged;
    ApplyResult result = apply(who, controller.state(), when, subject);
    if (result.applied && !controller.applySettings(result.settings).applied) {
        // The controller's own rule (SettingsFields.h) is stricter than the metadata's: stay atomic.
        m_active = before;
        m_staged = staged;
        result.applied = false;
        result.audit.clear();
        result.values = before;
        result.settings = settingsOrDefaults(before);
        result.errors << QStringLiteral("the controller refused the settings in state %1")
                             .arg(QLatin1String(toString(controller.state())));
    }
    return result;
}

} // namespace sare::control
