#include "devices/FrameLayout.h"

#include "devices/Crc8J1850.h"

#include <cmath>

namespace sare::devices::frame_layout {

namespace {

std::uint64_t mask(int lengthBits)
{
    return lengthBits >= 64 ? ~std::uint64_t{0} : ((std::uint64_t{1} << lengthBits) - 1);
}

std::int64_t rawMin(const CanSignalSpec &s)
{
    return s.isSigned ? -(std::int64_t{1} << (s.lengthBits - 1)) : 0;
}
std::int64_t rawMax(const CanSignalSpec &s)
{
    return s.isSigned ? (std::int64_t{1} << (s.lengthBits - 1)) - 1
                      : static_cast<std::int64_t>(mask(s.lengthBits));
}

} // namespace

std::uint64_t toWord(const QByteArray &payload)
{
    std::uint64_t word = 0;
    const int n = std::min<int>(payload.size(), 8);
    for (int i = 0; i < n; ++i)
        word |= std::uint64_t(static_cast<std::uint8_t>(payload[i])) << (8 * i);
    return word;
}

QByteArray fromWord(std::uint64_t word, int dlc)
{
    QByteArray payload(dlc, '\0');
    for (int i = 0; i < dlc; ++i)
        payload[i] = static_cast<char>((word >> (8 * i)) & 0xFFu);
    return payload;
}

std::int64_t extractRaw(std::uint64_t word, const CanSignalSpec &signal)
{
    const std::uint64_t bits = (word >> signal.startBit) & mask(signal.lengthBits);
    if (signal.isSigned && (bits >> (signal.lengthBits - 1)) & 1u)
        return static_cast<std::int64_t>(bits | ~mask(signal.lengthBits));
    return static_cast<std::int64_t>(bits);
}

void insertRaw(std::uint64_t &word, const CanSignalSpec &signal, std::int64_t raw)
{
    const std::uint64_t m = mask(signal.lengthBits) << signal.startBit;
    word = (word & ~m) | ((static_cast<std::uint64_t>(raw) << signal.startBit) & m);
}

double toPhysical(const CanSignalSpec &signal, std::int64_t raw)
{
    return static_cast<double>(raw) * signal.factor + signal.offset;
}

std::optional<std::int64_t> toRaw(const CanSignalSpec &signal, double physical)
{
    if (!std::isfinite(physical))
        return std::nullopt;
    const double scaled = std::round((physical - signal.offset) / signal.factor);
    if (scaled < static_cast<double>(rawMin(signal)) || scaled > static_cast<double>(rawMax(signal)))
        return std::nullopt;
    return static_cast<std::int64_t>(scaled);
}

bool inRange(const CanSignalSpec &signal, double physical)
{
    // Half a resolution step of slack: a value that rounds onto the limit is on the limit.
    const double slack = 0.5 * std::abs(signal.factor) * 1e-6;
    return std::isfinite(physical) && physical >= signal.minimum - slack &&
           physical <= signal.maximum + slack;
}

std::uint8_t frameCrc(std::uint32_t frameId, const QByteArray &payload)
{
    const std::uint8_t idBytes[2] = {static_cast<std::uint8_t>(frameId & 0xFFu),
                                     static_cast<std::uint8_t>((frameId >> 8) & 0x07u)};
    std::uint8_t reg = crc8J1850Update(kCrc8J1850Init, idBytes, 2);
    const auto covered = static_cast<std::size_t>(std::max<qsizetype>(payload.size() - 1, 0));
    reg = crc8J1850Update(reg, reinterpret_cast<const std::uint8_t *>(payload.constData()), covered);
    return static_cast<std::uint8_t>(reg ^ kCrc8J1850FinalXor);
}

void writePayload(const CanFrameSpec &spec, std::uint64_t word, QByteArray &payload)
{
    if (payload.size() != spec.dlc)
        payload.resize(spec.dlc);
    char *bytes = payload.data(); // detaches only while another copy is alive
    for (int i = 0; i < spec.dlc; ++i)
        bytes[i] = static_cast<char>((word >> (8 * i)) & 0xFFu);
    if (spec.hasCrc() && spec.dlc > 0)
        bytes[spec.dlc - 1] = static_cast<char>(frameCrc(spec.id, payload));
}

QCanBusFrame buildFrame(const CanFrameSpec &spec, const std::vector<std::int64_t> &rawValues,
                        std::uint8_t counter)
{
    std::uint64_t word = 0;
    for (std::size_t i = 0; i < spec.signalSpecs.size() && i < rawValues.size(); ++i) {
        const CanSignalSpec &s = spec.signalSpecs[i];
        if (s.role == SignalRole::Value)
            insertRaw(word, s, rawValues[i]);
    }
    if (const CanSignalSpec *c = spec.signalWithRole(SignalRole::Counter))
        insertRaw(word, *c, counter & 0x0F);
    QByteArray payload;
    writePayload(spec, word, payload);
    return QCanBusFrame(spec.id, payload);
}

void resealCrc(QCanBusFrame &frame)
{
    QByteArray payload = frame.payload();
    if (payload.isEmpty())
        return;
    payload[payload.size() - 1] = static_cast<char>(frameCrc(frame.frameId(), payload));
    frame.setPayload(payload);
}

} // namespace sare::devices::frame_layout
