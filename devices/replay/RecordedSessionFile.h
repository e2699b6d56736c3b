#pragma once
// Reads a RecordedSession from a file (docs/replay.md): an EDF+ the program recorded (the
// "SKS pressure" and "Controller state" channels and the "param key=value" annotations) or a
// can-utils candump -L frame log of the suit's bus (SKS pressure frames, the host's commands
// and heartbeats, E-stop frames). The format is told by content, not by the file's name.

#include "devices/replay/RecordedSession.h"

#include <stdexcept>

namespace sare::replay {

// Names the file and the field or line: "a.edf: no \"SKS pressure\" channel (...)".
class ReplayInputError : public std::runtime_error {
public:
    explicit ReplayInputError(const QString &message) : std::runtime_error(message.toStdString()) {}
    QString message() const { return QString::fromStdString(what()); }
};

RecordedSession readRecordedSession(const QString &path);
RecordedSession readEdfSession(const QString &path);
RecordedSession readFrameLogSession(const QString &path);

} // namespace sare::replay
