#pragma once
// The GUI's one reader of the link's live buffers (devices::LiveSignals are
// single-consumer): drains them on a timer into a history of the last
// retention seconds per channel, which every screen reads (the live charts,
// fitting, the benchmarks). Screens never drain LiveSignals themselves.

#include "devices/LiveSignalBuffer.h"

#include <QObject>
#include <array>
#include <cstdint>
#include <optional>
#include <span>
#include <vector>

class QTimer;

namespace sare::devices {
struct LiveSignals;
}

namespace sare::ui {

enum class LiveChannel : int {
    PressureKpa,
    StrainPct,
    CurvaturePerM,
    LumbarFlexionDeg,
    StrokeMm,
    ThrustN,
    LinePressureMpa,
    StrokeCommandMm, // NaN while the controller holds or homes
    ControllerState, // control::ControllerState as a number
    Count
};
constexpr int kLiveChannelCount = int(LiveChannel::Count);

class LiveHistory : public QObject {
    Q_OBJECT
public:
    explicit LiveHistory(devices::LiveSignals &live, double retentionS = 900.0, QObject *parent = nullptr);

    void setDrainIntervalMs(int ms);
    void start();
    void stop();
    bool isRunning() const;

    // Drains every buffer; emits appended() when anything arrived. The timer calls it.
    bool drain();
    // Forgets everything (a new session starts its own time base).
    void clear();

    // Goes up at every drain() that brought samples and at clear(): a span taken from window() or
    // all() is valid while it stays the same.
    std::uint64_t revision() const { return m_revision; }
    // Samples with time in [t0S, t1S], in time order; valid until the next drain() or clear().
    std::span<const devices::LiveSample> window(LiveChannel channel, double t0S, double t1S) const;
    std::span<const devices::LiveSample> all(LiveChannel channel) const;
    std::optional<devices::LiveSample> latest(LiveChannel channel) const;
    // The newest sample time over all channels; 0 when empty.
    double latestTimeS() const { return m_latestTimeS; }
    double retentionS() const { return m_retentionS; }
    // Samples the link overwrote before the GUI drained them, over all channels.
    std::uint64_t dropped() const;

Q_SIGNALS:
    void appended();

private:
    struct Channel {
        devices::LiveSignalBuffer *buffer = nullptr;
        std::vector<devices::LiveSample> samples;
        std::size_t first = 0; // samples before it are older than the retention
    };
    void trim(Channel &channel);

    std::array<Channel, kLiveChannelCount> m_channels;
    double m_retentionS;
    double m_latestTimeS = 0.0;
    std::uint64_t m_revision = 0;
    QTimer *m_timer = nullptr;
};

} // namespace sare::ui
