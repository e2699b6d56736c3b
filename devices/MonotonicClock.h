#pragma once
// Host-monotonic time in microseconds: the time base of every received sample
// (control::TimeUs). One QElapsedTimer per process, started on first use, so stamps taken on
// different threads compare directly.

#include "core/control/SuitSignals.h"

namespace sare::devices {

control::TimeUs monotonicNowUs();

} // namespace sare::devices
