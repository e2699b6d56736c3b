#pragma once
// The can-utils "candump -L" log format, one frame per line:
//   (1436509052.249713) can0 110#0011223344556677
// which canplayer, SavvyCAN and python-can's CanutilsLogReader read. The
// session's frame log writes it; `sare can decode` reads it back.

#include "devices/runtime/SessionRecords.h"

#include <QByteArray>
#include <QCanBusFrame>
#include <QString>
#include <optional>

namespace sare::runtime {

struct CandumpLine {
    qint64 epochUs = 0;
    QByteArray interfaceName;
    QCanBusFrame frame;
};

// One line, without the newline, into buffer (appended). epochUs: microseconds since 1970.
void appendCandumpLine(QByteArray &buffer, qint64 epochUs, const QByteArray &interfaceName,
                       const FrameLogEntry &entry);

// Parses one line; nullopt with *error set (naming the column) when it is not a candump -L line.
std::optional<CandumpLine> parseCandumpLine(const QByteArray &line, QString *error);

} // namespace sare::runtime
