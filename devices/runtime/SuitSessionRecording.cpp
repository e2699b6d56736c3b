// SuitSession's recordings, marks and frame log (SuitSession.h): each call waits only for the
// writer thread.
#include "devices/runtime/SessionWriter.h"
#include "devices/runtime/SuitSession.h"

#include <algorithm>

namespace sare::runtime {

bool SuitSession::startRecording(const RecordingRequest &request, QString *error)
{
    if (!m_writer || m_recording) {
        if (error)
            *error = m_recording ? tr("already recording to %1").arg(m_recordingPath) : tr("not connected");
        return false;
    }
    RecordingRequest r = request;
    r.startUs = m_time->nowUs();
    r.emgChannels = m_options.peer ? 1 : 0;
    r.groundTruth = m_options.peer != nullptr; // only a simulated suit knows its forces
    const RecordingSetup setup = recordingSetup();
    r.spine = setup.spine;
    r.spineSource = setup.spineSource;
    r.strain = setup.strain;
    r.controller = m_active;
    if (m_options.clockIsSimulated) {
        // A lockstep suit's streams arrive in bursts: none is silent, however far behind it is in
        // wall time; and the run is reproducible from its seed, so nothing is synced per record.
        r.silentChannelLagS = std::max(r.silentChannelLagS, 3600.0);
        r.syncToDisk = false;
    }
    bool ok = false;
    QString why;
    QMetaObject::invokeMethod(
        m_writer, [&] { ok = m_writer->startRecording(r, &why); }, Qt::BlockingQueuedConnection);
    if (!ok) {
        if (error)
            *error = why;
        return false;
    }
    m_recording = true;
    m_recordingPath = request.path;
    m_recordingStartUs = r.startUs;
    if (m_loop)
        m_loop->setRecording(true);
    return true;
}

bool SuitSession::stopRecording(QString *error)
{
    if (!m_recording)
        return true;
    if (m_loop)
        m_loop->setRecording(false);
    bool ok = false;
    QString why;
    QMetaObject::invokeMethod(
        m_writer, [&] { ok = m_writer->stopRecording(&why); }, Qt::BlockingQueuedConnection);
    m_recording = false;
    if (!ok && error)
        *error = why;
    return ok;
}

void SuitSession::mark(const QString &text)
{
    markAt(m_time->nowUs(), text);
}

void SuitSession::markAt(control::TimeUs atUs, const QString &text)
{
    if (m_writer)
        m_writer->recorder().mark(atUs, text);
}

bool SuitSession::startFrameLog(const QString &path, QString *error)
{
    if (!m_writer) {
        if (error)
            *error = tr("not connected");
        return false;
    }
    const QByteArray iface = m_linkSettings.plugin == QLatin1String("socketcan")
                                 ? m_linkSettings.interfaceName.toLatin1()
                                 : QByteArrayLiteral("can0");
    bool ok = false;
    QString why;
    QMetaObject::invokeMethod(
        m_writer, [&] { ok = m_writer->startFrameLog(path, iface, &why); }, Qt::BlockingQueuedConnection);
    if (!ok) {
        if (error)
            *error = why;
        return false;
    }
    if (m_loop)
        m_loop->setFrameLogging(true);
    return true;
}

bool SuitSession::stopFrameLog(QString *error)
{
    if (!m_writer)
        return true;
    if (m_loop)
        m_loop->setFrameLogging(false);
    bool ok = true;
    QString why;
    QMetaObject::invokeMethod(
        m_writer, [&] { ok = m_writer->stopFrameLog(&why); }, Qt::BlockingQueuedConnection);
    if (!ok && error)
        *error = why;
    return ok;
}

} // namespace sare::runtime
