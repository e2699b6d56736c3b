#include "ui/screens/TrialScreen.h"

#include "core/control/ControllerParameters.h"
#include "core/storage/TrialStore.h"
#include "core/trialdb/TrialDatabaseLink.h"
#include "core/trialdb/TrialResume.h"
#include "devices/runtime/SuitSession.h"
#include "ui/SuitConnection.h"
#include "ui/trial/InterruptedTrialsPanel.h"
#include "ui/trial/LiveTrialDriver.h"
#include "ui/trial/TrialCuePanel.h"
#include "ui/trial/TrialLivePlot.h"
#include "ui/trial/TrialRunTable.h"
#include "ui/trial/TrialSetupPanel.h"

#include <QApplication>
#include <QCheckBox>
#include <QDateTime>
#include <QDir>
#include <QFile>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QPushButton>
#include <QRegularExpression>
#include <QShortcut>
#include <QVBoxLayout>
#include <memory>

namespace sare::ui {

namespace {
QPushButton *button(QWidget *parent, const char *name, const QString &text)
{
    auto *b = new QPushButton(text, parent);
    b->setObjectName(QLatin1String(name));
    b->setMinimumHeight(40);
    b->setFocusPolicy(Qt::TabFocus); // a click must not take Space from the Pause shortcut
    return b;
}
} // namespace

TrialScreen::TrialScreen(SuitConnection &connection, LiveHistory &history, storage::StudioDatabase *database,
                         QWidget *parent)
    : QWidget(parent), m_connection(connection), m_database(database)
{
    setObjectName(QStringLiteral("trialScreen"));
    m_driver = new LiveTrialDriver(connection, history, this);
    if (database)
        m_driver->setDatabaseLink(std::make_unique<trialdb::TrialDatabaseLink>(*database));

    auto *layout = new QHBoxLayout(this);
    auto *left = new QVBoxLayout;
    m_cue = new TrialCuePanel(this);
    left->addWidget(m_cue, 3);
    // The subject's strain under the cues: the operator sees each lift as it is cued.
    m_livePlot = new TrialLivePlot(history, this);
    const trial::LiftDetection lifts;
    m_livePlot->setLiftLevels(lifts.upperPct, lifts.lowerPct);
    left->addWidget(m_livePlot, 2);
    auto *buttons = new QHBoxLayout;
    m_primary = button(this, "trialStartButton", tr("Start trial"));
    m_primary->setDefault(true);
    m_pause = button(this, "trialPauseButton", tr("Pause  [Space]"));
    m_pause->setToolTip(tr("Pause or resume the trial (Space). The recording goes on."));
    m_repeat = button(this, "trialRepeatButton", tr("Repeat scenario…"));
    m_invalid = button(this, "trialInvalidButton", tr("Mark lift invalid…  [I]"));
    m_invalid->setToolTip(tr("Exclude the last counted lift, with a reason (I). After the trial, lifts "
                             "are excluded on the Reports screen."));
    m_abort = button(this, "trialAbortButton", tr("Abort…"));
    for (QPushButton *b : {m_primary, m_pause, m_repeat, m_invalid, m_abort})
        buttons->addWidget(b);
    left->addLayout(buttons);
    m_message = new QLabel(this);
    m_message->setObjectName(QStringLiteral("trialMessage"));
    m_message->setWordWrap(true);
    // Three lines reserved, so a message growing or going does not move the buttons above it.
    m_message->setAlignment(Qt::AlignLeft | Qt::AlignTop);
    m_message->setMinimumHeight(3 * m_message->fontMetrics().lineSpacing());
    left->addWidget(m_message);
    layout->addLayout(left, 1);

    auto *right = new QVBoxLayout;
    auto *setupBox = new QGroupBox(tr("Trial"), this);
    auto *setupLayout = new QVBoxLayout(setupBox);
    if (database) {
        m_interrupted = new InterruptedTrialsPanel(*database, setupBox);
        setupLayout->addWidget(m_interrupted);
        connect(m_interrupted, &InterruptedTrialsPanel::resumeRequested, this, &TrialScreen::resumeTrial);
    }
    m_setup = new TrialSetupPanel(setupBox);
    m_setup->setDatabase(database);
    setupLayout->addWidget(m_setup);
    connect(&m_setup->subjectPicker(), &TrialSubjectPicker::loadOnThresholdsRequested, this,
            &TrialScreen::loadParameterSetRequested);
    m_sound = new QCheckBox(tr("Sound on each cue (where the computer has audio)"), setupBox);
    m_sound->setObjectName(QStringLiteral("trialSoundCheck"));
    m_sound->setChecked(true);
    setupLayout->addWidget(m_sound);
    right->addWidget(setupBox);
    auto *runsBox = new QGroupBox(tr("Scenario runs"), this);
    auto *runsLayout = new QVBoxLayout(runsBox);
    m_runs = new TrialRunTable(runsBox);
    runsLayout->addWidget(m_runs);
    right->addWidget(runsBox, 1);
    layout->addLayout(right, 1);

    connect(m_primary, &QPushButton::clicked, this, &TrialScreen::primaryAction);
    connect(m_pause, &QPushButton::clicked, this, &TrialScreen::togglePause);
    connect(m_repeat, &QPushButton::clicked, this, &TrialScreen::repeatScenario);
    connect(m_invalid, &QPushButton::clicked, this, &TrialScreen::markLastLiftInvalid);
    connect(m_abort, &QPushButton::clicked, this, &TrialScreen::abortTrial);
    auto *space = new QShortcut(QKeySequence(Qt::Key_Space), this);
    space->setObjectName(QStringLiteral("trialPauseShortcut"));
    connect(space, &QShortcut::activated, this, [this] {
        if (m_pause->isEnabled())
            togglePause();
    });
    auto *invalid = new QShortcut(QKeySequence(Qt::Key_I), this);
    invalid->setObjectName(QStringLiteral("trialInvalidShortcut"));
    connect(invalid, &QShortcut::activated, this, [this] {
        if (m_invalid->isEnabled())
            markLastLiftInvalid();
    });

    connect(m_driver, &LiveTrialDriver::trialEvent, this, &TrialScreen::onEvent);
    connect(m_driver, &LiveTrialDriver::changed, this, &TrialScreen::refresh);
    connect(m_driver, &LiveTrialDriver::actionFailed, this,
            [this](const QString &t) { showMessage(t, true); });
    connect(m_driver, &LiveTrialDriver::stoppedSafely, this, [this](const QString &reason) {
        if (m_interrupted)
            m_interrupted->reload(); // the trial just stopped can be resumed
        QString why = reason;
        while (why.endsWith(QLatin1Char('.')))
            why.chop(1);
        showMessage(tr("The trial was stopped safely: %1. Assistance is off; the recordings made so far "
                       "are kept.")
                        .arg(why),
                    true);
    });
    connect(m_driver, &LiveTrialDriver::databaseNote, this,
            [this](const QString &text, bool error) { showMessage(text, error); });
    connect(&connection, &SuitConnection::sessionClosed, this, &TrialScreen::refresh);
    connect(&connection, &SuitConnection::sessionOpened, this, &TrialScreen::refresh);
    refresh();
}

void TrialScreen::setOperatorName(const QString &name)
{
    if (trialdb::TrialDatabaseLink *link = m_driver->databaseLink())
        link->setOperatorName(name);
}

void TrialScreen::showMessage(const QString &text, bool error)
{
    m_message->setText(text);
    m_message->setStyleSheet(error ? QStringLiteral("color: #b00020; font-weight: bold;") : QString());
}

void TrialScreen::primaryAction()
{
    const trial::TrialRunner *r = m_driver->runner();
    QString error;
    if (!m_driver->isRunning()) {
        startTrial();
        return;
    }
    bool ok = true;
    switch (r->phase()) {
    case trial::TrialPhase::Instructions: ok = m_driver->proceed(&error); break;
    case trial::TrialPhase::Relaxation:
    case trial::TrialPhase::Rest: ok = m_driver->skip(&error); break;
    default: break;
    }
    if (!ok)
        showMessage(error, true);
}

void TrialScreen::startTrial()
{
    QString error;
    const std::optional<trial::TrialProtocol> protocol = m_setup->protocol(&error);
    if (!protocol) {
        showMessage(error, true);
        return;
    }
    // The code names files and must never be a name: letters, digits, '-' and '_'.
    static const QRegularExpression code(QStringLiteral("^[A-Za-z0-9_-]{1,24}$"));
    if (!code.match(m_setup->subject()).hasMatch()) {
        m_setup->showError(tr("subject: a pseudonymous code of letters, digits, '-' or '_' (at most 24)"));
        showMessage(tr("Check the subject code."), true);
        return;
    }
    if (!controllerHoldsChosenSet())
        return;
    trial::TrialRunnerOptions options;
    options.subject = m_setup->subject();
    options.subjectNumber = m_setup->subjectNumber();
    trialdb::TrialDatabaseLink *link = m_driver->databaseLink();
    if (link) {
        link->setTrialSubject(m_setup->subjectPicker().workerId(), m_setup->subjectPicker().parameterSetId());
        // The protocol file as run, so the session can be run again the same way.
        QFile file(m_setup->protocolSource());
        link->prepare(m_connection.connectionString(),
                      file.open(QIODevice::ReadOnly) ? file.readAll() : QByteArray());
    }
    m_livePlot->setLiftLevels(protocol->liftDetection.upperPct, protocol->liftDetection.lowerPct);
    if (!m_driver->start(*protocol, options, m_setup->outputDir(), &error)) {
        showMessage(error, true);
        return;
    }
    if (!m_driver->isRunning())
        return; // stopped at once (the database refused the first recording): its reason is shown
    showMessage(link ? tr("Recording to %1; trial %2 of session %3 in the studio database")
                           .arg(m_driver->outputDir())
                           .arg(link->trialId())
                           .arg(link->sessionId())
                     : tr("Recording to %1 (no studio database: the trial is kept on disk only)")
                           .arg(m_driver->outputDir()),
                false);
}

// A trial with a stored set runs only on a controller holding exactly its values, so the trial
// row's set is what the suit did; otherwise the picker shows the difference and its button.
bool TrialScreen::controllerHoldsChosenSet()
{
    const runtime::SuitSession *session = m_connection.session();
    const control::ParameterValues held = control::ControllerParameters::fromSettings(
        session ? session->activeSettings() : m_connection.settings());
    QString why;
    if (m_setup->subjectPicker().controllerHoldsSet(held, &why))
        return true;
    showMessage(why, true);
    return false;
}

void TrialScreen::resumeTrial(qint64 trialId)
{
    trialdb::TrialDatabaseLink *link = m_driver->databaseLink();
    if (!link || !m_database || m_driver->isRunning())
        return;
    QString error;
    const auto point = trialdb::resumePointOf(storage::TrialStore(*m_database), trialId, &error);
    if (!point) {
        showMessage(error, true);
        return;
    }
    trial::TrialRunnerOptions options;
    options.subject = point->trial.subject;
    options.subjectNumber = point->trial.subjectNumber;
    options.firstScenario = point->nextScenario;
    options.skipRelaxation = true;
    // Beside the recordings made so far, never over them.
    const QString out =
        QDir(point->session.outDir)
            .filePath(QStringLiteral("resume-trial-%1-%2")
                          .arg(trialId)
                          .arg(QDateTime::currentDateTime().toString(QStringLiteral("yyyyMMdd-HHmmss"))));
    link->prepare(m_connection.connectionString(), point->session.protocolJson);
    link->resumeNext(point->trial);
    m_livePlot->setLiftLevels(point->protocol.liftDetection.upperPct, point->protocol.liftDetection.lowerPct);
    if (!m_driver->start(point->protocol, options, out, &error)) {
        link->cancelResume();
        showMessage(error, true);
        return;
    }
    if (!m_driver->isRunning())
        return;
    m_interrupted->reload();
    m_setup->showResumed(point->trial); // the subject that runs, not the one set up before
    showMessage(tr("Resumed trial %1 (%2, no. %3) at %4, scenario %5 of %6; recording to %7")
                    .arg(trialId)
                    .arg(point->trial.subject)
                    .arg(point->trial.subjectNumber)
                    .arg(point->trial.order.value(point->nextScenario))
                    .arg(point->nextScenario + 1)
                    .arg(point->trial.order.size())
                    .arg(m_driver->outputDir()),
                false);
}

void TrialScreen::showEvent(QShowEvent *event)
{
    if (m_interrupted)
        m_interrupted->reload(); // a trial another program left interrupted
    if (!m_driver->isRunning())
        m_setup->subjectPicker().reload(); // workers and sets saved on the other screens
    QWidget::showEvent(event);
}

void TrialScreen::togglePause()
{
    const trial::TrialRunner *r = m_driver->runner();
    QString error;
    if (r && !((r->paused() ? m_driver->resume(&error) : m_driver->pause(&error))))
        showMessage(error, true);
}

void TrialScreen::onEvent(const trial::TrialEvent &event)
{
    if (event.kind == trial::TrialEventKind::BaselineRefused) {
        showMessage(tr("Baseline refused, recording it again: %1").arg(event.text), true);
        return;
    }
    if (event.kind != trial::TrialEventKind::Cue)
        return;
    m_cue->pulse();
    if (m_sound->isChecked())
        QApplication::beep();
}

void TrialScreen::refresh()
{
    using P = trial::TrialPhase;
    const trial::TrialRunner *r = m_driver->runner();
    const bool running = m_driver->isRunning();
    const bool connected = m_connection.session() != nullptr;
    if (m_interrupted)
        m_interrupted->setResumeEnabled(connected && !running);
    const P phase = r ? r->phase() : P::Prepare;
    const bool paused = r && r->paused();
    // Lifts of an assisted scenario are only begun with the suit armed.
    const bool waitingForArm = m_driver->waitingForArm();
    QString extra;
    if (!connected && !running)
        extra = tr("Not connected: connect to a suit first.");
    else if (waitingForArm)
        extra = tr("Arming the suit: the subject stands upright and still…");
    m_cue->showRunner(r, extra);
    m_setup->setEnabled(!running);
    if (m_wasRunning && !running)
        m_setup->stepToNextSubject(); // ready for the next subject; Resume shows its own
    m_wasRunning = running;

    QString primary;
    if (!running)
        primary = r ? tr("Start a new trial") : tr("Start trial");
    else if (phase == P::Instructions || phase == P::Countdown || phase == P::Lifting)
        primary = tr("Begin lifting");
    else if (phase == P::Relaxation || phase == P::Rest)
        primary = tr("Skip %1").arg(phase == P::Rest ? tr("rest") : tr("relaxation"));
    else
        primary = tr("Recording baseline…");
    if (!primary.isEmpty())
        m_primary->setText(primary);
    m_primary->setEnabled(running ? (phase == P::Instructions && !paused && !waitingForArm) ||
                                        phase == P::Relaxation || phase == P::Rest
                                  : connected);
    m_pause->setText(paused ? tr("Resume  [Space]") : tr("Pause  [Space]"));
    m_pause->setEnabled(running);
    // A finished trial is read-only here: its lifts are excluded on the Reports screen, where the
    // result is built again. One held question at a time.
    const bool asking = m_question != nullptr;
    m_repeat->setEnabled(running && !asking &&
                         (phase == P::Countdown || phase == P::Lifting || phase == P::Rest));
    m_invalid->setEnabled(running && !asking && m_driver->lastValidLift() > 0 &&
                          (phase == P::Lifting || phase == P::Rest));
    if (asking && !running) {
        // The trial ended while the question was open: nothing it names is changed any more.
        m_question->reject();
        showMessage(tr("The trial ended before the answer: %1 was not changed. Exclude lifts of a finished "
                       "trial on the Reports screen.")
                        .arg(m_questionSubject),
                    true);
    }
    m_abort->setEnabled(running);
    m_runs->showTrial(*m_driver);
}

} // namespace sare::ui
