#pragma once
// SKS (soft knitting sensor) geometric model: eq. 4-7 with Barlow's formula
// (eq. 6). Strain is given in percent throughout (20 = 20 %).

namespace sare::model {

// Reconstruction of Fig. 5b (the figure itself is not available)
// -------------------------------------------------------------
// One knitting element is taken as: a loop arc of radius g around a centre C1,
// then a straight segment that leaves the loop tangentially and crosses over to
// the next loop (centre C2, in the other layer) — a crossing tangent of two equal
// circles, which passes through the midpoint M of C1C2 — plus the knot arc.
// Eq. 7's straight term sqrt((d_1² + d_2²)/4 − g²) is exactly the tangent length
// from M to a circle of radius g whose centre lies |C1M| = ½ sqrt(d_1² + d_2²) away,
// so we read d_1, d_2 as the horizontal and vertical offsets C1 -> C2 (the paper
// calls them "half distances"; the formula only fits the full offsets).
// Angles, in degrees, from that tangent geometry:
//   φ_i = inclination of the centre line C1C2 from the vertical = atan(d_1 / d_2);
//   φ_d = angle at C1 between the centre line and the radius to the tangent point
//       = acos(g / |C1M|) (the radius is perpendicular to the tangent);
// so the loop arc from the knot to the tangent point spans 180° − φ_d − φ_c − φ_i,
// the numerator/denominator arc term of eq. 7. Stretched: d_2 -> d_2 + Δd,
// g_i -> g_p, giving φ_i', φ_d'. Eq. 4 gives Δd; eq. 5 (as printed, solved for
// g_p) gives g_p²  = Δd²/4 + (d_1² + d_2²)/4 − (1 + ε)² ((d_1² + d_2²)/4 − g_i²).
//
// Pressure: eq. 7 gives R = P/P' = (stretched path)/(initial path). Barlow (eq. 6),
// P = 2TS/D, with the coil holding D and the wall volume constant (T ∝ 1/length),
// gives P' = P / R: the pure geometric model. With any tangent geometry that stays
// valid up to 25 % strain, R(20 %) is at most about 1.18 (the loops unfold, so the
// tube stretches less than the sensor), i.e. P'(20 %) >= 255 kPa rather than the
// paper's 210 kPa. We therefore keep the geometry and add ONE calibrated term, an
// exponent n: P' = P R^-n. n = 1 is pure Barlow; n absorbs what the model leaves
// out (fluid and tube compliance, the "delay" the paper mentions).
//
// Defaults: d_1 = d_2 = 6 mm, g_i = 4 mm, φ_c = 10° (a tight knit: tangent 1.41 mm,
// φ_i = 45°, φ_d = 19.5°). R(20 %) = 1.15006, pure Barlow P'(20 %) = 260.9 kPa;
// n = ln(300/210) / ln(1.15006) = 2.551 passes through 210 kPa (average sensitivity
// 4.50 kPa per %). The curve stays monotone to 25 % (188.7 kPa).
struct SksParameters {
    double d1Mm = 6.0;                 // d_1, horizontal offset between the centres of two loops
    double d2Mm = 6.0;                 // d_2, vertical offset between the centres of two loops
    double loopRadiusMm = 4.0;         // g_i, radius of the semicircle, unstretched
    double knotAngleDeg = 10.0;        // φ_c, angle between knot position and the vertical
    double initialPressureKpa = 300.0; // P, upright (0 % strain)
    double pressureExponent = 2.551;   // n in P' = P R^-n, calibrated (above); 1 = pure Barlow
    double maxStrainPct = 25.0;        // valid range [0, maxStrainPct]; the paper measures to 20 %
    // = SksParameters{}: reproduces 300 kPa / 210 kPa at 20 % / 4.50 kPa per %.
    static SksParameters paperDefaults();
};

// The tube path of one knitting element at a strain (Fig. 5b reconstruction).
struct SksElementGeometry {
    double strainPct = 0.0;
    double deltaDMm = 0.0;       // Δd, eq. 4
    double loopRadiusMm = 0.0;   // g_p, eq. 5 (g_i at 0 %)
    double inclinationDeg = 0.0; // φ_i (φ_i' when stretched)
    double departureDeg = 0.0;   // φ_d (φ_d' when stretched)
    double arcMm = 0.0;          // loop arc between knot and tangent point
    double tangentMm = 0.0;      // straight half segment between loops
    double knotMm = 0.0;         // knot arc 2 g_i φ_c
    double pathLengthMm() const { return arcMm + tangentMm + knotMm; }
};

// Throws std::invalid_argument for a strain outside [0, maxStrainPct] or a pressure
// outside the model's range; the constructor rejects geometry that has no tangent.
class SksSensorModel {
public:
    explicit SksSensorModel(const SksParameters &parameters = SksParameters::paperDefaults());
    const SksParameters &parameters() const { return m_p; }
    double maxStrainPct() const { return m_p.maxStrainPct; }

    SksElementGeometry geometryAt(double strainPct) const;
    double pathLengthRatio(double strainPct) const; // P/P' of eq. 7 (stretched / initial path)
    double pressureKpa(double strainPct) const;
    // Local sensitivity -dP/dε in kPa per % (positive: pressure falls as strain grows).
    double sensitivityKpaPerPct(double strainPct) const;
    // (P(from) - P(to)) / (to - from); paper: 4.50 kPa per % over 0-20 %.
    double averageSensitivityKpaPerPct(double fromPct = 0.0, double toPct = 20.0) const;
    // Inverse of pressureKpa (monotone solve), pressure in [pressureKpa(maxStrainPct), P].
    double strainPct(double pressureKpa) const;

private:
    void checkStrain(double strainPct) const;
    SksParameters m_p;
};

} // namespace sare::model
