#include "app/cli/HeadlessFitting.h"

#include "devices/runtime/SuitSession.h"

#include <QEventLoop>
#include <QTimer>
#include <limits>
#include <vector>

namespace sare::cli {

namespace {

using fitting::FittingStep;

constexpr double kStepS = 0.02;          // one lockstep advance, or one slice of the event loop
constexpr double kBaselineMarginS = 5.0; // beyond the baseline's own duration: the SKS is silent
constexpr double kCountdownEveryS = 1.0;

double newestTimeS(const std::vector<devices::LiveSample> &samples, double fallback)
{
    return samples.empty() ? fallback : samples.back().timeS;
}

} // namespace

HeadlessFitting::HeadlessFitting(composition::ComposedSuitSession &composed, devices::LiveSignals &live,
                                 fitting::FittingProcedure &procedure, HeadlessFittingOptions options)
    : m_composed(composed), m_live(live), m_procedure(procedure), m_options(std::move(options)),
      m_run(procedure,
            runtime::FittingWorkerCues{[&composed](bool on) { composed.setSimulatedWorkerFollowsCues(on); },
                                       [&composed] { composed.cueSimulatedLift(); }})
{
}

HeadlessFitting::~HeadlessFitting()
{
    disconnect();
}

double HeadlessFitting::nowS() const
{
    return double(m_composed.session().nowUs()) * 1e-6;
}

double HeadlessFitting::sessionS() const
{
    return m_connected ? nowS() - m_originS : 0.0;
}

void HeadlessFitting::step()
{
    if (m_composed.lockstep()) {
        m_stalls += m_composed.advance(kStepS);
        m_composed.session().pollEvents();
        return;
    }
    QEventLoop loop;
    QTimer::singleShot(int(kStepS * 1000), &loop, &QEventLoop::quit);
    loop.exec();
}

bool HeadlessFitting::connect(QString *why)
{
    runtime::SuitSession &session = m_composed.session();
    QString error;
    if (!session.connectSuit(&error)) {
        *why = QStringLiteral("cannot connect to the suit: %1").arg(error);
        return false;
    }
    const QString connection = session.linkSettings().connectionString;
    m_connected = true;
    m_originS = nowS();
    // Both nodes answer when the sensor's pressure and the actuator's stroke reach the live
    // signals (a link's statistics come on a wall-clock timer a lockstep suit does not follow).
    std::vector<devices::LiveSample> seen;
    bool sks = false, actuator = false;
    const auto online = [&] {
        seen.clear();
        sks = m_live.pressureKpa.drainInto(seen) > 0 || sks;
        seen.clear();
        actuator = m_live.strokeMm.drainInto(seen) > 0 || actuator;
        return session.status().linkState == devices::SuitLink::State::Connected && sks && actuator;
    };
    while (!online()) {
        if (const QString stop = stopReason(); !stop.isEmpty()) {
            *why = QStringLiteral("%1 before the suit answered").arg(stop);
            return false;
        }
        if (sessionS() >= m_options.connectTimeoutS) {
            *why =
                QStringLiteral("no suit answered on %1 within %2 s (link: %3; SKS node %4, actuator node %5)")
                    .arg(connection)
                    .arg(m_options.connectTimeoutS)
                    .arg(session.status().linkText, sks ? QStringLiteral("heard") : QStringLiteral("silent"),
                         actuator ? QStringLiteral("heard") : QStringLiteral("silent"));
            return false;
        }
        step();
    }
    if (const QString problem = sessionProblem(); !problem.isEmpty()) {
        *why = problem;
        return false;
    }
    return true;
}

void HeadlessFitting::disconnect()
{
    if (!m_connected)
        return;
    m_connected = false;
    m_composed.session().pollEvents();
    m_composed.session().disconnectSuit();
}

QString HeadlessFitting::stopReason() const
{
    return m_options.stopRequested ? m_options.stopRequested() : QString();
}

QString HeadlessFitting::sessionProblem() const
{
    const runtime::SuitSession &session = m_composed.session();
    const runtime::SessionStatus st = session.status();
    if (st.linkState != devices::SuitLink::State::Connected)
        return QStringLiteral("the link to the suit was lost (%1)").arg(st.linkText);
    if (control::isAssistActive(st.controllerState))
        return QStringLiteral("the controller is armed: disarm it before fitting, or the actuator will "
                              "follow the stoops");
    if (st.controllerState == control::ControllerState::Fault ||
        st.controllerState == control::ControllerState::EStop) {
        const QString what = session.faults().empty()
                                 ? QString::fromLatin1(control::toString(st.controllerState))
                                 : session.faults().back().description;
        return QStringLiteral("the controller latched a fault (%1): acknowledge it and fit again").arg(what);
    }
    return {};
}

bool HeadlessFitting::capture(QString *why)
{
    if (!m_connected) {
        *why = QStringLiteral("no suit is connected");
        return false;
    }
    if (!runCapture(false, m_procedure.limits().baseline.durationS + kBaselineMarginS, why))
        return false;
    return runCapture(true, m_options.flexionTimeoutS, why);
}

bool HeadlessFitting::runCapture(bool flexion, double timeoutS, QString *why)
{
    if (const QString problem = sessionProblem(); !problem.isEmpty()) {
        *why = problem;
        return false;
    }
    // Only what arrives from now on belongs to the capture.
    std::vector<devices::LiveSample> stale;
    m_live.pressureKpa.drainInto(stale);
    const double afterS = newestTimeS(stale, -std::numeric_limits<double>::infinity());
    const bool started = flexion ? m_run.startFlexion(afterS) : m_run.startBaseline(afterS);
    if (!started) {
        *why = m_procedure.lastRefusal();
        return false;
    }
    if (m_options.progress)
        m_options.progress(flexion
                               ? QStringLiteral("Stoops: ask the worker for %1 slow stoops, bending fully "
                                                "as if reaching a load at the feet, then standing up again")
                                     .arg(m_procedure.limits().requiredStoops)
                               : QStringLiteral("Baseline: ask the worker to stand upright, arms relaxed, "
                                                "and not to move for %1 s")
                                     .arg(m_procedure.limits().baseline.durationS));
    const double startS = nowS();
    double lastSampleS = startS;
    double nextReportS = startS + kCountdownEveryS;
    int stoopsSeen = 0;
    const auto abandon = [&](const QString &reason) {
        m_procedure.goBackTo(m_procedure.step()); // drops the capture under way
        *why = reason;
        return false;
    };
    while (m_run.capturing()) {
        step();
        // The operator's stop first: an Esc during the step is an E-stop the session reports too.
        if (const QString stop = stopReason(); !stop.isEmpty())
            return abandon(stop);
        if (const QString problem = sessionProblem(); !problem.isEmpty())
            return abandon(problem);
        if (m_run.drain(m_live.pressureKpa) > 0)
            lastSampleS = nowS();
        reportProgress(flexion, nextReportS, stoopsSeen);
        if (!m_run.capturing())
            break;
        if (nowS() - lastSampleS > m_options.silenceLimitS)
            return abandon(
                QStringLiteral("the SKS node sent no pressure for %1 s: check the sensor's node and "
                               "its cable")
                    .arg(m_options.silenceLimitS));
        if (nowS() - startS > timeoutS) {
            if (flexion) {
                m_procedure.finishFlexion(); // its refusal says how many stoops were full
                *why = m_procedure.lastRefusal();
                return false;
            }
            return abandon(QStringLiteral("the baseline did not complete within %1 s").arg(timeoutS));
        }
    }
    if (!flexion) {
        if (m_procedure.step() != FittingStep::Flexion) {
            *why = m_procedure.lastRefusal();
            return false;
        }
        return true;
    }
    if (m_procedure.step() != FittingStep::Review || !m_procedure.suggestion() ||
        !m_procedure.suggestion()->valid()) {
        *why = m_procedure.lastRefusal();
        return false;
    }
    return true;
}

void HeadlessFitting::reportProgress(bool flexion, double &nextReportS, int &stoopsSeen)
{
    if (!m_options.progress)
        return;
    if (!flexion) {
        const fitting::BaselineCapture &capture = m_procedure.baselineCapture();
        if (m_procedure.capturingBaseline() && nowS() >= nextReportS) {
            nextReportS += kCountdownEveryS;
            m_options.progress(QStringLiteral("Stand still: %1 s left").arg(capture.remainingS(), 0, 'f', 1));
        } else if (const auto &b = m_procedure.baseline(); b && !m_procedure.capturingBaseline()) {
            m_options.progress(QStringLiteral("Baseline %1 kPa, SD %2 kPa")
                                   .arg(b->meanKpa, 0, 'f', 1)
                                   .arg(b->sdKpa, 0, 'f', 2));
        }
        return;
    }
    const fitting::StoopDetector *stoops = m_procedure.stoops();
    if (!stoops)
        return;
    for (; stoopsSeen < int(stoops->stoops().size()); ++stoopsSeen) {
        const fitting::Stoop &s = stoops->stoops()[std::size_t(stoopsSeen)];
        if (!s.deepEnough) {
            m_options.progress(QStringLiteral("Too shallow: %1 kPa below the baseline, %2 kPa needed; ask "
                                              "the worker to bend fully")
                                   .arg(s.depthKpa, 0, 'f', 1)
                                   .arg(stoops->limits().minDepthKpa, 0, 'f', 0));
            continue;
        }
        int full = 0;
        for (int i = 0; i <= stoopsSeen; ++i)
            full += stoops->stoops()[std::size_t(i)].deepEnough ? 1 : 0;
        m_options.progress(QStringLiteral("Stoop %1 of %2 (%3 kPa below the baseline)")
                               .arg(full)
                               .arg(m_procedure.limits().requiredStoops)
                               .arg(s.depthKpa, 0, 'f', 1));
    }
}

} // namespace sare::cli
