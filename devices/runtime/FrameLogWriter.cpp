#include "devices/runtime/FrameLogWriter.h"

#include "devices/runtime/CandumpLog.h"

#include <QDateTime>

namespace sare::runtime {

bool FrameLogWriter::open(const QString &path, const QByteArray &interfaceName, QString *error)
{
    m_file.setFileName(path);
    if (!m_file.open(QIODevice::WriteOnly | QIODevice::NewOnly)) {
        if (error)
            *error =
                QStringLiteral("cannot create frame log %1: %2")
                    .arg(path, m_file.exists() ? QStringLiteral("the file exists") : m_file.errorString());
        return false;
    }
    m_interface = interfaceName;
    m_epochOffsetUs = QDateTime::currentMSecsSinceEpoch() * 1000 - m_time.nowUs();
    m_ring.consume([](const FrameLogEntry &) {}); // frames from before the log opened
    m_droppedAtOpen = m_droppedSeen = m_ring.dropped();
    m_written = 0;
    m_failed = false;
    return true;
}

void FrameLogWriter::drain()
{
    if (!m_file.isOpen()) {
        m_ring.consume([](const FrameLogEntry &) {});
        return;
    }
    m_buffer.clear();
    if (m_ring.dropped() != m_droppedSeen) {
        m_buffer.append("# gap: " + QByteArray::number(m_ring.dropped() - m_droppedSeen) + " frames lost\n");
        m_droppedSeen = m_ring.dropped();
    }
    m_written += m_ring.consume([this](const FrameLogEntry &e) {
        appendCandumpLine(m_buffer, e.timeUs + m_epochOffsetUs, m_interface, e);
        m_buffer.append('\n');
    });
    if (!m_buffer.isEmpty() && !m_failed && m_file.write(m_buffer) != m_buffer.size()) {
        m_failed = true;
        m_error = QStringLiteral("writing frame log %1: %2").arg(m_file.fileName(), m_file.errorString());
    }
    m_file.flush();
}

bool FrameLogWriter::close(QString *error)
{
    if (!m_file.isOpen())
        return true;
    drain();
    m_file.close();
    if (m_failed && error)
        *error = m_error;
    return !m_failed;
}

} // namespace sare::runtime
