#pragma once
// What a SuitLink reports about its bus every statistics period: frames per ID and their
// rates, codec rejects, bus errors, the bus-load estimate and which nodes are online.

#include "core/control/SuitSignals.h"
#include "devices/FrameCodec.h"
#include "devices/SuitMessages.h"

#include <QCanBusFrame>
#include <QMetaType>
#include <array>
#include <cstdint>
#include <map>

namespace sare::devices {

struct FrameTraffic {
    std::uint64_t rxFrames = 0; // since the link was created
    std::uint64_t txFrames = 0;
    double rxRateHz = 0.0; // over the last statistics period
    double txRateHz = 0.0;
};

struct LinkStatistics {
    control::TimeUs atUs = 0;
    std::map<std::uint32_t, FrameTraffic> perFrameId; // every ID seen or sent
    CodecCounters codec;                              // decoder accepts/rejects by reason
    std::uint64_t busErrors = 0;                      // error frames and device errors
    std::uint64_t txFailed = 0;                       // writeFrame refused by the device
    std::uint64_t txDropped = 0;                      // sends while not connected
    std::uint64_t reconnects = 0;                     // successful connects after a loss
    double busBitsPerSecond = 0.0; // worst-case stuffed bits of all frames seen + sent, last period
    double busLoad = 0.0;          // busBitsPerSecond / bitrate
    std::array<bool, kNodeCount> nodeOnline{}; // index NodeId - 1
    bool online(NodeId node) const { return nodeOnline[static_cast<int>(node) - 1]; }
};

// Accumulates traffic between snapshots. Lives on the link thread.
class TrafficMeter {
public:
    void countRx(const QCanBusFrame &frame);
    void countTx(const QCanBusFrame &frame);
    // Fills perFrameId, busBitsPerSecond and busLoad for the period since the last call.
    void snapshot(control::TimeUs nowUs, int bitrate, LinkStatistics &out);

private:
    struct Counts {
        std::uint64_t rxTotal = 0, txTotal = 0, rxPeriod = 0, txPeriod = 0;
    };
    std::map<std::uint32_t, Counts> m_counts;
    std::uint64_t m_periodBits = 0;
    control::TimeUs m_periodStartUs = -1;
};

} // namespace sare::devices

Q_DECLARE_METATYPE(sare::devices::LinkStatistics)
