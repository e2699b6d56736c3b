#include "devices/DbcFrameDecoder.h"

#include <cmath>

namespace sare::devices {

DecodedFrame DbcFrameDecoder::decode(const QCanBusFrame &frame) const
{
    DecodedFrame out;
    const DbcMessage *m = m_dbc.message(frame.frameId());
    if (!m)
        return out;
    out.known = true;
    out.message = m->name;
    const QByteArray payload = frame.payload();
    out.lengthOk = payload.size() == m->dlc;
    std::uint64_t word = 0;
    for (qsizetype i = 0; i < payload.size() && i < 8; ++i)
        word |= std::uint64_t(std::uint8_t(payload[i])) << (8 * i);
    for (const DbcSignal &s : m->signalList) {
        DecodedSignal d;
        d.name = s.name;
        d.unit = s.unit;
        if (!s.littleEndian || s.lengthBits <= 0 || s.lengthBits > 64 ||
            s.startBit + s.lengthBits > 8 * payload.size()) {
            d.value = std::nan("");
            d.inRange = false;
            out.signalValues.push_back(d);
            continue;
        }
        const std::uint64_t mask =
            s.lengthBits == 64 ? ~std::uint64_t(0) : ((std::uint64_t(1) << s.lengthBits) - 1);
        std::uint64_t raw = (word >> s.startBit) & mask;
        std::int64_t value = std::int64_t(raw);
        if (s.isSigned && s.lengthBits < 64 && (raw >> (s.lengthBits - 1)) != 0)
            value = std::int64_t(raw | ~mask); // sign-extend
        d.value = double(value) * s.factor + s.offset;
        d.inRange = !(s.minimum < s.maximum) || (d.value >= s.minimum - 1e-9 && d.value <= s.maximum + 1e-9);
        const auto it = s.valueNames.find(int(value));
        if (it != s.valueNames.end())
            d.valueName = it->second;
        out.signalValues.push_back(d);
    }
    return out;
}

} // namespace sare::devices
