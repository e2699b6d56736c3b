#include "core/model/SksCalibration.h"

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace sare::model {

double SksCubic::strainPctAt(double pressureKpa) const
{
    const double u = (pressureKpa - pressureCentreKpa) / pressureScaleKpa;
    const auto &c = coefficients;
    return c[0] + u * (c[1] + u * (c[2] + u * c[3]));
}

double SksCubic::slopePctPerKpa(double pressureKpa) const
{
    const double u = (pressureKpa - pressureCentreKpa) / pressureScaleKpa;
    const auto &c = coefficients;
    return (c[1] + u * (2.0 * c[2] + u * 3.0 * c[3])) / pressureScaleKpa;
}

SksCalibration::SksCalibration(const SksCubic &cubic, double minPressureKpa, double maxPressureKpa,
                               double rSquared, int sampleCount)
    : m_cubic(cubic), m_minPressureKpa(minPressureKpa), m_maxPressureKpa(maxPressureKpa),
      m_rSquared(rSquared), m_sampleCount(sampleCount), m_valid(true)
{
    bool finite = std::isfinite(cubic.pressureCentreKpa) && std::isfinite(cubic.pressureScaleKpa) &&
                  std::isfinite(minPressureKpa) && std::isfinite(maxPressureKpa) && std::isfinite(rSquared);
    for (double c : cubic.coefficients)
        finite = finite && std::isfinite(c);
    if (!finite)
        throw std::invalid_argument("SksCalibration: a coefficient or range value is not a finite number");
    if (!(cubic.pressureScaleKpa > 0.0))
        throw std::invalid_argument("SksCalibration: pressure scale must be positive");
    if (!(maxPressureKpa > minPressureKpa))
        throw std::invalid_argument("SksCalibration: fitted pressure range is empty");
}

double SksCalibration::strainPctAt(double pressureKpa) const
{
    return m_cubic.strainPctAt(pressureKpa);
}

std::optional<double> SksCalibration::pressureKpaAt(double strainPct) const
{
    if (!m_valid || !std::isfinite(strainPct))
        return std::nullopt;
    double lo = m_minPressureKpa, hi = m_maxPressureKpa;
    double fLo = strainPctAt(lo) - strainPct;
    const double fHi = strainPctAt(hi) - strainPct;
    if (fLo == 0.0)
        return lo;
    if (fHi == 0.0)
        return hi;
    if ((fLo > 0.0) == (fHi > 0.0))
        return std::nullopt; // not reached inside the fitted range
    // The fit is monotone over the range (checked when fitted): bisection converges.
    for (int i = 0; i < 200 && hi - lo > 1.0e-10; ++i) {
        const double mid = 0.5 * (lo + hi);
        const double fMid = strainPctAt(mid) - strainPct;
        if ((fMid > 0.0) == (fLo > 0.0)) {
            lo = mid;
            fLo = fMid;
        } else {
            hi = mid;
        }
    }
    return 0.5 * (lo + hi);
}

namespace {

SksCalibrationResult refuse(const QString &why)
{
    SksCalibrationResult r;
    r.error = QStringLiteral("SKS calibration refused: %1").arg(why);
    return r;
}

// Strict monotonicity of c0 + c1 u + c2 u² + c3 u³ on u ∈ [-1, 1]: the derivative keeps one sign.
bool monotoneOnUnitInterval(const std::array<double, 4> &c)
{
    const auto slope = [&](double u) { return c[1] + 2.0 * c[2] * u + 3.0 * c[3] * u * u; };
    double lo = std::min(slope(-1.0), slope(1.0));
    double hi = std::max(slope(-1.0), slope(1.0));
    if (c[3] != 0.0) {
        const double vertex = -c[2] / (3.0 * c[3]);
        if (vertex > -1.0 && vertex < 1.0) {
            lo = std::min(lo, slope(vertex));
            hi = std::max(hi, slope(vertex));
        }
    }
    return lo > 0.0 || hi < 0.0;
}

} // namespace

SksCalibrationResult fitSksCalibration(const QVector<SksCalibrationSample> &samples,
                                       const SksCalibrationLimits &limits)
{
    const int minSamples = std::max(limits.minSamples, 4); // a cubic has four coefficients
    if (samples.size() < minSamples)
        return refuse(
            QStringLiteral("%1 samples, at least %2 are needed").arg(samples.size()).arg(minSamples));

    double pMin = INFINITY, pMax = -INFINITY, sMin = INFINITY, sMax = -INFINITY;
    for (qsizetype i = 0; i < samples.size(); ++i) {
        const SksCalibrationSample &s = samples.at(i);
        if (!std::isfinite(s.pressureKpa) || !std::isfinite(s.strainPct))
            return refuse(QStringLiteral("sample %1 has a non-finite %2")
                              .arg(i)
                              .arg(std::isfinite(s.pressureKpa) ? QStringLiteral("strain")
                                                                : QStringLiteral("pressure")));
        pMin = std::min(pMin, s.pressureKpa);
        pMax = std::max(pMax, s.pressureKpa);
        sMin = std::min(sMin, s.strainPct);
        sMax = std::max(sMax, s.strainPct);
    }
    if (sMax - sMin < limits.minStrainSpanPct)
        return refuse(
            QStringLiteral("samples span %1 % strain, at least %2 % is needed (capture full flexion)")
                .arg(sMax - sMin, 0, 'f', 2)
                .arg(limits.minStrainSpanPct));
    if (pMax - pMin < limits.minPressureSpanKpa)
        return refuse(QStringLiteral("samples span %1 kPa of pressure, at least %2 kPa is needed")
                          .arg(pMax - pMin, 0, 'f', 2)
                          .arg(limits.minPressureSpanKpa));

    SksCubic cubic;
    cubic.pressureCentreKpa = 0.5 * (pMin + pMax);
    cubic.pressureScaleKpa = 0.5 * (pMax - pMin);

    const Eigen::Index n = samples.size();
    Eigen::MatrixXd design(n, 4);
    Eigen::VectorXd strain(n);
    for (Eigen::Index i = 0; i < n; ++i) {
        const double u = (samples.at(i).pressureKpa - cubic.pressureCentreKpa) / cubic.pressureScaleKpa;
        design(i, 0) = 1.0;
        design(i, 1) = u;
        design(i, 2) = u * u;
        design(i, 3) = u * u * u;
        strain(i) = samples.at(i).strainPct;
    }
    // Column-pivoted Householder QR on the normalised design matrix: no normal equations.
    const Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr(design);
    if (qr.rank() < 4)
        return refuse(QStringLiteral("samples hold fewer than four distinct pressures"));
    const Eigen::Vector4d c = qr.solve(strain);
    cubic.coefficients = {c(0), c(1), c(2), c(3)};
    if (!monotoneOnUnitInterval(cubic.coefficients))
        return refuse(QStringLiteral("the fitted cubic is not monotone over %1-%2 kPa (check the samples)")
                          .arg(pMin, 0, 'f', 1)
                          .arg(pMax, 0, 'f', 1));

    const double meanStrain = strain.mean();
    const double ssTotal = (strain.array() - meanStrain).square().sum();
    const double ssResidual = (design * c - strain).squaredNorm();
    const double rSquared = 1.0 - ssResidual / ssTotal;

    SksCalibrationResult result;
    result.ok = true;
    result.calibration = SksCalibration(cubic, pMin, pMax, rSquared, int(n));
    return result;
}

} // namespace sare::model
