#include "devices/MonotonicClock.h"

#include <QElapsedTimer>

namespace sare::devices {

control::TimeUs monotonicNowUs()
{
    // Function-local static: initialised once, thread-safe; nsecsElapsed() only reads the clock.
    static const QElapsedTimer timer = [] {
        QElapsedTimer t;
        t.start();
        return t;
    }();
    return timer.nsecsElapsed() / 1000;
}

} // namespace sare::devices
