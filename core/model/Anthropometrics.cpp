#include "core/model/Anthropometrics.h"

#include <cmath>
#include <stdexcept>
#include <string>

namespace sare::model {

namespace {

// de Leva P. (1996) "Adjustments to Zatsiorsky-Seluyanov's segment inertia
// parameters", J. Biomech. 29(9):1223-1230, Table 4, MALE columns (reference
// subject 1741 mm, 73.0 kg). Lengths in mm for that subject; mass in % of body
// mass; CoM and radius of gyration in % of segment length, CoM measured from the
// first-named endpoint. Radius of gyration: de Leva's "transverse" column, which
// (as the trunk and head values show: the wide upper trunk has its LARGE radius in
// the "sagittal" column) belongs to the medio-lateral axis, i.e. flexion/extension.
// Head and upper trunk use the table's alternative C7-based definitions so the
// trunk segments stack along one axis (VERT-CERV-XYPH-OMPH-MIDH).
struct DeLevaRow {
    double lengthMm, massPct, comPct, gyrationPct;
};

DeLevaRow row(Segment segment)
{
    switch (segment) {
    case Segment::Head: return {242.9, 6.94, 50.02, 31.5};         // VERT-CERV (alternative)
    case Segment::Trunk: return {603.3, 43.46, 51.38, 30.6};       // CERV-MIDH (alternative)
    case Segment::UpperTrunk: return {242.1, 15.96, 50.66, 32.0};  // CERV-XYPH (alternative)
    case Segment::MiddleTrunk: return {215.5, 16.33, 45.02, 38.3}; // XYPH-OMPH
    case Segment::LowerTrunk: return {145.7, 11.17, 61.15, 55.1};  // OMPH-MIDH
    case Segment::UpperArm: return {281.7, 2.71, 57.72, 26.9};     // SJC-EJC
    case Segment::Forearm: return {268.9, 1.62, 45.74, 26.5};      // EJC-WJC
    case Segment::Hand: return {86.2, 0.61, 79.00, 51.3};          // WJC-MET3
    case Segment::Thigh: return {422.2, 14.16, 40.95, 32.9};       // HJC-KJC
    case Segment::Shank: return {434.0, 4.33, 44.59, 24.9};        // KJC-LMAL
    case Segment::Foot: return {258.1, 1.37, 44.15, 24.5};         // HEEL-TTIP
    }
    throw std::invalid_argument("Anthropometrics: unknown segment");
}

constexpr double kReferenceHeightMm = 1741.0;
constexpr double kUpperTrunkSuprasternaleMm =
    242.1 - 170.7; // CERV -> SUPR along the trunk (Table 4: SUPR-XYPH 170.7)

} // namespace

Anthropometrics::Anthropometrics(double bodyMassKg, double heightM) : m_massKg(bodyMassKg), m_heightM(heightM)
{
    if (!std::isfinite(bodyMassKg) || bodyMassKg < 20.0 || bodyMassKg > 300.0)
        throw std::invalid_argument("Anthropometrics: body mass " + std::to_string(bodyMassKg) +
                                    " kg is outside [20, 300] kg");
    if (!std::isfinite(heightM) || heightM < 1.0 || heightM > 2.5)
        throw std::invalid_argument("Anthropometrics: height " + std::to_string(heightM) +
                                    " m is outside [1.0, 2.5] m");
}

SegmentProperties Anthropometrics::segment(Segment segment) const
{
    const DeLevaRow r = row(segment);
    // Geometric scaling: lengths with stature, masses with body mass.
    SegmentProperties s;
    s.lengthM = r.lengthMm / kReferenceHeightMm * m_heightM;
    s.massKg = r.massPct / 100.0 * m_massKg;
    s.comFromProximalM = r.comPct / 100.0 * s.lengthM;
    const double gyrationM = r.gyrationPct / 100.0 * s.lengthM;
    s.inertiaAboutComKgM2 = s.massKg * gyrationM * gyrationM;
    return s;
}

// The paper's two links from the table (simplifications):
// - Link 1, pelvis = de Leva's lower trunk (OMPH-MIDH): the hip joint centre is taken at
//   MIDH and L5-S1 at the omphalion end. (Anatomically L5-S1 lies a little below the
//   omphalion level; the table has no L5-S1 landmark.)
// - Link 2 = middle trunk + upper trunk + head, rigid and stacked on one axis from L5-S1,
//   plus both arms. The shoulder is placed on that axis at the suprasternale level
//   (link length OMPH->SUPR = 215.5 + 170.7 mm for the reference subject).
// - The arms hang vertically from the shoulder and do not rotate with the trunk, so
//   their mass acts as a point mass at the shoulder (no rotational inertia); the
//   hand grip hangs upper arm + forearm + 79 % of the hand below the shoulder.
TwoLinkBody Anthropometrics::twoLinkBody() const
{
    const SegmentProperties pelvis = segment(Segment::LowerTrunk);
    const SegmentProperties middle = segment(Segment::MiddleTrunk);
    const SegmentProperties upper = segment(Segment::UpperTrunk);
    const SegmentProperties head = segment(Segment::Head);
    const SegmentProperties upperArm = segment(Segment::UpperArm);
    const SegmentProperties forearm = segment(Segment::Forearm);
    const SegmentProperties hand = segment(Segment::Hand);
    const double scale = m_heightM / kReferenceHeightMm; // m per reference mm

    TwoLinkBody body;
    // Link 1 runs hip (MIDH) -> L5-S1 (OMPH): de Leva measures the CoM from OMPH.
    body.pelvis.massKg = pelvis.massKg;
    body.pelvis.lengthM = pelvis.lengthM;
    body.pelvis.comFromProximalM = pelvis.lengthM - pelvis.comFromProximalM;
    body.pelvis.inertiaAboutComKgM2 = pelvis.inertiaAboutComKgM2;

    // Link 2 positions along the trunk axis, measured up from L5-S1 (OMPH).
    const double middleComM = middle.lengthM - middle.comFromProximalM; // table: from XYPH down
    const double xyphoidM = middle.lengthM;
    const double cervicaleM = xyphoidM + upper.lengthM;
    const double upperComM = cervicaleM - upper.comFromProximalM;                // table: from CERV down
    const double headComM = cervicaleM + (head.lengthM - head.comFromProximalM); // table: from VERT down
    const double shoulderM = cervicaleM - kUpperTrunkSuprasternaleMm * scale;

    body.armsMassKg = 2.0 * (upperArm.massKg + forearm.massKg + hand.massKg);
    body.armLengthM = upperArm.lengthM + forearm.lengthM + hand.comFromProximalM;

    struct Part {
        double massKg, positionM, inertiaKgM2;
    };
    const Part parts[] = {{middle.massKg, middleComM, middle.inertiaAboutComKgM2},
                          {upper.massKg, upperComM, upper.inertiaAboutComKgM2},
                          {head.massKg, headComM, head.inertiaAboutComKgM2},
                          {body.armsMassKg, shoulderM, 0.0}};
    double massKg = 0.0, moment = 0.0;
    for (const Part &p : parts) {
        massKg += p.massKg;
        moment += p.massKg * p.positionM;
    }
    const double comM = moment / massKg;
    double inertiaKgM2 = 0.0; // parallel-axis theorem about the composite CoM
    for (const Part &p : parts)
        inertiaKgM2 += p.inertiaKgM2 + p.massKg * (p.positionM - comM) * (p.positionM - comM);

    body.upperBody.massKg = massKg;
    body.upperBody.lengthM = shoulderM;
    body.upperBody.comFromProximalM = comM;
    body.upperBody.inertiaAboutComKgM2 = inertiaKgM2;
    return body;
}

} // namespace sare::model
