#pragma once
// The SKS sensor node: samples the subject's lumbar strain through the SKS
// model (eq. 4-7) with white noise and a slow drift, and sends SksPressure
// frames (counter + CRC from FrameCodec) at its rate, plus its identity at 1 Hz.
// Faults: silence, frozen value, bit flips after the CRC, out-of-range value.
// Pure logic: the simulated suit calls it and puts its frames on the bus.

#include "core/control/SuitSignals.h"
#include "core/model/SksSensorModel.h"
#include "devices/FrameCodec.h"
#include "devices/sim/SimRandom.h"

#include <QCanBusFrame>
#include <cstdint>
#include <vector>

namespace sare::sim {

struct SksNodeConfig {
    double sampleRateHz = 500.0;
    double noiseSdKpa = 0.5;
    double driftAmplitudeKpa = 1.0; // slow sinusoidal drift (temperature, creep)
    double driftPeriodS = 120.0;
    double outOfRangePressureKpa = 100.0; // what an out-of-range fault reports (valid range 150-350)
    std::uint64_t seed = 1;
};

class SksSensorNode {
public:
    enum class Fault { None, Silence, Frozen, BitFlips, OutOfRange };

    SksSensorNode(const SksNodeConfig &config, const model::SksSensorModel &sensor);

    control::TimeUs periodUs() const { return m_periodUs; }
    // Frames due at nowUs: call once per sample period with the strain there.
    std::vector<QCanBusFrame> sample(control::TimeUs nowUs, double strainPct);
    // Frames addressed to the node (identity requests); others are ignored.
    std::vector<QCanBusFrame> receive(const QCanBusFrame &frame, control::TimeUs nowUs);

    void setFault(Fault fault) { m_fault = fault; }
    Fault fault() const { return m_fault; }
    double lastPressureKpa() const { return m_lastPressureKpa; }
    std::uint64_t samplesSent() const { return m_samplesSent; }

private:
    QCanBusFrame identityFrame(control::TimeUs nowUs);

    SksNodeConfig m_config;
    const model::SksSensorModel &m_sensor;
    devices::FrameCodec m_codec;
    SimRandom m_random;
    control::TimeUs m_periodUs;
    Fault m_fault = Fault::None;
    double m_lastPressureKpa = 0.0;
    bool m_hasSample = false;
    control::TimeUs m_nextIdentityUs = 0;
    std::uint64_t m_samplesSent = 0;
};

} // namespace sare::sim
