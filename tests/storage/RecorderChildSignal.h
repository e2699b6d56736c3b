#pragma once
// The waveform recorder_child writes and tst_recorderkill checks after the kill.
#include <cmath>

namespace sare::storage::test {

// SKS pressure in kPa at sample index i of a 500 Hz channel: a slow "lift" cycle.
inline double childPressureKpa(long long i)
{
    return 300.0 - 90.0 * std::sin(2.0 * 3.14159265358979323846 * 0.2 * double(i) / 500.0);
}
// Annotation k of the child is made at this onset.
inline double childMarkOnsetS(int k)
{
    return 0.25 * k;
}

} // namespace sare::storage::test
