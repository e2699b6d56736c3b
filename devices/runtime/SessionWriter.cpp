#include "devices/runtime/SessionWriter.h"

#include <limits>

namespace sare::runtime {

namespace {
constexpr control::TimeUs kSilentBusLagUs = 1'000'000; // a silent bus still advances the file after this
}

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
        m_host.consume([](const HostRecord &) {});
        if (m_aux)
            m_aux->consume([](const AuxRecord &) {});
    }
    m_frameLog.drain();
}

bool SessionWriter::startRecording(const RecordingRequest &request, QString *error)
{
    return m_recorder.start(request, error);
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
