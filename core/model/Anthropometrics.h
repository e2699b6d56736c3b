#pragma once
// Body segment parameters from de Leva (1996), male table, scaled from body
// mass and height, and the paper's two-link body built from them.

#include "core/model/TwoLinkBody.h"

namespace sare::model {

enum class Segment {
    Head,        // vertex -> C7 (head + neck)
    Trunk,       // C7 -> mid-hip
    UpperTrunk,  // C7 -> xiphoid
    MiddleTrunk, // xiphoid -> omphalion
    LowerTrunk,  // omphalion -> mid-hip (the pelvis)
    UpperArm,    // shoulder -> elbow, one side
    Forearm,     // elbow -> wrist, one side
    Hand,        // wrist -> 3rd metacarpale, one side
    Thigh,
    Shank,
    Foot,
};

struct SegmentProperties {
    double massKg = 0.0;
    double lengthM = 0.0;
    double comFromProximalM = 0.0;    // from the first-named (proximal/cranial) endpoint
    double inertiaAboutComKgM2 = 0.0; // about the transverse axis (sagittal-plane rotation)
};

class Anthropometrics {
public:
    // Throws std::invalid_argument for mass outside [20, 300] kg or height outside [1.0, 2.5] m.
    Anthropometrics(double bodyMassKg, double heightM);
    double bodyMassKg() const { return m_massKg; }
    double heightM() const { return m_heightM; }

    SegmentProperties segment(Segment segment) const;
    TwoLinkBody twoLinkBody() const;

private:
    double m_massKg;
    double m_heightM;
};

} // namespace sare::model
