// sare replay (issue 21, docs/replay.md), the real binary on recordings `sare simulate` made:
// the recorded parameters reproduce the recording (exit 0, "REPRODUCED"); --params and --against
// replay other sets over the same lifts with the difference; bad parameter files, bad
// recordings and bad arguments exit 1 or 2 naming the file and the field, printing no result.
#include "tests/app/SareCli.h"

#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QTemporaryDir>
#include <QtTest>

using sare::test::runSare;

namespace {

void writeText(const QString &path, const QByteArray &text)
{
    QFile f(path);
    QVERIFY(f.open(QIODevice::WriteOnly));
    f.write(text);
}

} // namespace

class TestReplayCli : public QObject {
    Q_OBJECT
private slots:
    void initTestCase()
    {
        QVERIFY(m_dir.isValid());
        m_edf = m_dir.filePath(QStringLiteral("run.edf"));
        m_log = m_dir.filePath(QStringLiteral("run.log"));
        const auto r = runSare({QStringLiteral("simulate"), QStringLiteral("--scenario"),
                                QStringLiteral("loaded-assisted"), QStringLiteral("--duration"),
                                QStringLiteral("15"), QStringLiteral("--out"), m_edf,
                                QStringLiteral("--frame-log"), m_log, QStringLiteral("--json")});
        QCOMPARE(r.exitCode, 0);
        m_lifts = QJsonDocument::fromJson(r.out).object().value(QStringLiteral("lifts")).toInt();
        QVERIFY(m_lifts >= 3);
    }

    void testRecordedParametersReproduceTheRecording()
    {
        const auto r = runSare({QStringLiteral("replay"), m_edf, QStringLiteral("--json")});
        QCOMPARE(r.exitCode, 0);
        const QJsonObject o = QJsonDocument::fromJson(r.out).object();
        const QJsonObject v = o.value(QStringLiteral("validation")).toObject();
        QVERIFY(v.value(QStringLiteral("reproduced")).toBool());
        QVERIFY(v.value(QStringLiteral("recorded_changes")).toInt() >= 2 * m_lifts);
        QCOMPARE(v.value(QStringLiteral("tolerance_ms")).toDouble(), 2.0);
        QCOMPARE(o.value(QStringLiteral("recorded_parameters")).toString(),
                 QStringLiteral("recorded in the file"));
        const QJsonArray sets = o.value(QStringLiteral("sets")).toArray();
        QCOMPARE(sets.size(), 1);
        QCOMPARE(sets[0].toObject().value(QStringLiteral("lifts")).toArray().size(), m_lifts);
        const auto text = runSare({QStringLiteral("replay"), m_edf});
        QCOMPARE(text.exitCode, 0);
        QVERIFY(text.out.contains("REPRODUCED"));
        QVERIFY(text.out.contains("operator actions re-enacted: arm at"));
    }

    void testFrameLogIsReplayedToo()
    {
        const auto r = runSare({QStringLiteral("replay"), m_log, QStringLiteral("--json")});
        QCOMPARE(r.exitCode, 0);
        const QJsonObject o = QJsonDocument::fromJson(r.out).object();
        QCOMPARE(o.value(QStringLiteral("kind")).toString(), QStringLiteral("candump -L frame log"));
        QVERIFY(
            o.value(QStringLiteral("validation")).toObject().value(QStringLiteral("reproduced")).toBool());
        QCOMPARE(o.value(QStringLiteral("sets"))
                     .toArray()[0]
                     .toObject()
                     .value(QStringLiteral("lifts"))
                     .toArray()
                     .size(),
                 m_lifts);
    }

