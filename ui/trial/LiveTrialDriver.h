#pragma once
// Runs a trial on the live suit (docs/trials.md): steps a core/trial
// TrialRunner on a timer with the session's clock and the strain that
// LiveHistory holds, and carries out its actions through the connection's
// session — arm/disarm assistance (never by editing thresholds), one EDF+
// recording per scenario run (<dir>/<subject>-<scenario>-<run>.edf, as the
// CLI names them), annotations as session marks. Stops safely (disarm, stop
// the recording, keep what was recorded) when the session closes, a fault
// latches or the operator aborts. With a TrialDatabaseLink it registers the
// trial as it goes; a database failure stops the trial safely.

#include "core/trial/TrialRunner.h"

#include <QObject>
#include <QString>
#include <QTimer>
#include <map>
#include <memory>

namespace sare::runtime {
class SuitSession;
struct SessionFault;
struct SessionStatus;
} // namespace sare::runtime

namespace sare::ui {

class LiveHistory;
class SuitConnection;
class TrialDatabaseLink;

// One recording the driver asked the session for.
struct TrialRecordingFile {
    QString path;
    bool open = false; // still being written
    QString error;     // why it could not be started or closed cleanly; empty when fine
};

class LiveTrialDriver : public QObject {
    Q_OBJECT
public:
    LiveTrialDriver(SuitConnection &connection, LiveHistory &history, QObject *parent = nullptr);
    ~LiveTrialDriver() override;

    // Registers every later trial in the studio database (null: none is kept).
    void setDatabaseLink(std::unique_ptr<TrialDatabaseLink> link);
    TrialDatabaseLink *databaseLink() const { return m_link.get(); }

    // Starts a trial on the open session; false with *error when there is none, a trial is
    // running, the output directory cannot be made or the options do not fit the protocol.
    bool start(const trial::TrialProtocol &protocol, const trial::TrialRunnerOptions &options,
               const QString &outputDir, QString *error);
    bool isRunning() const { return m_runner && !m_runner->done(); }
    const trial::TrialRunner *runner() const { return m_runner.get(); } // null before the first start
    QString outputDir() const { return m_outputDir; }
    // By recording name (what the runner's StartRecording asked for).
    const std::map<QString, TrialRecordingFile> &files() const { return m_files; }
    static QString fileNameFor(const QString &recordingName); // "<name>.edf"

    // Operator commands; false with *error when the phase does not allow it (nothing changes).
    bool proceed(QString *error = nullptr);
    bool skip(QString *error = nullptr);
    bool pause(QString *error = nullptr);
    bool resume(QString *error = nullptr);
    bool repeatScenario(const QString &reason, QString *error = nullptr);
    // The newest valid lift of the latest run; 0 when there is none.
    int lastValidLift() const;
    bool markLastLiftInvalid(const QString &reason, QString *error = nullptr);
    bool abort(const QString &reason, QString *error = nullptr);

    void setStepIntervalMs(int ms) { m_timer.setInterval(ms); }
    // The runner wants assistance now; the controller arms only with the subject upright, so the
    // driver asks again until it is armed.
    bool assistanceWanted() const { return m_wantArmed; }

Q_SIGNALS:
    void trialEvent(const sare::trial::TrialEvent &event); // every event and action, in order
    void changed();                                        // after anything changed the runner
    void actionFailed(const QString &text);                // a recording could not start or close
    void stoppedSafely(const QString &reason); // session closed, a fault latched, the database failed
    void databaseNote(const QString &text, bool error); // what became of the session's result

private:
    void tick();
    void attach(runtime::SuitSession *session);
    void safeStop(const QString &reason);
    void carryOut(const std::vector<trial::TrialEvent> &events);
    void startRecording(const QString &name);
    void stopRecording();
    // Runs a database call; a failure marks the trial interrupted and stops it after this step.
    template <typename Call> void keep(Call &&call);
    void noteChanges();
    void keepArmed(const runtime::SessionStatus &status);
    void blockManualArming();                      // the strip's Arm is off while a trial runs
    void noteAbandonFailure(const QString &error); // error: what TrialDatabaseLink::abandon returned
    void setUpSimulatedWorker(const trial::TrialEvent &phaseChange);
    double sessionNowS() const;
    template <typename Command> bool command(QString *error, Command &&c);

    SuitConnection &m_connection;
    LiveHistory &m_history;
    QTimer m_timer;
    std::unique_ptr<trial::TrialRunner> m_runner;
    runtime::SuitSession *m_session = nullptr; // the session the trial runs on
    QString m_outputDir;
    std::map<QString, TrialRecordingFile> m_files;
    QString m_openRecording;   // name of the recording being written, empty when none
    double m_fedUntilS = -1.0; // newest strain sample given to the runner
    QMetaObject::Connection m_faultConnection;
    bool m_wantArmed = false;
    double m_lastArmRequestS = -1e9;
    std::unique_ptr<TrialDatabaseLink> m_link;
    bool m_linkBroken = false; // this trial is no longer followed (the failure was recorded)
    bool m_endKept = false;    // the trial's end is registered
    bool m_stoppingSafely = false;
    QString m_haltReason; // a database failure: stop after the current action
};

} // namespace sare::ui
