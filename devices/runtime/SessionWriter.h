#pragma once
// The session's writer thread object (docs/architecture.md, "Threads"): drains
// the recorder and frame-log rings on a timer and owns the files, so neither the
// control thread nor the GUI thread ever waits on the disk.

#include "devices/runtime/FrameLogWriter.h"
#include "devices/runtime/SessionRecorder.h"
#include "devices/runtime/TimeSource.h"

#include <QObject>
#include <QTimer>
#include <deque>

namespace sare::runtime {

class SessionWriter : public QObject {
    Q_OBJECT
public:
    SessionWriter(SpscQueue<HostRecord> &host, SpscQueue<AuxRecord> *aux, SpscQueue<FrameLogEntry> &frames,
                  const TimeSource &time, int intervalMs);

    // Writer thread (the session calls them with a blocking queued invoke).
    bool startRecording(const RecordingRequest &request, QString *error);
    bool stopRecording(QString *error);
    bool startFrameLog(const QString &path, const QByteArray &interfaceName, QString *error);
    bool stopFrameLog(QString *error);
    void drainNow();
    void start(); // the timer, on the writer thread
    // Real time only: a silent bus still advances the file by the clock. A lockstep run's clock
    // runs ahead of what the host has handled, so there the records alone advance it.
    void setClockAdvancesFile(bool on) { m_clockAdvances = on; }
    void stop();

    SessionRecorder &recorder() { return m_recorder; }
    FrameLogWriter &frameLog() { return m_frameLog; }

private:
    void tick();

    SessionRecorder m_recorder;
    FrameLogWriter m_frameLog;
    SpscQueue<HostRecord> &m_host;
    SpscQueue<AuxRecord> *m_aux;
    const TimeSource &m_time;
    QTimer m_timer;
    bool m_clockAdvances = true;
    // While idle, the newest records drained (kRecentUs of them): a recording that starts now
    // begins with what was stamped at its zero, however the writer's timer fell.
    std::deque<HostRecord> m_recentHost;
    std::deque<AuxRecord> m_recentAux;
};

} // namespace sare::runtime
