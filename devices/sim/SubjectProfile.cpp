#include "devices/sim/SubjectProfile.h"

#include "devices/sim/SimRandom.h"

#include <algorithm>

namespace sare::sim {

namespace {
constexpr double kHeightMeanM = 1.79, kHeightSdM = 0.037;
constexpr double kMassMeanKg = 67.3, kMassSdKg = 8.7;
constexpr double kClipSd = 2.5;
} // namespace

SubjectProfile SubjectProfile::fromSeed(std::uint64_t seed)
{
    SimRandom random(seed ^ 0x5EB7EC7ull);
    SubjectProfile p;
    p.seed = seed;
    p.heightM = kHeightMeanM + kHeightSdM * std::clamp(random.gaussian(), -kClipSd, kClipSd);
    p.bodyMassKg = kMassMeanKg + kMassSdKg * std::clamp(random.gaussian(), -kClipSd, kClipSd);
    return p;
}

} // namespace sare::sim
