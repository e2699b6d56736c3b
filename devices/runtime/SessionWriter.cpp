#include "devices/runtime/SessionWriter.h"

#include <limits>

namespace sare::runtime {

namespace {
constexpr control::TimeUs kSilentBusLagUs = 1'000'000; // a silent bus still advances the file after this
// Idle records kept for the next recording: more than the rings' hand-over (a few ms, a lockstep
// chunk) and a held value's period (the actuator status at 200 Hz).
constexpr control::TimeUs kRecentUs = 100'000;

template <typename Record> void keepRecent(std::deque<Record> &recent, const Record &r)
{
    recent.push_back(r);
    while (recent.back().timeUs - recent.front().timeUs > kRecentUs)
        recent.pop_front();
}
} // namespace

SessionWriter::SessionWriter(SpscQueue<HostRecord> &host, SpscQueue<AuxRecord> *aux,
                             SpscQueue<FrameLogEntry> &frames, const TimeSource &time, int intervalMs)
    : m_recorder(host, aux), m_frameLog(frames, time), m_host(host), m_aux(aux), m_time(time), m_timer(this)
{
    m_timer.setInterval(intervalMs);
    connect(&m_timer, &QTimer::timeout, this, &SessionWriter::tick);
}

void SessionWriter::start()
{
    m_timer.start();
}

void SessionWriter::stop()
{
    m_timer.stop();
}

void SessionWriter::tick()
{
    drainNow();
}

void SessionWriter::drainNow()
{
    if (m_recorder.isRecording()) {
        m_recorder.drain(m_clockAdvances ? m_time.nowUs() - kSilentBusLagUs
                                         : std::numeric_limits<control::TimeUs>::min());
    } else {
        m_host.consume([this](const HostRecord &r) { keepRecent(m_recentHost, r); });
        if (m_aux)
            m_aux->consume([this](const AuxRecord &r) { keepRecent(m_recentAux, r); });
    }
    m_frameLog.drain();
}

bool SessionWriter::startRecording(const RecordingRequest &request, QString *error)
{
    const bool ok = m_recorder.start(request, error);
    if (ok)
        m_recorder.replay(m_recentHost, m_recentAux);
    m_recentHost.clear();
    m_recentAux.clear();
    return ok;
}

bool SessionWriter::stopRecording(QString *error)
{
    return m_recorder.finish(m_time.nowUs(), error);
}

bool SessionWriter::startFrameLog(const QString &path, const QByteArray &interfaceName, QString *error)
{
    return m_frameLog.open(path, interfaceName, error);
}

bool SessionWriter::stopFrameLog(QString *error)
{
    return m_frameLog.close(error);
}

} // namespace sare::runtime
