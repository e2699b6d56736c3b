#pragma once
// The Trials screen (screen id "trials", docs/trials.md): sets a trial up
// (protocol, subject, output directory), runs it on the live suit through
// LiveTrialDriver with large cues for the subject, and gives the operator
// Start / Begin lifting / Skip rest, Pause-Resume (Space), Repeat scenario,
// Mark last lift invalid (I, with a reason) and Abort (asks first), with the
// scenario runs and their files listed beside. With a studio database every
// trial is registered there as it runs (TrialDatabaseLink).

#include <QDialog>
#include <QPointer>
#include <QWidget>
#include <functional>
#include <optional>

class QCheckBox;

class QLabel;
class QPushButton;

namespace sare::storage {
class StudioDatabase;
}
namespace sare::trial {
struct TrialEvent;
}

namespace sare::ui {

class LiveHistory;
class InterruptedTrialsPanel;
class LiveTrialDriver;
class SuitConnection;
class TrialCuePanel;
class TrialLivePlot;
class TrialRunTable;
class TrialSetupPanel;

class TrialScreen : public QWidget {
    Q_OBJECT
public:
    // database may be null: the trials are then only on disk.
    TrialScreen(SuitConnection &connection, LiveHistory &history, storage::StudioDatabase *database = nullptr,
                QWidget *parent = nullptr);
    static QString screenId() { return QStringLiteral("trials"); }

    LiveTrialDriver &driver() { return *m_driver; }
    TrialSetupPanel &setup() { return *m_setup; }
    TrialCuePanel &cue() { return *m_cue; }
    TrialLivePlot &livePlot() { return *m_livePlot; }
    // Who runs the trials, as the database's sessions name them.
    void setOperatorName(const QString &name);
    InterruptedTrialsPanel *interruptedTrials() const { return m_interrupted; } // null without a database
    // "A trial is running (scenario 2 of 4, lift 3 of 10)"; empty when none is (MainWindow's
    // question before quitting or disconnecting).
    QString busyDescription() const;
    // Stops the running trial as a quitting program does: kept interrupted, resumable.
    void interruptTrial(const QString &reason);
    QDialog *openQuestion() const { return m_question; } // the held dialog open now, if any

Q_SIGNALS:
    // "Load on Thresholds…": the composition root stages this stored set on the Thresholds screen
    // and shows it (the controller did not hold it when a trial with it was to start).
    void loadParameterSetRequested(std::optional<qint64> workerId, qint64 setId);

public Q_SLOTS:
    void primaryAction(); // Start trial, Begin lifting or Skip rest, as the phase wants
    void togglePause();
    // Each asks for the reason in a dialog that names the run or lift as it was when it opened and
    // leaves the trial running behind it (TrialDialogs.cpp): OK acts on what the dialog names.
    void repeatScenario();
    void markLastLiftInvalid();
    void abortTrial(); // asks first
    // An interrupted trial of the database, at its next scenario (no relaxation, no baseline), with
    // its stored protocol and subject, into resume-trial-<id>-<time>/ beside its recordings.
    void resumeTrial(qint64 trialId);

protected:
    void showEvent(QShowEvent *event) override;

private:
    void startTrial();
    void onEvent(const trial::TrialEvent &event);
    void refresh();
    void showMessage(const QString &text, bool error);
    bool controllerHoldsChosenSet();
    // Opens a reason dialog that holds what it names; act(reason) runs on OK with a reason.
    void askReason(const QString &title, const QString &question, const QString &preset,
                   const QString &okText, std::function<void(const QString &)> act);
    QString liftDescription(int run, int lift) const;

    SuitConnection &m_connection;
    storage::StudioDatabase *m_database = nullptr;
    InterruptedTrialsPanel *m_interrupted = nullptr;
    LiveTrialDriver *m_driver = nullptr;
    TrialSetupPanel *m_setup = nullptr;
    TrialCuePanel *m_cue = nullptr;
    TrialLivePlot *m_livePlot = nullptr;
    TrialRunTable *m_runs = nullptr;
    QPushButton *m_primary = nullptr;
    QPushButton *m_pause = nullptr;
    QPushButton *m_repeat = nullptr;
    QPushButton *m_invalid = nullptr;
    QPushButton *m_abort = nullptr;
    QCheckBox *m_sound = nullptr;
    QLabel *m_message = nullptr;
    bool m_wasRunning = false;    // a trial ran at the last refresh: the next subject is set up after it
    QPointer<QDialog> m_question; // one held question at a time
    QString m_questionSubject;    // what it names, for the message when the trial ends first
};

} // namespace sare::ui
