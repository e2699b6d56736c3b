#include "ui/trial/LiveTrialDriver.h"

#include "devices/runtime/SuitSession.h"
#include "ui/LiveHistory.h"
#include "ui/SuitConnection.h"

#include <limits>

namespace sare::ui {

// The strain LiveHistory holds: the GUI's one consumer of the session's live strain.
class LiveTrialDriver::HistoryStrain final : public runtime::StrainFeed {
public:
    explicit HistoryStrain(LiveHistory &history) : m_history(history) {}
    std::vector<devices::LiveSample> samplesAfter(double afterS) override
    {
        const auto window =
            m_history.window(LiveChannel::StrainPct, afterS, std::numeric_limits<double>::infinity());
        std::vector<devices::LiveSample> out;
        for (const devices::LiveSample &s : window)
            if (s.timeS > afterS)
                out.push_back(s);
        return out;
    }

private:
    LiveHistory &m_history;
};

LiveTrialDriver::LiveTrialDriver(SuitConnection &connection, LiveHistory &history, QObject *parent)
    : QObject(parent), m_connection(connection), m_strain(std::make_unique<HistoryStrain>(history))
{
    // The result's EMG analysis takes seconds; this thread serves the E-stop meanwhile.
    m_service.setResultOffThread(true);
    m_service.setWorkerSetup(
        [this](double loadKg, bool wearsMsam) { m_connection.setSimulatedScenario(loadKg, wearsMsam); });
    m_service.setWorkerCues([this](bool on) { m_connection.setSimulatedWorkerFollowsCues(on); },
                            [this] { m_connection.cueSimulatedLift(); });
    connect(&m_connection, &SuitConnection::sessionClosing, this,
            [this](runtime::SuitSession *s) { m_service.sessionClosing(s); });
    connect(&m_service, &runtime::TrialService::trialEvent, this, &LiveTrialDriver::trialEvent);
    connect(&m_service, &runtime::TrialService::changed, this, [this] {
        blockManualArming();
        Q_EMIT changed();
    });
    connect(&m_service, &runtime::TrialService::actionFailed, this, &LiveTrialDriver::actionFailed);
    connect(&m_service, &runtime::TrialService::stoppedSafely, this, [this](const QString &reason) {
        blockManualArming();
        Q_EMIT stoppedSafely(reason);
    });
    connect(&m_service, &runtime::TrialService::databaseNote, this, &LiveTrialDriver::databaseNote);
}

LiveTrialDriver::~LiveTrialDriver()
{
    if (m_service.isRunning())
        m_service.abort(tr("the trial screen closed"));
    m_connection.setManualArmBlocked(QString());
}

bool LiveTrialDriver::start(const trial::TrialProtocol &protocol, const trial::TrialRunnerOptions &options,
                            const QString &outputDir, QString *error)
{
    runtime::SuitSession *session = m_connection.session();
    if (!session) {
        if (error)
            *error = tr("connect to a suit first");
        return false;
    }
    const bool ok = m_service.start(*session, *m_strain, protocol, options, outputDir, error);
    blockManualArming();
    return ok;
}

void LiveTrialDriver::blockManualArming()
{
    // The protocol decides when the suit assists; a hand-armed unassisted lift would count as one.
    m_connection.setManualArmBlocked(
        m_service.isRunning() ? tr("a trial is running, and it arms the suit for its assisted scenarios")
                              : QString());
}

} // namespace sare::ui
