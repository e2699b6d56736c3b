#pragma once
// Who the virtual subject is: height and body mass drawn from the spread of the
// paper's volunteers (N = 3, 179 ± 3.7 cm, 67.3 ± 8.7 kg), deterministic by seed.

#include <cstdint>

namespace sare::sim {

struct SubjectProfile {
    std::uint64_t seed = 1;
    double heightM = 1.79;
    double bodyMassKg = 67.3;

    // Normal draws, clipped to ±2.5 SD so no subject is implausible.
    static SubjectProfile fromSeed(std::uint64_t seed);
};

} // namespace sare::sim
