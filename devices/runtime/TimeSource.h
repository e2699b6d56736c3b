#pragma once
// Where the session's "now" comes from (docs/architecture.md, "Time"): the
// host's monotonic clock on hardware, the simulated timeline in a lockstep
// run. The control loop and the recorder only ever see this interface, so no
// simulator type sits in the hardware path.

#include "core/control/SuitSignals.h"
#include "devices/MonotonicClock.h"

namespace sare::runtime {

class TimeSource {
public:
    virtual ~TimeSource() = default;
    virtual control::TimeUs nowUs() const = 0; // any thread
};

class MonotonicTimeSource final : public TimeSource {
public:
    control::TimeUs nowUs() const override { return devices::monotonicNowUs(); }
};

} // namespace sare::runtime
