#include "core/model/SksCalibration.h"
#include "core/model/SksSensorModel.h"

#include <QTest>
#include <cmath>
#include <random>

using sare::model::fitSksCalibration;
using sare::model::SksCalibrationSample;
using sare::model::SksSensorModel;

namespace {

// A known monotone cubic strain(pressure), t = p - 300 kPa.
double knownStrainPct(double pressureKpa)
{
    const double t = pressureKpa - 300.0;
    return -0.15 * t + 4.0e-4 * t * t + 1.0e-6 * t * t * t;
}

QVector<SksCalibrationSample> noisySamples(int count, double noisePct, unsigned seed)
{
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> pressure(205.0, 300.0);
    std::normal_distribution<double> noise(0.0, noisePct);
    QVector<SksCalibrationSample> samples;
    for (int i = 0; i < count; ++i) {
        const double p = pressure(rng);
        samples.append({p, knownStrainPct(p) + noise(rng)});
    }
    return samples;
}

} // namespace

class TestSksCalibration : public QObject {
    Q_OBJECT
private Q_SLOTS:
    void testRecoversKnownCubicFromNoisySamples()
    {
        const auto result = fitSksCalibration(noisySamples(200, 0.1, 1234u));
        QVERIFY2(result.ok, qPrintable(result.error));
        const auto &cal = result.calibration;
        QVERIFY(cal.isValid());
        QCOMPARE(cal.sampleCount(), 200);
        // Agreement at five pressures pins all four coefficients; 0.1 % noise, tolerance 0.08 %.
        for (double p : {210.0, 230.0, 250.0, 275.0, 295.0})
            QVERIFY2(
                std::abs(cal.strainPctAt(p) - knownStrainPct(p)) < 0.08,
                qPrintable(
                    QString("p=%1 fit=%2 true=%3").arg(p).arg(cal.strainPctAt(p)).arg(knownStrainPct(p))));
        qInfo("R² = %.6f", cal.rSquared());
        QVERIFY(cal.rSquared() > 0.999 && cal.rSquared() < 1.0);
    }
    void testExactCubicGivesUnitRSquared()
    {
        const auto result = fitSksCalibration(noisySamples(20, 0.0, 7u));
        QVERIFY(result.ok);
        QVERIFY(std::abs(result.calibration.rSquared() - 1.0) < 1e-12);
        QVERIFY(std::abs(result.calibration.strainPctAt(250.0) - knownStrainPct(250.0)) < 1e-9);
    }
    void testNoisierSamplesLowerRSquared()
    {
        const double quiet = fitSksCalibration(noisySamples(200, 0.1, 99u)).calibration.rSquared();
        const double noisy = fitSksCalibration(noisySamples(200, 1.0, 99u)).calibration.rSquared();
        QVERIFY(noisy < quiet);
        QVERIFY(noisy > 0.9);
    }
    void testFitsTheSensorModelCurve()
    {
        const SksSensorModel sks;
        QVector<SksCalibrationSample> samples;
        for (double e = 0.0; e <= 20.0; e += 0.5)
            samples.append({sks.pressureKpa(e), e});
        const auto result = fitSksCalibration(samples);
        QVERIFY2(result.ok, qPrintable(result.error));
        QVERIFY(result.calibration.rSquared() > 0.9999);
        QVERIFY(std::abs(result.calibration.strainPctAt(210.0) - 20.0) < 0.05);
    }
    void testPressureAtInvertsStrainAt()
    {
        const auto cal = fitSksCalibration(noisySamples(100, 0.1, 5u)).calibration;
        const double lo = cal.minPressureKpa(), hi = cal.maxPressureKpa();
        QVERIFY(lo < 210.0 && hi > 295.0);
        for (double p : {lo, 240.0, 281.0, hi}) {
            const auto back = cal.pressureKpaAt(cal.strainPctAt(p));
            QVERIFY(back.has_value());
            QVERIFY(std::abs(*back - p) < 1e-6);
        }
        QVERIFY(!cal.pressureKpaAt(80.0).has_value()); // far beyond the captured flexion
        QVERIFY(!cal.pressureKpaAt(std::nan("")).has_value());
    }
    void testRefusesTooFewSamples()
    {
        const auto result = fitSksCalibration(noisySamples(7, 0.1, 3u));
        QVERIFY(!result.ok);
        QVERIFY(!result.calibration.isValid());
        QVERIFY2(result.error.contains("7 samples"), qPrintable(result.error));
    }
    void testRefusesTooLittleStrainSpan()
    {
        QVector<SksCalibrationSample> samples;
        for (int i = 0; i < 20; ++i)
            samples.append({300.0 - i, 0.2 * i}); // 3.8 % span
        const auto result = fitSksCalibration(samples);
        QVERIFY(!result.ok);
        QVERIFY2(result.error.contains("strain"), qPrintable(result.error));
    }
    void testRefusesTooLittlePressureSpan()
    {
        QVector<SksCalibrationSample> samples;
        for (int i = 0; i < 20; ++i)
            samples.append({300.0 - 0.1 * i, 1.0 * i}); // 1.9 kPa span
        const auto result = fitSksCalibration(samples);
        QVERIFY(!result.ok);
        QVERIFY2(result.error.contains("kPa"), qPrintable(result.error));
    }
    void testRefusesNaNSample()
    {
        auto samples = noisySamples(30, 0.1, 11u);
        samples[12].pressureKpa = std::nan("");
        const auto result = fitSksCalibration(samples);
        QVERIFY(!result.ok);
        QVERIFY2(result.error.contains("sample 12") && result.error.contains("pressure"),
                 qPrintable(result.error));
        samples[12].pressureKpa = 250.0;
        samples[3].strainPct = INFINITY;
        QVERIFY(fitSksCalibration(samples).error.contains("sample 3"));
    }
    void testRefusesNonMonotoneFit()
    {
        QVector<SksCalibrationSample> samples;
        for (double p = 210.0; p <= 300.0; p += 5.0)
            samples.append({p, 20.0 - 0.01 * (p - 255.0) * (p - 255.0)}); // rises then falls
        const auto result = fitSksCalibration(samples);
        QVERIFY(!result.ok);
        QVERIFY2(result.error.contains("monotone"), qPrintable(result.error));
    }
    void testRestoredCalibrationRejectsBadValues()
    {
        sare::model::SksCubic cubic;
        cubic.pressureScaleKpa = 0.0;
        QVERIFY_THROWS_EXCEPTION(std::invalid_argument,
                                 sare::model::SksCalibration(cubic, 200.0, 300.0, 0.99, 10));
        cubic.pressureScaleKpa = 45.0;
        QVERIFY_THROWS_EXCEPTION(std::invalid_argument,
                                 sare::model::SksCalibration(cubic, 300.0, 200.0, 0.99, 10));
    }
};

QTEST_APPLESS_MAIN(TestSksCalibration)
#include "tst_skscalibration.moc"
