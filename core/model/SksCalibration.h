#pragma once
// Per-subject SKS calibration (DESIGN §4): a least-squares cubic
// strain(pressure) fitted to samples captured while fitting the suit, with R².

#include <QString>
#include <QVector>
#include <array>
#include <optional>

namespace sare::model {

struct SksCalibrationSample {
    double pressureKpa = 0.0;
    double strainPct = 0.0;
};

struct SksCalibrationLimits {
    int minSamples = 8;
    double minStrainSpanPct = 5.0;
    double minPressureSpanKpa = 5.0;
};

// strain(p) = c0 + c1 u + c2 u² + c3 u³ with u = (p − pressureCentreKpa) / pressureScaleKpa.
// Normalising the pressure keeps the least-squares problem well conditioned.
struct SksCubic {
    std::array<double, 4> coefficients{0.0, 0.0, 0.0, 0.0};
    double pressureCentreKpa = 0.0;
    double pressureScaleKpa = 1.0;
    double strainPctAt(double pressureKpa) const;
    double slopePctPerKpa(double pressureKpa) const;
};

class SksCalibration {
public:
    SksCalibration() = default; // invalid until fitted or restored
    // A stored calibration; fitted pressure range [minPressureKpa, maxPressureKpa].
    SksCalibration(const SksCubic &cubic, double minPressureKpa, double maxPressureKpa, double rSquared,
                   int sampleCount);

    bool isValid() const { return m_valid; }
    const SksCubic &cubic() const { return m_cubic; }
    double minPressureKpa() const { return m_minPressureKpa; }
    double maxPressureKpa() const { return m_maxPressureKpa; }
    double rSquared() const { return m_rSquared; }
    int sampleCount() const { return m_sampleCount; }

    double strainPctAt(double pressureKpa) const; // the cubic (extrapolates outside the fitted range)
    // Inverse over the fitted pressure range (monotone root find); nullopt when the strain is
    // not reached inside that range.
    std::optional<double> pressureKpaAt(double strainPct) const;

private:
    SksCubic m_cubic;
    double m_minPressureKpa = 0.0;
    double m_maxPressureKpa = 0.0;
    double m_rSquared = 0.0;
    int m_sampleCount = 0;
    bool m_valid = false;
};

struct SksCalibrationResult {
    bool ok = false;
    QString error; // why the samples were refused, when !ok
    SksCalibration calibration;
};

// Refuses (ok = false, error set) too few samples, NaN/inf values, too little strain or
// pressure span, and fits that are not monotone over the captured pressure range.
SksCalibrationResult fitSksCalibration(const QVector<SksCalibrationSample> &samples,
                                       const SksCalibrationLimits &limits = {});

} // namespace sare::model
