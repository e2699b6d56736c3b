#include "ui/trial/InterruptedTrialsPanel.h"

#include "core/storage/StudioDatabase.h"
#include "core/trialdb/TrialResume.h"

#include <QComboBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QPushButton>

namespace sare::ui {

InterruptedTrialsPanel::InterruptedTrialsPanel(storage::StudioDatabase &database, QWidget *parent)
    : QWidget(parent), m_database(database)
{
    setObjectName(QStringLiteral("trialInterruptedPanel"));
    auto *row = new QHBoxLayout(this);
    row->setContentsMargins(0, 0, 0, 0);
    auto *label = new QLabel(tr("Interrupted:"), this);
    m_trials = new QComboBox(this);
    m_trials->setObjectName(QStringLiteral("trialInterruptedCombo"));
    m_trials->setSizeAdjustPolicy(QComboBox::AdjustToMinimumContentsLengthWithIcon);
    m_trials->setMinimumContentsLength(24);
    m_resume = new QPushButton(tr("&Resume"), this);
    m_resume->setObjectName(QStringLiteral("trialResumeButton"));
    m_resume->setToolTip(tr("Continue the chosen trial at its next scenario, with its protocol and subject, "
                            "in a new folder beside its recordings"));
    row->addWidget(label);
    row->addWidget(m_trials, 1);
    row->addWidget(m_resume);
    connect(m_resume, &QPushButton::clicked, this, [this] {
        if (currentTrial() != 0)
            Q_EMIT resumeRequested(currentTrial());
    });
    reload();
}

void InterruptedTrialsPanel::reload()
{
    const qint64 keep = currentTrial();
    m_trials->clear();
    for (const trialdb::ResumePoint &p : trialdb::resumableTrials(storage::TrialStore(m_database))) {
        // Short enough for the combo at 1024 px; the session and the reason are in the tooltip.
        // The subject and number it goes on with, as the setup panel shows them on Resume.
        const QString text = tr("%1 no. %2 · %3/%4 done · next %5")
                                 .arg(p.trial.subject)
                                 .arg(p.trial.subjectNumber)
                                 .arg(p.nextScenario)
                                 .arg(p.trial.order.size())
                                 .arg(p.trial.order.value(p.nextScenario));
        m_trials->addItem(text, p.trial.id);
        m_trials->setItemData(m_trials->count() - 1,
                              tr("trial %1 of session %2 (%3): %4")
                                  .arg(p.trial.id)
                                  .arg(p.session.id)
                                  .arg(p.session.outDir, p.trial.note),
                              Qt::ToolTipRole);
    }
    if (const int i = m_trials->findData(keep); i >= 0)
        m_trials->setCurrentIndex(i);
    m_resume->setEnabled(m_resumeEnabled && m_trials->count() > 0);
    setVisible(m_trials->count() > 0);
}

int InterruptedTrialsPanel::trialCount() const
{
    return m_trials->count();
}

qint64 InterruptedTrialsPanel::currentTrial() const
{
    return m_trials->currentData().toLongLong();
}

void InterruptedTrialsPanel::setResumeEnabled(bool enabled)
{
    m_resumeEnabled = enabled;
    m_resume->setEnabled(enabled && m_trials->count() > 0);
}

} // namespace sare::ui
