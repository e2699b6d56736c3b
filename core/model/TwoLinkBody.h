#pragma once
// Segment parameters of the paper's two-link stoop-lifting model (eq. 1), as
// produced by Anthropometrics and consumed by LinkedSegmentModel.

namespace sare::model {

struct LinkInertia {
    double massKg = 0.0;
    double lengthM = 0.0;             // proximal joint -> distal joint
    double comFromProximalM = 0.0;    // along the link
    double inertiaAboutComKgM2 = 0.0; // for rotation in the sagittal plane
};

struct TwoLinkBody {
    LinkInertia pelvis; // link 1: hip joint centre -> L5-S1
    LinkInertia
        upperBody; // link 2: L5-S1 -> shoulder; trunk + head + both arms (arms lumped at the shoulder)
    double armsMassKg = 0.0; // part of upperBody.massKg, hanging vertically from the shoulder
    double armLengthM = 0.0; // shoulder -> hand grip, arms hanging vertically
};

} // namespace sare::model
