#include "ui/report/StoredLiftExclusionPanel.h"

#include "core/storage/StudioDatabase.h"
#include "core/storage/TrialStore.h"
#include "core/trialdb/LiftExclusion.h"
#include "core/trialdb/TrialRegistration.h"

#include <QComboBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>

namespace sare::ui {

namespace {
constexpr int kRunRole = Qt::UserRole;
constexpr int kLiftRole = Qt::UserRole + 1;
constexpr int kValidRole = Qt::UserRole + 2;
} // namespace

StoredLiftExclusionPanel::StoredLiftExclusionPanel(storage::StudioDatabase &database, QString operatorName,
                                                   QWidget *parent)
    : QWidget(parent), m_database(database), m_operator(std::move(operatorName))
{
    setObjectName(QStringLiteral("reportsLiftExclusionPanel"));
    auto *row = new QHBoxLayout(this);
    row->setContentsMargins(0, 0, 0, 0);
    auto *label = new QLabel(tr("&Lift"), this);
    m_lifts = new QComboBox(this);
    m_lifts->setObjectName(QStringLiteral("reportsLiftCombo"));
    m_lifts->setSizeAdjustPolicy(QComboBox::AdjustToMinimumContentsLengthWithIcon);
    m_lifts->setMinimumContentsLength(36);
    label->setBuddy(m_lifts);
    m_reason = new QLineEdit(this);
    m_reason->setObjectName(QStringLiteral("reportsExclusionReason"));
    m_reason->setPlaceholderText(tr("why it is not to be counted"));
    m_exclude = new QPushButton(tr("E&xclude lift"), this);
    m_exclude->setObjectName(QStringLiteral("reportsExcludeLiftButton"));
    m_exclude->setToolTip(
        tr("Exclude this lift of the stored trial, with the reason, your name and the time; "
           "the session's result is built again"));
    row->addWidget(label);
    row->addWidget(m_lifts, 2);
    row->addWidget(m_reason, 2);
    row->addWidget(m_exclude);
    connect(m_exclude, &QPushButton::clicked, this, [this] { excludeCurrentLift(); });
    connect(m_lifts, &QComboBox::currentIndexChanged, this,
            [this] { m_exclude->setEnabled(m_lifts->currentData(kValidRole).toBool()); });
    reload();
}

void StoredLiftExclusionPanel::setSession(qint64 sessionId)
{
    m_session = sessionId;
    reload();
}

int StoredLiftExclusionPanel::liftCount() const
{
    return m_lifts->isEnabled() ? m_lifts->count() : 0;
}

bool StoredLiftExclusionPanel::setCurrentLift(qint64 runId, int lift)
{
    for (int i = 0; i < m_lifts->count(); ++i)
        if (m_lifts->itemData(i, kRunRole).toLongLong() == runId &&
            m_lifts->itemData(i, kLiftRole).toInt() == lift) {
            m_lifts->setCurrentIndex(i);
            return true;
        }
    return false;
}

void StoredLiftExclusionPanel::setReason(const QString &reason)
{
    m_reason->setText(reason);
}

void StoredLiftExclusionPanel::reload()
{
    const qint64 run = m_lifts->currentData(kRunRole).toLongLong();
    const int lift = m_lifts->currentData(kLiftRole).toInt();
    m_lifts->clear();
    const storage::TrialStore store(m_database);
    if (m_session != 0)
        for (const storage::StoredTrial &t : store.trials(m_session))
            for (const storage::StoredScenarioRun &r : trialdb::countingRuns(store, t))
                for (const storage::StoredLift &l : r.lifts) {
                    const QString state = l.valid ? tr("counted") : tr("excluded: %1").arg(l.invalidReason);
                    m_lifts->addItem(
                        tr("%1 · %2 · lift %3 (%4)").arg(t.subject, r.recording).arg(l.index).arg(state));
                    const int i = m_lifts->count() - 1;
                    m_lifts->setItemData(i, r.id, kRunRole);
                    m_lifts->setItemData(i, l.index, kLiftRole);
                    m_lifts->setItemData(i, l.valid, kValidRole);
                }
    const bool any = m_lifts->count() > 0;
    if (!any)
        m_lifts->addItem(m_session ? tr("no lift in a run that counts") : tr("open a session first"));
    m_lifts->setEnabled(any);
    m_reason->setEnabled(any);
    setCurrentLift(run, lift);
    m_exclude->setEnabled(any && m_lifts->currentData(kValidRole).toBool());
}

bool StoredLiftExclusionPanel::excludeCurrentLift(QString *error)
{
    trialdb::LiftExclusion x;
    x.runId = m_lifts->currentData(kRunRole).toLongLong();
    x.lift = m_lifts->currentData(kLiftRole).toInt();
    x.reason = m_reason->text().trimmed();
    x.who = m_operator.trimmed().isEmpty() ? tr("unnamed operator") : m_operator;
    QString why;
    if (x.runId == 0)
        why = tr("choose a lift first");
    else if (x.reason.isEmpty())
        why = tr("a lift is excluded only with a reason");
    else
        trialdb::excludeStoredLift(m_database, x, &why);
    if (!why.isEmpty()) {
        if (error)
            *error = why;
        Q_EMIT failed(why);
        return false;
    }
    m_reason->clear();
    reload();
    Q_EMIT excluded(m_session, x.runId, x.lift);
    return true;
}

} // namespace sare::ui
