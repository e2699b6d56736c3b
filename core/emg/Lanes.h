#pragma once
// Internal to the EMG engine: a 2-double SIMD vector (SSE2 on x86-64, NEON on
// AArch64, plain code elsewhere; GCC/Clang vector extensions), one
// independent signal or transform per lane. Each lane's arithmetic is the
// scalar arithmetic in the same order, so results do not depend on the lane.

#include <cstring>

namespace sare::emg::detail {

typedef double Lanes __attribute__((vector_size(16)));
typedef long long LaneMask __attribute__((vector_size(16)));

inline Lanes broadcast(double v)
{
    return Lanes{v, v};
}
inline Lanes loadPair(const double *p)
{
    Lanes v;
    std::memcpy(&v, p, sizeof v);
    return v;
}
inline void storePair(double *p, Lanes v)
{
    std::memcpy(p, &v, sizeof v);
}
inline Lanes absolute(Lanes v)
{
    const LaneMask noSign = {0x7fffffffffffffffLL, 0x7fffffffffffffffLL};
    return (Lanes)((LaneMask)v & noSign);
}

} // namespace sare::emg::detail
