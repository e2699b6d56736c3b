#include "ui/screens/FittingScreen.h"

#include "core/storage/WorkerRegistry.h"
#include "devices/runtime/SuitSession.h"
#include "ui/LiveHistory.h"
#include "ui/SuitConnection.h"
#include "ui/fitting/CalibrationPlot.h"
#include "ui/fitting/SuggestionTable.h"
#include "ui/fitting/WorkerPicker.h"

#include <QCheckBox>
#include <QComboBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QProgressBar>
#include <QPushButton>
#include <QStackedWidget>
#include <QVBoxLayout>
#include <cmath>
#include <limits>

namespace sare::ui {

using fitting::FittingStep;

FittingScreen::FittingScreen(LiveHistory &history, SuitConnection &connection,
                             storage::WorkerRegistry *registry, QWidget *parent)
    : QWidget(parent), m_history(history), m_connection(connection), m_registry(registry),
      m_parameters(control::ControllerParameters::loadBuiltIn())
{
    setObjectName(QStringLiteral("fittingScreen"));
    auto *steps = new QHBoxLayout;
    for (const QString &name : {tr("1 Worker"), tr("2 Donning"), tr("3 Upright baseline"), tr("4 Stoops"),
                                tr("5 Review and save")}) {
        auto *label = new QLabel(name, this);
        m_stepLabels << label;
        steps->addWidget(label);
    }
    steps->addStretch(1);
    m_workerLabel = new QLabel(this);
    m_workerLabel->setObjectName(QStringLiteral("fittingWorker"));
    steps->addWidget(m_workerLabel);

    m_pages = new QStackedWidget(this);
    m_pages->setObjectName(QStringLiteral("fittingPages"));
    m_pages->addWidget(buildWorkerPage());
    m_pages->addWidget(buildDonningPage());
    m_pages->addWidget(buildBaselinePage());
    m_pages->addWidget(buildFlexionPage());
    m_pages->addWidget(buildReviewPage());

    m_refusal = new QLabel(this);
    m_refusal->setObjectName(QStringLiteral("fittingRefusal"));
    m_refusal->setWordWrap(true);
    m_refusal->setStyleSheet(QStringLiteral("color: #b3261e; font-weight: bold;"));
    m_status = new QLabel(this);
    m_status->setObjectName(QStringLiteral("fittingStatus"));
    m_status->setWordWrap(true);
    m_back = new QPushButton(tr("Back"), this);
    m_back->setObjectName(QStringLiteral("fittingBack"));
    connect(m_back, &QPushButton::clicked, this, &FittingScreen::goBack);

    auto *left = new QVBoxLayout;
    left->addWidget(m_pages, 1);
    left->addWidget(m_refusal);
    left->addWidget(m_status);
    left->addWidget(m_back, 0, Qt::AlignLeft);
    m_plot = new CalibrationPlot(this);
    auto *body = new QHBoxLayout;
    body->addLayout(left, 5);
    body->addWidget(m_plot, 6);
    auto *layout = new QVBoxLayout(this);
    layout->addLayout(steps);
    layout->addLayout(body, 1);

    connect(&m_history, &LiveHistory::appended, this, &FittingScreen::onAppended);
    connect(&m_connection, &SuitConnection::sessionClosing, this, &FittingScreen::onSessionClosing);
    connect(&m_connection, &SuitConnection::sessionOpened, this, [this] {
        m_workerInstructed.reset(); // a new session's worker has been told nothing
        updateView();
    });
    connect(&m_connection, &SuitConnection::sessionClosed, this, &FittingScreen::updateView);
    updateView();
}

FittingScreen::~FittingScreen() = default;

void FittingScreen::setStrainSource(StrainSource source)
{
    m_source = source;
    m_sourceBox->setCurrentIndex(source == StrainSource::SuitDecoded ? 1 : 0);
}

QString FittingScreen::refusalText() const
{
    return m_refusal->text();
}

QString FittingScreen::statusText() const
{
    return m_status->text();
}

void FittingScreen::onWorkerChosen(const storage::WorkerRecord &worker)
{
    m_screenRefusal.clear();
    m_current = control::ControllerParameters::fromSettings(m_connection.settings());
    m_procedure = std::make_unique<fitting::FittingProcedure>(m_parameters, m_current, m_limits);
    m_procedure->chooseWorker(worker);
    m_plot->clear();
    m_plot->replot();
    updateView();
}

bool FittingScreen::captureAllowed()
{
    if (!m_connection.session())
        m_screenRefusal = tr("No suit is connected: connect it on the Connection screen first.");
    else if (m_connection.isAssistActive())
        m_screenRefusal = tr("The controller is armed: disarm it before fitting, or the actuator will follow "
                             "the stoops.");
    else
        m_screenRefusal.clear();
    return m_screenRefusal.isEmpty();
}

void FittingScreen::startBaseline()
{
    if (m_procedure && captureAllowed() && m_procedure->startBaseline())
        m_consumedUntilS = m_history.latestTimeS(); // only what arrives from now on
    updateView();
}

void FittingScreen::startFlexion()
{
    if (m_procedure && captureAllowed() && m_procedure->startFlexion()) {
        m_reference.emplace(m_procedure->baseline()->meanKpa);
        m_consumedUntilS = m_history.latestTimeS();
        m_plot->clear();
        m_plot->replot();
    }
    updateView();
}

void FittingScreen::finishFlexion()
{
    if (!m_procedure)
        return;
    feedNewSamples();
    m_procedure->finishFlexion();
    updateView();
}

void FittingScreen::goBack()
{
    if (!m_procedure)
        return;
    m_screenRefusal.clear();
    const FittingStep step = m_procedure->step();
    if (step == FittingStep::Donning) {
        m_procedure.reset(); // choose again
        m_picker->reload();
    } else {
        m_procedure->goBackTo(step == FittingStep::Saved ? FittingStep::Flexion : FittingStep(int(step) - 1));
    }
    m_plot->clear();
    m_plot->replot();
    updateView();
}

void FittingScreen::onSessionClosing()
{
    if (!m_procedure)
        return;
    if (m_procedure->capturingBaseline() || m_procedure->capturingFlexion()) {
        m_procedure->goBackTo(m_procedure->step()); // drops the capture under way
        m_screenRefusal = tr("The suit disconnected during the capture: connect again and repeat it.");
    }
    updateView();
}

void FittingScreen::onAppended()
{
    if (!m_procedure || !(m_procedure->capturingBaseline() || m_procedure->capturingFlexion()))
        return;
    const FittingStep before = m_procedure->step();
    if (m_procedure->capturingFlexion())
        m_connection.cueSimulatedLift(); // one stoop after another, at the worker's own pace
    feedNewSamples();
    if (isVisible() || m_procedure->step() != before)
        updateView();
}

void FittingScreen::feedNewSamples()
{
    constexpr double kInf = std::numeric_limits<double>::infinity();
    const auto pressures = m_history.window(LiveChannel::PressureKpa, m_consumedUntilS, kInf);
    const bool decoded = m_source == StrainSource::SuitDecoded && m_procedure->capturingFlexion();
    const auto strains = decoded ? m_history.window(LiveChannel::StrainPct, m_consumedUntilS, kInf)
                                 : std::span<const devices::LiveSample>{};
    std::size_t j = 0;
    std::vector<double> plotP, plotS;
    for (const devices::LiveSample &p : pressures) {
        if (p.timeS <= m_consumedUntilS)
            continue;
        const bool flexion = m_procedure->capturingFlexion();
        if (!flexion && !m_procedure->capturingBaseline())
            break; // the capture ended inside this batch
        fitting::FittingSample s{p.timeS, p.value, 0.0};
        if (decoded) {
            // The link publishes the strain of each pressure sample with the same time stamp.
            while (j < strains.size() && strains[j].timeS < p.timeS - 1e-9)
                ++j;
            if (j == strains.size())
                break; // its strain is not drained yet: wait for the next batch
            if (std::abs(strains[j].timeS - p.timeS) > 1e-9) {
                m_consumedUntilS = p.timeS;
                continue;
            }
            s.strainPct = strains[j].value;
        } else if (flexion && m_reference) {
            s.strainPct = m_reference->strainPct(p.value);
        }
        m_procedure->addSample(s);
        m_consumedUntilS = p.timeS;
        if (flexion) {
            plotP.push_back(s.pressureKpa);
            plotS.push_back(s.strainPct);
        }
    }
    if (!plotP.empty())
        m_plot->addSamples(plotP, plotS);
    if (m_procedure->calibration().isValid())
        m_plot->setCurve(m_procedure->calibration(), m_procedure->step() == FittingStep::Review ||
                                                         m_procedure->step() == FittingStep::Saved);
    // Ten redraws a second show the stoops well; every 16 ms drain would cost the GUI a core.
    const bool ended = !m_procedure->capturingBaseline() && !m_procedure->capturingFlexion();
    if (isVisible() && (!plotP.empty() || ended) &&
        (ended || !m_replotClock.isValid() || m_replotClock.elapsed() >= 100)) {
        m_plot->replot();
        m_replotClock.start();
    }
}

// The simulated worker does what the operator tells a worker from the baseline on: stand still,
// and stoop while the stoops are captured (onAppended cues them); before that, and once the
// fitting is saved, it goes about at its own pace. A real worker hears the operator: on a real
// suit these calls change nothing. Told only when it changes, so a trial that runs meanwhile on
// the Trials screen keeps the worker following its cues.
void FittingScreen::instructSimulatedWorker()
{
    const FittingStep step = m_procedure ? m_procedure->step() : FittingStep::ChooseWorker;
    const bool instructed = m_procedure && step >= FittingStep::Baseline && step <= FittingStep::Review;
    if (m_workerInstructed == instructed || !m_connection.session())
        return;
    m_workerInstructed = instructed;
    m_connection.setSimulatedWorkerFollowsCues(instructed);
}

void FittingScreen::updateView()
{
    instructSimulatedWorker();
    const FittingStep step = m_procedure ? m_procedure->step() : FittingStep::ChooseWorker;
    const bool capturing =
        m_procedure && (m_procedure->capturingBaseline() || m_procedure->capturingFlexion());
    const int current = std::min(int(step), int(FittingStep::Review));
    for (int i = 0; i < m_stepLabels.size(); ++i) {
        const bool done = i < current || step == FittingStep::Saved;
        QString text = m_stepLabels[i]->text();
        text.remove(QStringLiteral(" \u2713"));
        m_stepLabels[i]->setText(done ? text + QStringLiteral(" \u2713") : text);
        QFont f = font();
        f.setBold(i == current);
        m_stepLabels[i]->setFont(f);
        m_stepLabels[i]->setEnabled(i <= current);
    }
    m_pages->setCurrentIndex(current);
    if (m_procedure && step != FittingStep::ChooseWorker) {
        const storage::WorkerRecord &w = m_procedure->worker();
        m_workerLabel->setText(tr("Worker %1 \u00b7 %2 m \u00b7 %3 kg")
                                   .arg(w.code)
                                   .arg(w.heightM, 0, 'f', 2)
                                   .arg(w.massKg, 0, 'f', 1));
    } else {
        m_workerLabel->setText(tr("No worker chosen"));
    }
    const QString refusal = !m_screenRefusal.isEmpty() ? m_screenRefusal
                            : m_procedure              ? m_procedure->lastRefusal()
                                                       : QString();
    m_refusal->setText(refusal);
    m_refusal->setVisible(!refusal.isEmpty());
    m_back->setEnabled(m_procedure && !capturing);

    if (!m_connection.session())
        m_status->setText(tr("No suit connected: the captures need the suit (Connection screen)."));
    else
        m_status->setText(tr("Suit connected: %1").arg(m_connection.connectionString()));

    if (!m_procedure)
        return;
    // Donning.
    for (int i = 0; i < m_checks.size(); ++i) {
        const QSignalBlocker block(m_checks[i]);
        m_checks[i]->setChecked(m_procedure->checklist().isTicked(i));
    }
    m_donned->setEnabled(step == FittingStep::Donning && m_procedure->checklist().complete());

    // Baseline.
    const fitting::BaselineCapture &capture = m_procedure->baselineCapture();
    m_baselineButton->setEnabled(step == FittingStep::Baseline && !capturing);
    m_baselineProgress->setValue(int(std::lround(100.0 * capture.progress())));
    if (m_procedure->capturingBaseline())
        m_baselineCountdown->setText(tr("%1 s left \u2014 stand still").arg(capture.remainingS(), 0, 'f', 1));
    else if (const auto &b = m_procedure->baseline())
        m_baselineCountdown->setText(
            tr("Baseline %1 kPa, SD %2 kPa").arg(b->meanKpa, 0, 'f', 1).arg(b->sdKpa, 0, 'f', 2));
    else
        m_baselineCountdown->setText(QString());

    // Stoops.
    m_sourceBox->setEnabled(!capturing);
    m_flexionButton->setEnabled(step == FittingStep::Flexion && !capturing);
    m_finishButton->setEnabled(m_procedure->capturingFlexion());
    if (const fitting::StoopDetector *stoops = m_procedure->stoops()) {
        m_stoopProgress->setValue(std::min(stoops->deepStoops(), m_limits.requiredStoops));
        QString text = tr("Full stoops: %1 of %2").arg(stoops->deepStoops()).arg(m_limits.requiredStoops);
        if (stoops->shallowStoops() > 0)
            text += QLatin1Char('\n') + tr("Too shallow: %1").arg(stoops->shallowStoops());
        if (stoops->inStoop())
            text += QLatin1Char('\n') + tr("Bending: %1 kPa below the baseline")
                                            .arg(stoops->baselineKpa() - stoops->currentMinKpa(), 0, 'f', 0);
        m_stoopCount->setText(text);
    } else {
        m_stoopProgress->setValue(0);
        m_stoopCount->setText(QString());
    }

    // Review.
    if (step != m_shownStep && (step == FittingStep::Review || step == FittingStep::Saved)) {
        if (const auto &s = m_procedure->suggestion())
            m_suggestions->show(m_parameters, m_current, *s);
        m_plot->setCurve(m_procedure->calibration(), true);
        m_plot->replot();
    }
    const model::SksCalibration &cal = m_procedure->calibration();
    if (cal.isValid() && (step == FittingStep::Review || step == FittingStep::Saved))
        m_fitSummary->setText(tr("Calibration fitted: R\u00b2 = %1 over %2 .. %3 kPa from %4 samples; "
                                 "largest strain %5 %.")
                                  .arg(cal.rSquared(), 0, 'f', 4)
                                  .arg(cal.minPressureKpa(), 0, 'f', 1)
                                  .arg(cal.maxPressureKpa(), 0, 'f', 1)
                                  .arg(cal.sampleCount())
                                  .arg(m_procedure->range().maxStrainPct, 0, 'f', 1));
    m_save->setEnabled(step == FittingStep::Review && m_registry);
    m_review->setEnabled(m_procedure->suggestion() && m_procedure->suggestion()->valid());
    if (step == FittingStep::Saved)
        m_status->setText(m_savedSet.isEmpty() ? tr("Saved: fitting %1 of worker %2.")
                                                     .arg(m_procedure->savedFittingId())
                                                     .arg(m_procedure->worker().code)
                                               : tr("Saved: fitting %1 of worker %2, with %3 for the trials.")
                                                     .arg(m_procedure->savedFittingId())
                                                     .arg(m_procedure->worker().code, m_savedSet));
    m_shownStep = step;
}

} // namespace sare::ui
