// `sare model sks|msam|lift` end to end: the built binary, its JSON and its exit codes.
#include "tests/app/SareCli.h"
#include <QJsonDocument>
#include <QJsonObject>
#include <QProcess>
#include <QTest>
#include <cmath>
#include <numbers>

namespace {

using Run = sare::test::CliRun;
using sare::test::runSare;

QJsonObject runJson(const QStringList &args)
{
    const Run r = runSare(args);
    if (r.exitCode != 0)
        qWarning("exit %d: %s", r.exitCode, r.err.constData());
    QJsonParseError error{};
    const QJsonDocument doc = QJsonDocument::fromJson(r.out, &error);
    if (error.error != QJsonParseError::NoError || !doc.isObject())
        qWarning("not a JSON object: %s", r.out.constData());
    return doc.object();
}

bool near(const QJsonObject &o, const char *key, double expected, double tolerance)
{
    const QJsonValue v = o.value(QLatin1String(key));
    if (!v.isDouble()) {
        qWarning("missing numeric field %s", key);
        return false;
    }
    if (std::abs(v.toDouble() - expected) > tolerance) {
        qWarning("%s = %.6f, expected %.6f ± %g", key, v.toDouble(), expected, tolerance);
        return false;
    }
    return true;
}

} // namespace

class TestModelCli : public QObject {
    Q_OBJECT
private Q_SLOTS:
    void testSksJsonCarriesPaperFigures()
    {
        const QJsonObject o = runJson({"model", "sks", "--strain", "20", "--json"});
        QVERIFY(near(o, "strain_pct", 20.0, 0.0));
        QVERIFY(near(o, "pressure_kpa", 210.0, 0.05));
        QVERIFY(near(o, "average_sensitivity_kpa_per_pct", 4.50, 0.005));
        QVERIFY(near(o, "sensitivity_kpa_per_pct", 4.5, 1.0)); // local slope near the average
        QVERIFY(near(o, "curvature_per_m", 10.0 / 3.0, 1e-9));
        QVERIFY(near(o, "lumbar_flexion_deg", 57.0, 0.5));
        const QJsonObject upright = runJson({"model", "sks", "--strain", "0", "--json"});
        QVERIFY(near(upright, "pressure_kpa", 300.0, 1e-6));
    }
    void testSksUsesPerSubjectSensorGeometry()
    {
        const QJsonObject o = runJson({"model", "sks", "--strain", "10", "--sensor-height-mm", "50",
                                       "--sensor-length-mm", "250", "--json"});
        QVERIFY(near(o, "curvature_per_m", 2.0, 1e-9));
        QVERIFY(near(o, "lumbar_flexion_deg", 0.5 * 180.0 / std::numbers::pi, 1e-6));
    }
    void testMsamJsonCarriesPaperFigures()
    {
        const QJsonObject o = runJson({"model", "msam", "--elongation-mm", "60", "--json"});
        QVERIFY(near(o, "force_per_muscle_n", 10.0, 0.002));
        QVERIFY(near(o, "force_total_n", 50.0, 0.01));
        QVERIFY(near(o, "pressure_mpa", 3.81, 0.005));
        QVERIFY(near(o, "thrust_n", 1055.2, 0.05));
        QVERIFY(near(o, "stroke_mm", 36.1, 0.05));
        QVERIFY(near(o, "volume_ml", 2.0, 1e-9));
        QVERIFY(near(o, "total_volume_ml", 10.0, 1e-9));
    }
    void testLiftJsonEchoesInputsAndAssistLowersLumbarTorque()
    {
        const QStringList base{"model",     "lift", "--body-mass",  "67.3", "--height", "1.79", "--load", "5",
                               "--hip-deg", "45",   "--lumbar-deg", "0",    "--json"};
        const QJsonObject plain = runJson(base);
        const QJsonObject assisted = runJson(base + QStringList{"--assist-n", "50"});
        QVERIFY(near(plain, "body_mass_kg", 67.3, 1e-12));
        QVERIFY(near(plain, "load_kg", 5.0, 0.0));
        QVERIFY(near(plain, "trunk_inclination_deg", 45.0, 0.0));
        QVERIFY(near(plain, "assist_torque_nm", 0.0, 0.0));
        const double lumbar = plain.value("lumbar_torque_nm").toDouble();
        QVERIFY(lumbar > 0.0);
        QVERIFY(near(plain, "les_force_n", plain.value("les_share").toDouble() * lumbar / 0.06, 1e-6));
        QVERIFY(plain.value("hip_torque_nm").toDouble() > lumbar); // the hip also carries the pelvis
        // 50 N at the 0.06 m arm: 3 N·m less lumbar torque and exactly 50 N less LES force.
        QVERIFY(near(assisted, "assist_torque_nm", 3.0, 1e-12));
        QVERIFY(near(assisted, "lumbar_torque_nm", lumbar - 3.0, 1e-9));
        QVERIFY(near(assisted, "les_force_n", plain.value("les_force_n").toDouble() - 50.0, 1e-6));
        QVERIFY(near(assisted, "hip_torque_nm", plain.value("hip_torque_nm").toDouble(), 1e-9));
    }
    void testTextOutputIsAnAlignedTable()
    {
        const Run r = runSare({"model", "msam", "--elongation-mm", "60"});
        QCOMPARE(r.exitCode, 0);
        const QStringList lines = QString::fromUtf8(r.out).split('\n', Qt::SkipEmptyParts);
        QVERIFY(lines.size() >= 6);
        QVERIFY(lines.first().startsWith("elongation_mm"));
        // Values right-aligned in one column: each line's value ends at the same offset.
        const auto valueEnd = [](const QString &line) {
            const QStringList parts = line.split(' ', Qt::SkipEmptyParts);
            return line.indexOf(parts.at(1)) + parts.at(1).size();
        };
        for (const QString &line : lines)
            QCOMPARE(valueEnd(line), valueEnd(lines.first()));
        QVERIFY(QString::fromUtf8(r.out).contains("thrust_n"));
    }
    void testHelpPrintsUsageAndExitsZero()
    {
        for (const QStringList &args : {QStringList{"model", "--help"}, QStringList{"model", "sks", "--help"},
                                        QStringList{"model", "lift", "--help"}}) {
            const Run r = runSare(args);
            QCOMPARE(r.exitCode, 0);
            QVERIFY(r.out.contains("usage: sare model"));
        }
    }
    void testBadArgumentsExitTwoWithMessage_data()
    {
        QTest::addColumn<QStringList>("args");
        QTest::addColumn<QString>("message");
        QTest::newRow("text strain") << QStringList{"model", "sks", "--strain", "abc"}
                                     << "'abc' is not a number";
        QTest::newRow("strain beyond range") << QStringList{"model", "sks", "--strain", "30"} << "--strain";
        QTest::newRow("missing strain")
            << QStringList{"model", "sks", "--json"} << "missing required option --strain";
        QTest::newRow("elongation beyond range")
            << QStringList{"model", "msam", "--elongation-mm", "90"} << "--elongation-mm";
        QTest::newRow("negative mass")
            << QStringList{"model",  "lift", "--body-mass", "-67", "--height",     "1.79",
                           "--load", "5",    "--hip-deg",   "45",  "--lumbar-deg", "0"}
            << "--body-mass";
        QTest::newRow("unknown option")
            << QStringList{"model", "msam", "--elongation", "60"} << "unknown option";
        QTest::newRow("unknown subcommand")
            << QStringList{"model", "spine"} << "unknown model subcommand 'spine'";
        QTest::newRow("no subcommand") << QStringList{"model"} << "needs a subcommand";
    }
    void testBadArgumentsExitTwoWithMessage()
    {
        QFETCH(QStringList, args);
        QFETCH(QString, message);
        const Run r = runSare(args);
        QCOMPARE(r.exitCode, 2);
        QVERIFY(r.out.isEmpty());
        const QString err = QString::fromUtf8(r.err);
        QVERIFY2(err.contains(message), qPrintable(err));
        QVERIFY2(err.contains("usage: sare model"), qPrintable(err));
    }
};

QTEST_GUILESS_MAIN(TestModelCli)
#include "tst_modelcli.moc"
