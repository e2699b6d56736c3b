#include "devices/LinkStatistics.h"

#include "devices/SuitProtocol.h"

namespace sare::devices {

void TrafficMeter::countRx(const QCanBusFrame &frame)
{
    Counts &c = m_counts[frame.frameId()];
    ++c.rxTotal;
    ++c.rxPeriod;
    m_periodBits += static_cast<std::uint64_t>(worstCaseFrameBits(static_cast<int>(frame.payload().size())));
}

void TrafficMeter::countTx(const QCanBusFrame &frame)
{
    Counts &c = m_counts[frame.frameId()];
    ++c.txTotal;
    ++c.txPeriod;
    m_periodBits += static_cast<std::uint64_t>(worstCaseFrameBits(static_cast<int>(frame.payload().size())));
}

void TrafficMeter::snapshot(control::TimeUs nowUs, int bitrate, LinkStatistics &out)
{
    const double seconds = m_periodStartUs < 0 ? 0.0 : double(nowUs - m_periodStartUs) * 1e-6;
    out.perFrameId.clear();
    for (auto &[id, c] : m_counts) {
        FrameTraffic t;
        t.rxFrames = c.rxTotal;
        t.txFrames = c.txTotal;
        t.rxRateHz = seconds > 0 ? double(c.rxPeriod) / seconds : 0.0;
        t.txRateHz = seconds > 0 ? double(c.txPeriod) / seconds : 0.0;
        out.perFrameId[id] = t;
        c.rxPeriod = c.txPeriod = 0;
    }
    out.busBitsPerSecond = seconds > 0 ? double(m_periodBits) / seconds : 0.0;
    out.busLoad = bitrate > 0 ? out.busBitsPerSecond / bitrate : 0.0;
    m_periodBits = 0;
    m_periodStartUs = nowUs;
}

} // namespace sare::devices
