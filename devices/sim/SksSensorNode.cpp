#include "devices/sim/SksSensorNode.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

namespace sare::sim {

namespace {
constexpr control::TimeUs kIdentityPeriodUs = 1'000'000;
constexpr std::uint16_t kSksSerial = 0x5101;
} // namespace

SksSensorNode::SksSensorNode(const SksNodeConfig &config, const model::SksSensorModel &sensor)
    : m_config(config), m_sensor(sensor), m_random(config.seed ^ 0x5C5ull)
{
    if (!(config.sampleRateHz > 0 && config.sampleRateHz <= 5000))
        throw std::invalid_argument("SksSensorNode: sample rate must be in (0, 5000] Hz");
    m_periodUs = control::TimeUs(std::llround(1e6 / config.sampleRateHz));
}

QCanBusFrame SksSensorNode::identityFrame(control::TimeUs nowUs)
{
    devices::NodeIdentity id;
    id.receivedUs = nowUs;
    id.node = devices::NodeId::Sks;
    id.firmwareMajor = 1;
    id.firmwareMinor = 0;
    id.firmwarePatch = 0;
    id.serialNumber = kSksSerial;
    id.hardwareRevision = 1;
    return m_codec.encode(id);
}

std::vector<QCanBusFrame> SksSensorNode::sample(control::TimeUs nowUs, double strainPct)
{
    std::vector<QCanBusFrame> out;
    if (m_fault == Fault::Silence)
        return out; // the node is dead: no identity either
    if (nowUs >= m_nextIdentityUs) {
        out.push_back(identityFrame(nowUs));
        m_nextIdentityUs = nowUs + kIdentityPeriodUs;
    }

    const double strain = std::clamp(strainPct, 0.0, m_sensor.maxStrainPct());
    const double timeS = double(nowUs) * 1e-6;
    const double drift =
        m_config.driftAmplitudeKpa * std::sin(2.0 * std::numbers::pi * timeS / m_config.driftPeriodS);
    double pressure = m_sensor.pressureKpa(strain) + drift + m_config.noiseSdKpa * m_random.gaussian();
    if (m_fault == Fault::Frozen && m_hasSample)
        pressure = m_lastPressureKpa; // bit-identical repeat
    else if (m_fault == Fault::OutOfRange)
        pressure = m_config.outOfRangePressureKpa;
    // Quantise to the frame's resolution so "frozen" means the same raw value.
    pressure = std::round(pressure * 100.0) / 100.0;
    m_lastPressureKpa = pressure;
    m_hasSample = true;

    control::SksSample sampleValue;
    sampleValue.receivedUs = nowUs;
    sampleValue.pressureKpa = pressure;
    sampleValue.sensorStatus = 0;
    QCanBusFrame frame = m_codec.encode(sampleValue);
    if (m_fault == Fault::BitFlips) {
        QByteArray payload = frame.payload();
        payload[0] = char(payload[0] ^ 0x04); // after the CRC: the receiver must reject it
        frame.setPayload(payload);
    }
    out.push_back(frame);
    ++m_samplesSent;
    return out;
}

std::vector<QCanBusFrame> SksSensorNode::receive(const QCanBusFrame &frame, control::TimeUs nowUs)
{
    std::vector<QCanBusFrame> out;
    if (frame.frameId() != devices::frame_id::IdentityRequest || m_fault == Fault::Silence)
        return out;
    const devices::DecodeResult r = m_codec.decode(frame, nowUs);
    if (!r.accepted)
        return out;
    const auto *request = std::get_if<devices::IdentityRequest>(&r.message);
    if (request && (request->targetNode == devices::kAllNodes ||
                    request->targetNode == static_cast<std::uint8_t>(devices::NodeId::Sks)))
        out.push_back(identityFrame(nowUs));
    return out;
}

} // namespace sare::sim
