#pragma once
// The one clock of a simulated closed loop, shared by the simulated suit and the
// host side (link timestamps, controller, safety timeouts), so every timeout is
// measured in simulated time.
//   RealTime: the host's monotonic clock (devices::monotonicNowUs, the 1x mode).
//   Stepped:  set by the simulation as it steps (fast mode, see SimulatedSuit.h);
//             time stands still between steps, so nothing times out spuriously
//             while the host is still catching up with frames already sent.
// Thread-safe: read from any thread.

#include "core/control/SuitSignals.h"
#include "devices/runtime/TimeSource.h"

#include <atomic>

namespace sare::sim {

class SimClock final : public runtime::TimeSource {
public:
    enum class Mode { RealTime, Stepped };
    explicit SimClock(Mode mode = Mode::Stepped) : m_mode(mode) {}

    Mode mode() const { return m_mode; }
    control::TimeUs nowUs() const override
    {
        if (m_mode == Mode::RealTime) // the host's monotonic clock itself, so host stamps compare
            return devices::monotonicNowUs();
        return m_steppedUs.load(std::memory_order_acquire);
    }
    // Stepped mode only: the simulation moves time forward (never back).
    void advanceTo(control::TimeUs timeUs)
    {
        if (timeUs > m_steppedUs.load(std::memory_order_relaxed))
            m_steppedUs.store(timeUs, std::memory_order_release);
    }

private:
    Mode m_mode;
    std::atomic<control::TimeUs> m_steppedUs{0};
};

} // namespace sare::sim
