// Reading a recording for a replay (devices/replay/RecordedSessionFile.h): what is not a suit
// session is refused with the file and the field named, never replayed as if it were one.
#include "core/storage/EdfRecorder.h"
#include "devices/replay/RecordedSessionFile.h"
#include "devices/runtime/RecordingSetup.h"

#include <QFile>
#include <QTemporaryDir>
#include <QtTest>

using namespace sare;
using namespace sare::replay;

namespace {

storage::EdfChannelSpec spec(const char *label, const char *unit, double rate, double min, double max)
{
    storage::EdfChannelSpec s;
    s.label = QString::fromLatin1(label);
    s.physicalUnit = QString::fromLatin1(unit);
    s.sampleRateHz = rate;
    s.physicalMin = min;
    s.physicalMax = max;
    return s;
}

// Two seconds of a channel set, with the given annotations at the file's zero.
void writeEdf(const QString &path, const std::vector<storage::EdfChannelSpec> &channels,
              const QStringList &annotations = {})
{
    storage::EdfRecorder recorder;
    QVERIFY2(recorder.open(path, channels, {}), qPrintable(recorder.errorString()));
    for (const QString &text : annotations)
        QVERIFY(recorder.annotate(0.0, 0.0, text));
    for (int chunk = 0; chunk < 20; ++chunk) // 0.1 s at a time, every channel in step
        for (int c = 0; c < int(channels.size()); ++c) {
            const bool state = channels[std::size_t(c)].label == QLatin1String("Controller state");
            std::vector<double> v(std::size_t(channels[std::size_t(c)].sampleRateHz / 10),
                                  state ? 0.0 : 300.0);
            QVERIFY(recorder.append(c, v.data(), v.size()));
        }
    QVERIFY(recorder.close());
}

void writeText(const QString &path, const QByteArray &text)
{
    QFile f(path);
    QVERIFY(f.open(QIODevice::WriteOnly));
    f.write(text);
}

QString errorOf(const QString &path)
{
    try {
        readRecordedSession(path);
    } catch (const ReplayInputError &e) {
        return e.message();
    }
    return {};
}

} // namespace

class TestRecordedSessionFile : public QObject {
    Q_OBJECT
private slots:
    void testEdfWithoutPressureChannelIsRefused()
    {
        QTemporaryDir dir;
        const QString path = dir.filePath(QStringLiteral("emg-only.edf"));
        writeEdf(path, {spec("EMG 1", "mV", 1000, -10, 10)});
        const QString error = errorOf(path);
        QVERIFY2(error.startsWith(QLatin1String("emg-only.edf: no \"SKS pressure\" channel")),
                 qPrintable(error));
        QVERIFY(error.contains(QLatin1String("\"EMG 1\"")));
    }

    void testPressureAndStatesAndParametersAreRead()
    {
        QTemporaryDir dir;
        const QString path = dir.filePath(QStringLiteral("session.edf"));
        writeEdf(path, {spec("SKS pressure", "kPa", 500, 0, 1000), spec("Controller state", "", 500, 0, 255)},
                 {QStringLiteral("strain: linear, 310 kPa, 4.20 kPa/%"),
                  QStringLiteral("sensor h 90.0 mm, L 280.0 mm"),
                  runtime::parameterAnnotation(QStringLiteral("activation_pressure_kpa"), 271.25)});
        const RecordedSession s = readRecordedSession(path);
        QCOMPARE(s.kind, QStringLiteral("EDF+"));
        QCOMPARE(s.pressure.size(), std::size_t(1000));
        QCOMPARE(s.pressure[1].timeUs, 2000);
        QVERIFY(std::abs(s.pressure[0].pressureKpa - 300.0) < 0.02);
        QVERIFY(s.states.empty()); // Disarmed throughout
        QCOMPARE(s.baselinePressureKpa, 310.0);
        QCOMPARE(s.sensitivityKpaPerPct, 4.2);
        QCOMPARE(s.sensorLengthMm, 280.0);
        QCOMPARE(s.parameters.value(QStringLiteral("activation_pressure_kpa")), 271.25);
        // The other keys were not in this file: their defaults, each said.
        QVERIFY(std::any_of(s.notes.begin(), s.notes.end(), [](const QString &n) {
            return n.startsWith(QLatin1String("release_speed_mm_per_s not recorded"));
        }));
    }

    void testUnknownParameterAnnotationIsRefused()
    {
        QTemporaryDir dir;
        const QString path = dir.filePath(QStringLiteral("odd.edf"));
        writeEdf(path, {spec("SKS pressure", "kPa", 500, 0, 1000)}, {QStringLiteral("param spring_gain=3")});
        const QString error = errorOf(path);
        QVERIFY2(error.contains(QLatin1String("odd.edf: annotation \"param spring_gain=3\"")),
                 qPrintable(error));
        QVERIFY(error.contains(QLatin1String("spring_gain")));
    }

    void testParameterAnnotationsRoundTripAndFitEdfLib()
    {
        const QStringList all = runtime::parameterAnnotations(control::ControllerSettings{});
        QCOMPARE(all.size(), control::ControllerParameters::settingKeys().size());
        for (const QString &text : all) {
            QVERIFY2(text.toUtf8().size() <= 40, qPrintable(text)); // EDFlib keeps 40 bytes
            QString key;
            double value = 0.0;
            QVERIFY(runtime::parseParameterAnnotation(text, &key, &value));
            QCOMPARE(runtime::parameterAnnotation(key, value), text);
        }
        QString key;
        double value = 0.0;
        QVERIFY(!runtime::parseParameterAnnotation(QStringLiteral("param x"), &key, &value));
        QVERIFY(!runtime::parseParameterAnnotation(QStringLiteral("param x=abc"), &key, &value));
        QVERIFY(!runtime::parseParameterAnnotation(QStringLiteral("assist on"), &key, &value));
    }

    void testFrameLogOfAnotherBusIsRefused()
    {
        QTemporaryDir dir;
        const QString path = dir.filePath(QStringLiteral("other.log"));
        writeText(path, "(1700000000.000000) can0 123#0011223344556677\n"
                        "(1700000000.001000) can0 7DF#0201050000000000\n");
        const QString error = errorOf(path);
        QVERIFY2(
            error.startsWith(QLatin1String("other.log: no SKS pressure frames (0x110) among 2 frames (2 of "
                                           "other IDs")),
            qPrintable(error));
    }

    void testBrokenFrameLogLineIsNamed()
    {
        QTemporaryDir dir;
        const QString path = dir.filePath(QStringLiteral("broken.log"));
        writeText(path, "(1700000000.000000) can0 123#00\n(1700000000.001000) can0\n");
        const QString error = errorOf(path);
        QVERIFY2(error.startsWith(QLatin1String("broken.log: line 2: ")), qPrintable(error));
    }

    void testNeitherFormatIsRefused()
    {
        QTemporaryDir dir;
        const QString path = dir.filePath(QStringLiteral("emg.csv"));
        writeText(path, "time_s,EMG\n0,0.1\n");
        const QString error = errorOf(path);
        QVERIFY2(
            error.startsWith(QLatin1String("emg.csv: neither an EDF+ recording nor a candump -L frame log")),
            qPrintable(error));
        QVERIFY(
            errorOf(dir.filePath(QStringLiteral("absent.edf"))).startsWith(QLatin1String("absent.edf: ")));
    }
};

QTEST_GUILESS_MAIN(TestRecordedSessionFile)
#include "tst_recordedsessionfile.moc"
