// The Trials screen's questions to the operator (TrialScreen.h). A reason dialog opens without
// blocking, so the trial runs on behind it, and holds what it names from the moment it opens: the
// lift's run and number, or the scenario run to repeat. OK acts on exactly that, however far the
// trial went on meanwhile; a trial that ends first closes the question and changes nothing.
// Esc is the E-stop everywhere (EmergencyStopFilter), so every dialog says how to cancel.

#include "ui/screens/TrialScreen.h"

#include "devices/runtime/SuitSession.h"
#include "ui/SuitConnection.h"
#include "ui/trial/LiveTrialDriver.h"

#include <QDateTime>
#include <QInputDialog>
#include <QLabel>
#include <QMessageBox>
#include <QPushButton>

namespace sare::ui {

namespace {
QString cancelHint()
{
    return QCoreApplication::translate("sare::ui::TrialScreen",
                                       "Esc is the E-stop; cancel with Cancel (Alt+C).");
}
} // namespace

QString TrialScreen::liftDescription(int runIndex, int liftNumber) const
{
    const trial::TrialRunner *r = m_driver->runner();
    const auto &runs = r->record().runs;
    const trial::ScenarioRun &run = runs[std::size_t(runIndex)];
    const trial::CountedLift &lift = run.lifts[std::size_t(liftNumber - 1)];
    // The lift's start on the wall clock, from how long ago it was on the session's clock.
    const runtime::SuitSession *session = m_connection.session();
    const double agoS = session ? double(session->nowUs()) * 1e-6 - lift.startS : 0.0;
    const QString clock =
        QDateTime::currentDateTime().addMSecs(-qint64(agoS * 1000.0)).toString(QStringLiteral("HH:mm:ss"));
    return tr("lift %1 (%2, %3 s into %4)")
        .arg(liftNumber)
        .arg(clock)
        .arg(lift.startS - run.recordingStartS, 0, 'f', 1)
        .arg(trial::scenarioName(run.scenario));
}

void TrialScreen::askReason(const QString &title, const QString &question, const QString &preset,
                            const QString &okText, std::function<void(const QString &)> act)
{
    auto *dialog = new QInputDialog(this);
    dialog->setObjectName(QStringLiteral("trialReasonDialog"));
    dialog->setAttribute(Qt::WA_DeleteOnClose);
    dialog->setWindowTitle(title);
    dialog->setLabelText(question + QStringLiteral("\n\n") + cancelHint());
    dialog->setTextValue(preset);
    dialog->setOkButtonText(okText);
    dialog->setCancelButtonText(tr("&Cancel"));
    m_question = dialog;
    connect(dialog, &QInputDialog::finished, this, [this, dialog, act = std::move(act)](int result) {
        m_question = nullptr;
        const bool stillRunning = m_driver->isRunning(); // refresh() said so when it ended first
        if (result == QDialog::Accepted && stillRunning)
            act(dialog->textValue().trimmed());
        refresh();
    });
    dialog->open();
    refresh();
}

void TrialScreen::repeatScenario()
{
    const trial::TrialRunner *r = m_driver->runner();
    if (!r || !m_driver->isRunning() || r->record().runs.empty() || m_question)
        return;
    const int runIndex = int(r->record().runs.size()) - 1;
    const trial::ScenarioRun &run = r->record().runs.back();
    m_questionSubject = tr("%1 run %2").arg(trial::scenarioName(run.scenario)).arg(run.attempt);
    askReason(tr("Repeat %1").arg(m_questionSubject),
              tr("Repeat %1? Why is it run again?").arg(m_questionSubject), tr("repeated by the operator"),
              tr("&Repeat"), [this, runIndex](const QString &reason) {
                  QString error;
                  if (!m_driver->repeatRun(runIndex, reason, &error))
                      showMessage(error, true);
              });
}

void TrialScreen::markLastLiftInvalid()
{
    const runtime::TrialService::LiftRef ref = m_driver->lastValidLiftRef();
    if (ref.lift == 0 || !m_driver->isRunning() || m_question)
        return;
    const QString lift = liftDescription(ref.run, ref.lift);
    m_questionSubject = lift;
    askReason(tr("Mark lift %1 invalid").arg(ref.lift),
              tr("Mark %1 invalid. Why is it not to be counted?").arg(lift), QString(), tr("Mark &invalid"),
              [this, ref, lift](const QString &reason) {
                  QString error;
                  if (reason.isEmpty())
                      showMessage(tr("A lift is marked invalid only with a reason."), true);
                  else if (!m_driver->markLiftInvalid(ref, reason, &error))
                      showMessage(error, true);
                  else
                      showMessage(tr("%1 marked invalid: %2").arg(lift, reason), false);
              });
}

void TrialScreen::abortTrial()
{
    if (!m_driver->isRunning())
        return;
    // Modal: whatever the trial does meanwhile, Abort stops it, so nothing it names can go stale.
    QMessageBox box(
        QMessageBox::Question, tr("Abort the trial"),
        tr("Abort the trial now? Assistance is switched off; the recordings made so far are kept."),
        QMessageBox::Abort | QMessageBox::Cancel, this);
    box.setInformativeText(cancelHint());
    box.button(QMessageBox::Cancel)->setText(tr("&Cancel"));
    box.setDefaultButton(QMessageBox::Cancel);
    if (box.exec() != QMessageBox::Abort || !m_driver->isRunning())
        return;
    QString error;
    if (!m_driver->abort(tr("aborted by the operator"), &error))
        showMessage(error, true);
    else
        showMessage(tr("Trial aborted. The recordings made so far are in %1").arg(m_driver->outputDir()),
                    false);
}

QString TrialScreen::busyDescription() const
{
    const trial::TrialRunner *r = m_driver->runner();
    if (!r || !m_driver->isRunning())
        return {};
    using P = trial::TrialPhase;
    const int scenarios = int(r->record().order.size());
    QString where;
    switch (r->phase()) {
    case P::Relaxation:
    case P::Baseline:
        where = tr("%1, before scenario 1 of %2").arg(trial::trialPhaseName(r->phase())).arg(scenarios);
        break;
    case P::Rest:
        where = tr("rest before scenario %1 of %2").arg(r->scenarioPosition() + 1).arg(scenarios);
        break;
    case P::Lifting:
        where = tr("scenario %1 of %2, lift %3 of %4")
                    .arg(r->scenarioPosition() + 1)
                    .arg(scenarios)
                    .arg(r->validLifts())
                    .arg(r->protocol().liftsPerScenario);
        break;
    default:
        where = tr("scenario %1 of %2, %3")
                    .arg(r->scenarioPosition() + 1)
                    .arg(scenarios)
                    .arg(trial::trialPhaseName(r->phase()));
        break;
    }
    return tr("A trial is running (%1)").arg(where);
}

void TrialScreen::interruptTrial(const QString &reason)
{
    if (m_question)
        m_question->reject();
    m_driver->interrupt(reason);
}

} // namespace sare::ui
