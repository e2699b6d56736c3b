#include "ui/screens/ParameterEditor.h"

#include <QLocale>
#include <QRegularExpression>
#include <QUndoCommand>
#include <utility>

namespace sare::ui {

namespace {

// Staged state per key before and after the command; nullopt: not staged.
using StagedStates = QMap<QString, std::pair<std::optional<double>, std::optional<double>>>;

class StagedValuesCommand : public QUndoCommand {
public:
    StagedValuesCommand(ParameterEditor &editor, const QString &text, StagedStates states)
        : QUndoCommand(text), m_editor(editor), m_states(std::move(states))
    {
    }
    void undo() override { set(true); }
    void redo() override { set(false); }

private:
    void set(bool before)
    {
        for (auto it = m_states.cbegin(); it != m_states.cend(); ++it)
            m_editor.setStagedDirectly(it.key(), before ? it.value().first : it.value().second);
        Q_EMIT m_editor.changed();
    }
    ParameterEditor &m_editor;
    StagedStates m_states;
};

std::optional<double> stagedValue(const control::ParameterChangeSet &changes, const QString &key)
{
    const auto it = changes.staged().constFind(key);
    if (it == changes.staged().cend())
        return std::nullopt;
    return it.value();
}

} // namespace

ParameterEditor::ParameterEditor(control::ControllerParameters metadata, QObject *parent)
    : QObject(parent), m_metadata(metadata), m_changes(metadata, metadata.defaults())
{
}

void ParameterEditor::setSubject(const control::SubjectContext &subject)
{
    m_subject = subject;
    Q_EMIT changed();
}

std::optional<QString> ParameterEditor::checkText(const QString &key, const QString &text,
                                                  double *value) const
{
    const QString trimmed = text.trimmed();
    bool ok = false;
    double v = QLocale().toDouble(trimmed, &ok);
    if (!ok)
        v = QLocale::c().toDouble(trimmed, &ok);
    if (!ok)
        return trimmed.isEmpty() ? tr("enter a value") : tr("'%1' is not a number").arg(trimmed);
    if (value)
        *value = v;
    return check(key, v);
}

std::optional<QString> ParameterEditor::check(const QString &key, double value) const
{
    const control::ParameterInfo *info = m_metadata.find(key);
    if (!info)
        return tr("unknown parameter '%1'").arg(key);
    if (auto error = m_metadata.validateValue(key, value))
        return withNames(*error);
    if (!control::mayChange(m_actor.role, info->role))
        return tr("%1: changing it needs the %2 role (%3 has the %4 role)")
            .arg(info->name, QLatin1String(control::toString(info->role)), m_actor.name,
                 QLatin1String(control::toString(m_actor.role)));
    return std::nullopt;
}

std::optional<QString> ParameterEditor::stage(const QString &key, double value)
{
    if (auto error = check(key, value))
        return error;
    const std::optional<double> before = stagedValue(m_changes, key);
    const std::optional<double> after =
        m_changes.active().value(key) == value ? std::nullopt : std::optional<double>(value);
    if (before == after)
        return std::nullopt;
    const control::ParameterInfo *info = m_metadata.find(key);
    m_undo.push(
        new StagedValuesCommand(*this, tr("Set %1 to %2").arg(info->name, m_metadata.formatValue(key, value)),
                                {{key, {before, after}}}));
    return std::nullopt;
}

void ParameterEditor::stageMany(const control::ParameterValues &values, const QString &description,
                                QStringList *refused)
{
    StagedStates states;
    for (auto it = values.cbegin(); it != values.cend(); ++it) {
        // A value the controller already holds changes nothing: no role or limit is asked of it
        // (a whole set loaded by a clinician names the engineer's values too, unchanged).
        const bool held =
            m_changes.active().contains(it.key()) && m_changes.active().value(it.key()) == it.value();
        if (auto error = held ? std::nullopt : check(it.key(), it.value())) {
            if (refused)
                *refused << *error;
            continue;
        }
        const std::optional<double> before = stagedValue(m_changes, it.key());
        const std::optional<double> after = held ? std::nullopt : std::optional<double>(it.value());
        if (before != after)
            states.insert(it.key(), {before, after});
    }
    if (!states.isEmpty())
        m_undo.push(new StagedValuesCommand(*this, description, std::move(states)));
}

void ParameterEditor::revertAll()
{
    StagedStates states;
    for (auto it = m_changes.staged().cbegin(); it != m_changes.staged().cend(); ++it)
        states.insert(it.key(), {it.value(), std::nullopt});
    if (!states.isEmpty())
        m_undo.push(new StagedValuesCommand(
            *this,
            states.size() == 1 ? tr("Revert 1 staged edit") : tr("Revert %1 staged edits").arg(states.size()),
            std::move(states)));
}

void ParameterEditor::setControllerValues(const control::ParameterValues &values)
{
    const control::ParameterValues staged = m_changes.staged();
    m_changes = control::ParameterChangeSet(m_metadata, values);
    for (auto it = staged.cbegin(); it != staged.cend(); ++it)
        setStagedDirectly(it.key(), it.value());
    Q_EMIT changed();
}

void ParameterEditor::commitApplied(const control::ParameterValues &active,
                                    const QList<control::ParameterChange> &applied)
{
    const control::ParameterValues staged = m_changes.staged();
    m_changes = control::ParameterChangeSet(m_metadata, active);
    // Edits staged after Apply was pressed stay staged.
    for (auto it = staged.cbegin(); it != staged.cend(); ++it)
        setStagedDirectly(it.key(), it.value());
    m_undo.clear();
    StagedStates states;
    for (const control::ParameterChange &change : applied)
        states.insert(change.key, {change.oldValue, stagedValue(m_changes, change.key)});
    if (!states.isEmpty())
        m_undo.push(new StagedValuesCommand(
            *this, states.size() == 1 ? tr("Applied change") : tr("Applied %1 changes").arg(states.size()),
            std::move(states)));
    Q_EMIT changed();
}

QStringList ParameterEditor::crossCheckWith(const QString &key, double value) const
{
    control::ParameterValues values = m_changes.proposed();
    values.insert(key, value);
    QStringList problems = m_metadata.crossCheck(values, m_subject);
    for (QString &p : problems)
        p = withNames(p);
    return problems;
}

QString ParameterEditor::withNames(QString message) const
{
    // The metadata's checks name parameters by key (activation_pressure_kpa), which suits logs and
    // the CLI; the operator knows them by their names. Keys are whole snake_case words.
    static const QRegularExpression word(QStringLiteral("[a-z][a-z0-9]*(?:_[a-z0-9]+)+"));
    QString out;
    qsizetype done = 0;
    for (auto it = word.globalMatch(message); it.hasNext();) {
        const QRegularExpressionMatch m = it.next();
        const control::ParameterInfo *info = m_metadata.find(m.captured());
        if (!info)
            continue;
        out += message.mid(done, m.capturedStart() - done) + info->name;
        done = m.capturedEnd();
    }
    return out + message.mid(done);
}

QStringList ParameterEditor::problems() const
{
    QStringList problems = m_changes.validate(m_subject);
    for (QString &p : problems)
        p = withNames(p);
    for (const control::ParameterChange &change : m_changes.diff())
        if (!control::mayChange(m_actor.role, change.role))
            problems << tr("%1: changing it needs the %2 role")
                            .arg(change.name, QLatin1String(control::toString(change.role)));
    return problems;
}

void ParameterEditor::setStagedDirectly(const QString &key, std::optional<double> value)
{
    if (!value || m_changes.active().value(key) == *value)
        m_changes.unstage(key);
    else
        m_changes.stage(key, *value);
}

} // namespace sare::ui