    void testAgainstGivesTheDifferenceLiftByLift()
    {
        const QString lower = m_dir.filePath(QStringLiteral("lower.json"));
        const QString slow = m_dir.filePath(QStringLiteral("slow.json"));
        writeText(lower, R"({"activation_pressure_kpa": 240})");
        // A saved parameter set file is taken as well as a plain object.
        writeText(slow, R"({"format": "sare-parameter-set", "schemaVersion": 1, "name": "slow",
                            "values": {"release_speed_mm_per_s": 8}})");
        const auto r = runSare({QStringLiteral("replay"), m_edf, QStringLiteral("--params"), lower,
                                QStringLiteral("--against"), slow, QStringLiteral("--json")});
        QCOMPARE(r.exitCode, 0);
        const QJsonObject o = QJsonDocument::fromJson(r.out).object();
        QVERIFY(!o.contains(QStringLiteral("validation"))); // only the recorded set is checked
        const QJsonArray sets = o.value(QStringLiteral("sets")).toArray();
        QCOMPARE(sets.size(), 2);
        QCOMPARE(sets[0].toObject().value(QStringLiteral("changed")).toArray()[0].toString(),
                 QStringLiteral("activation_pressure_kpa"));
        const QJsonArray diff = o.value(QStringLiteral("difference")).toArray();
        QCOMPARE(diff.size(), m_lifts);
        for (const QJsonValue &d : diff) {
            // 240 kPa activates deeper in the lift than 280 (the slow set keeps the recorded 280).
            QVERIFY(d.toObject().value(QStringLiteral("activation_shift_s")).toDouble() < 0);
            QVERIFY(d.toObject().value(QStringLiteral("assisting_s")).toDouble() > 0);
        }
    }

    void testBadParameterFilesAreRefusedNamingFileAndField_data()
    {
        QTest::addColumn<QByteArray>("content");
        QTest::addColumn<QString>("message");
        QTest::newRow("above the maximum") << QByteArray(R"({"activation_pressure_kpa": 900})")
                                           << "bad.json: activation_pressure_kpa: 900 is above the maximum";
        QTest::newRow("unknown key") << QByteArray(R"({"spring": 2})")
                                     << "bad.json: \"spring\": no controller parameter";
        QTest::newRow("not a number") << QByteArray(R"({"release_speed_mm_per_s": "fast"})")
                                      << "bad.json: \"release_speed_mm_per_s\": the value must be a number";
        QTest::newRow("not JSON") << QByteArray("activation=260") << "bad.json: not a JSON object";
        QTest::newRow("cross-check") << QByteArray(R"({"activation_pressure_kpa": 310})") << "bad.json: ";
    }

    void testBadParameterFilesAreRefusedNamingFileAndField()
    {
        QFETCH(QByteArray, content);
        QFETCH(QString, message);
        const QString bad = m_dir.filePath(QStringLiteral("bad.json"));
        writeText(bad, content);
        for (const QString &option : {QStringLiteral("--params"), QStringLiteral("--against")}) {
            const auto r = runSare({QStringLiteral("replay"), m_edf, option, bad});
            QCOMPARE(r.exitCode, 1);
            QVERIFY2(QString::fromUtf8(r.err).contains(message), r.err.constData());
            QVERIFY(r.out.isEmpty()); // nothing printed as a result
        }
    }

    // A trial's recording starts as the trial arms: the first re-pressurisation is left out of the
    // comparison (its head start is not in the file), the rest reproduced; with a subject model
    // the session's unassisted run beside it is found and the what-if E computed against it.
    void testTrialRecordingWithSubjectModel()
    {
        const QString out = m_dir.filePath(QStringLiteral("trial"));
        const auto trial =
            runSare({QStringLiteral("trial"), QStringLiteral("run"), QStringLiteral("--simulate"),
                     QStringLiteral("--subjects"), QStringLiteral("1"), QStringLiteral("--out"), out},
                    240000);
        QCOMPARE(trial.exitCode, 0);
        const QString slow = m_dir.filePath(QStringLiteral("slow-release.json"));
        writeText(slow, R"({"release_speed_mm_per_s": 8})");
        const auto r =
            runSare({QStringLiteral("replay"), out + QStringLiteral("/S01-loaded-assisted-1.edf"),
                     QStringLiteral("--subject-model"), QStringLiteral("builtin"), QStringLiteral("--mass"),
                     QStringLiteral("70"), QStringLiteral("--height"), QStringLiteral("1.75"),
                     QStringLiteral("--against"), slow, QStringLiteral("--json")});
        QCOMPARE(r.exitCode, 0);
        const QJsonObject o = QJsonDocument::fromJson(r.out).object();
        QVERIFY(
            o.value(QStringLiteral("validation")).toObject().value(QStringLiteral("reproduced")).toBool());
        QVERIFY(o.value(QStringLiteral("notes"))
                    .toArray()
                    .contains(QStringLiteral(
                        "the arm was under way as the recording started: the first re-pressurisation is "
                        "replayed but not compared")));
        const QJsonObject base = o.value(QStringLiteral("unassisted")).toObject();
        const QJsonArray files = base.value(QStringLiteral("files")).toArray();
        QCOMPARE(files.size(), 1);
        QVERIFY(files[0].toString().endsWith(QLatin1String("/S01-loaded-unassisted-1.edf")));
        const QJsonArray sets = o.value(QStringLiteral("sets")).toArray();
        const auto ePeak = [&](int i) {
            return sets[i]
                .toObject()
                .value(QStringLiteral("les_force"))
                .toObject()
                .value(QStringLiteral("against_unassisted_runs"))
                .toObject()
                .value(QStringLiteral("e_peak"))
                .toDouble(-1);
        };
        QVERIFY2(ePeak(0) > 0.0 && ePeak(0) < 0.5, qPrintable(QString::number(ePeak(0))));
        QVERIFY(ePeak(1) < ePeak(0)); // fluid left in the syringes: less force, less relief
        const QJsonObject lift = sets[0].toObject().value(QStringLiteral("lifts")).toArray()[0].toObject();
        QVERIFY(lift.value(QStringLiteral("les_peak_n")).toDouble() <
                lift.value(QStringLiteral("les_peak_unassisted_n")).toDouble());
        // --mass without --subject-model, and --subject-model without --mass, are usage errors.
        QCOMPARE(runSare({QStringLiteral("replay"), m_edf, QStringLiteral("--mass"), QStringLiteral("70")})
                     .exitCode,
                 2);
        QCOMPARE(runSare({QStringLiteral("replay"), m_edf, QStringLiteral("--subject-model"),
                          QStringLiteral("builtin")})
                     .exitCode,
                 2);
    }

    void testBadRecordingsAndArguments()
    {
        const QString csv = m_dir.filePath(QStringLiteral("emg.csv"));
        writeText(csv, "time_s,EMG\n0,1\n");
        auto r = runSare({QStringLiteral("replay"), csv});
        QCOMPARE(r.exitCode, 1);
        QVERIFY2(r.err.contains("emg.csv: neither an EDF+ recording nor a candump -L frame log"),
                 r.err.constData());
        QVERIFY(r.out.isEmpty());
        r = runSare({QStringLiteral("replay"), m_dir.filePath(QStringLiteral("absent.edf"))});
        QCOMPARE(r.exitCode, 1);
        QVERIFY(r.err.contains("absent.edf"));
        r = runSare({QStringLiteral("replay")});
        QCOMPARE(r.exitCode, 2);
        r = runSare({QStringLiteral("replay"), m_edf, QStringLiteral("--params")});
        QCOMPARE(r.exitCode, 2);
        r = runSare({QStringLiteral("replay"), m_edf, QStringLiteral("--speed"), QStringLiteral("3")});
        QCOMPARE(r.exitCode, 2);
        r = runSare({QStringLiteral("replay"), QStringLiteral("--help")});
        QCOMPARE(r.exitCode, 0);
        QVERIFY(r.out.contains("usage: sare replay RECORDING"));
    }

private:
    QTemporaryDir m_dir;
    QString m_edf, m_log;
    int m_lifts = 0;
};

QTEST_GUILESS_MAIN(TestReplayCli)
#include "tst_replaycli.moc"
