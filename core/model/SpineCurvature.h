#pragma once
// Spine curvature from SKS strain (DESIGN §4): a sensor at height h above the
// spine's neutral axis sees strain ε = κ h, so κ = ε/h, and over a sensor of
// length L the lumbar flexion is κ L.

namespace sare::model {

struct SpineCurvatureParameters {
    double sensorHeightMm = 60.0;  // h, per subject
    double sensorLengthMm = 300.0; // L, per subject
};

class SpineCurvature {
public:
    // Throws std::invalid_argument for a non-positive or non-finite h or L.
    explicit SpineCurvature(const SpineCurvatureParameters &parameters = {});
    const SpineCurvatureParameters &parameters() const { return m_p; }

    double curvaturePerM(double strainPct) const;    // κ = ε/h in 1/m
    double lumbarFlexionRad(double strainPct) const; // κ L
    double lumbarFlexionDeg(double strainPct) const;
    double strainPctForFlexionDeg(double flexionDeg) const;

private:
    SpineCurvatureParameters m_p;
};

} // namespace sare::model
