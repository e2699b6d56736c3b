#pragma once
// Decodes raw CAN frames into named signal values with a DBC file (the one the
// program ships, resources/can/sare.dbc, or any other): what `sare can decode`
// prints for a candump -L log. Intel (little-endian) signals only, as the suit
// uses; a Motorola signal is reported as not decodable, never guessed.

#include "devices/DbcParser.h"

#include <QCanBusFrame>
#include <QString>
#include <vector>

namespace sare::devices {

struct DecodedSignal {
    QString name;
    double value = 0.0;
    QString unit;
    QString valueName; // from VAL_, if any
    bool inRange = true;
};

struct DecodedFrame {
    bool known = false; // the DBC has this ID
    QString message;
    bool lengthOk = true; // DLC as the DBC says
    std::vector<DecodedSignal> signalValues;
};

class DbcFrameDecoder {
public:
    explicit DbcFrameDecoder(DbcFile dbc) : m_dbc(std::move(dbc)) {}
    DecodedFrame decode(const QCanBusFrame &frame) const;
    const DbcFile &dbc() const { return m_dbc; }

private:
    DbcFile m_dbc;
};

} // namespace sare::devices
