#pragma once
// Writes the frame-log ring to a candump -L file on the session's writer
// thread (docs/architecture.md, "Frame log"). Session times become wall-clock
// seconds through the offset taken when the log opens. Losses of
// the ring are written as comment lines ("# gap: N frames lost"), which
// canplayer and python-can skip.

#include "devices/runtime/SessionRecords.h"
#include "devices/runtime/SpscQueue.h"
#include "devices/runtime/TimeSource.h"

#include <QByteArray>
#include <QFile>
#include <QString>

namespace sare::runtime {

class FrameLogWriter {
public:
    FrameLogWriter(SpscQueue<FrameLogEntry> &ring, const TimeSource &time) : m_ring(ring), m_time(time) {}

    // Refuses to overwrite an existing file. interfaceName appears on every line ("can0").
    bool open(const QString &path, const QByteArray &interfaceName, QString *error);
    void drain();
    bool close(QString *error);
    bool isOpen() const { return m_file.isOpen(); }
    std::uint64_t framesWritten() const { return m_written; }
    std::uint64_t framesLost() const { return m_ring.dropped() - m_droppedAtOpen; }

private:
    SpscQueue<FrameLogEntry> &m_ring;
    const TimeSource &m_time;
    QFile m_file;
    QByteArray m_interface;
    QByteArray m_buffer;
    qint64 m_epochOffsetUs = 0; // epoch µs = session µs + offset
    std::uint64_t m_written = 0;
    std::uint64_t m_droppedAtOpen = 0, m_droppedSeen = 0;
    bool m_failed = false;
    QString m_error;
};

} // namespace sare::runtime
