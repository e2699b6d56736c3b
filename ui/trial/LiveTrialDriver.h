#pragma once
// The Trials screen's side of the trial service (devices/runtime/TrialService.h): runs the
// service on the GUI's suit session with the strain LiveHistory holds, sets up the simulated
// worker through the connection, stops the trial while the session can still disarm when it
// closes, and keeps the safety strip's Arm off by hand while a trial runs (the protocol decides
// when the suit assists). Everything the trial does is the service's.

#include "devices/runtime/TrialService.h"

#include <QObject>
#include <QString>
#include <memory>

namespace sare::ui {

class LiveHistory;
class SuitConnection;

using runtime::TrialRecordingFile;

class LiveTrialDriver : public QObject {
    Q_OBJECT
public:
    LiveTrialDriver(SuitConnection &connection, LiveHistory &history, QObject *parent = nullptr);
    ~LiveTrialDriver() override;

    void setDatabaseLink(std::unique_ptr<trialdb::TrialDatabaseLink> link)
    {
        m_service.setDatabaseLink(std::move(link));
    }
    trialdb::TrialDatabaseLink *databaseLink() const { return m_service.databaseLink(); }

    // Starts a trial on the open session; false with *error when there is none (see TrialService).
    bool start(const trial::TrialProtocol &protocol, const trial::TrialRunnerOptions &options,
               const QString &outputDir, QString *error);
    bool isRunning() const { return m_service.isRunning(); }
    const trial::TrialRunner *runner() const { return m_service.runner(); }
    QString outputDir() const { return m_service.outputDir(); }
    const std::map<QString, TrialRecordingFile> &files() const { return m_service.files(); }
    static QString fileNameFor(const QString &name) { return runtime::TrialService::fileNameFor(name); }

    bool proceed(QString *error = nullptr) { return m_service.proceed(error); }
    bool skip(QString *error = nullptr) { return m_service.skip(error); }
    bool pause(QString *error = nullptr) { return m_service.pause(error); }
    bool resume(QString *error = nullptr) { return m_service.resume(error); }
    bool repeatScenario(const QString &reason, QString *error = nullptr)
    {
        return m_service.repeatScenario(reason, error);
    }
    bool repeatRun(int runIndex, const QString &reason, QString *error = nullptr)
    {
        return m_service.repeatRun(runIndex, reason, error);
    }
    int lastValidLift() const { return m_service.lastValidLift(); }
    runtime::TrialService::LiftRef lastValidLiftRef() const { return m_service.lastValidLiftRef(); }
    bool markLiftInvalid(runtime::TrialService::LiftRef lift, const QString &reason, QString *error = nullptr)
    {
        return m_service.markLiftInvalid(lift, reason, error);
    }
    // Stops a running trial as the program does when it quits (kept interrupted, resumable).
    void interrupt(const QString &reason) { m_service.interrupt(reason); }
    // The session's result is built on a pool thread (TrialService::setResultOffThread).
    bool buildingResult() const { return m_service.buildingResult(); }
    void waitForResult() { m_service.waitForResult(); }
    void setAnalysisPool(QThreadPool *pool) { m_service.setResultPool(pool); }
    bool abort(const QString &reason, QString *error = nullptr) { return m_service.abort(reason, error); }

    void setStepIntervalMs(int ms) { m_service.setStepIntervalMs(ms); }
    // A lockstep session (a test) steps the service itself (TrialService::setPacedByCaller).
    void setPacedByCaller(bool paced) { m_service.setPacedByCaller(paced); }
    void tick() { m_service.tick(); }
    bool assistanceWanted() const { return m_service.assistanceWanted(); }
    bool waitingForArm() const { return m_service.waitingForArm(); }

Q_SIGNALS:
    void trialEvent(const sare::trial::TrialEvent &event);
    void changed();
    void actionFailed(const QString &text);
    void stoppedSafely(const QString &reason);
    void databaseNote(const QString &text, bool error);

private:
    void blockManualArming();

    class HistoryStrain;
    SuitConnection &m_connection;
    std::unique_ptr<HistoryStrain> m_strain;
    runtime::TrialService m_service;
};

} // namespace sare::ui
