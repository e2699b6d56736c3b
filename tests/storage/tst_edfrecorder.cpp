// EdfRecorder: channels at their own rates written as EDF+ through EDFlib and
// read back with EDFlib directly; clipping, padding and annotation limits.

#include "core/storage/EdfRecorder.h"
#include "tests/storage/EdfReadBack.h"

#include <QFileInfo>
#include <QTemporaryDir>
#include <QTest>
#include <cmath>
#include <functional>

using namespace sare::storage;
using sare::storage::test::readEdf;

namespace {

constexpr double kPi = 3.14159265358979323846;

EdfChannelSpec spec(const char *label, const char *unit, double rateHz, double min, double max)
{
    EdfChannelSpec s;
    s.label = QString::fromLatin1(label);
    s.physicalUnit = QString::fromLatin1(unit);
    s.sampleRateHz = rateHz;
    s.physicalMin = min;
    s.physicalMax = max;
    s.transducer = QStringLiteral("test");
    return s;
}

double pressureKpa(double t)
{
    return 300.0 - 90.0 * std::sin(2 * kPi * 0.5 * t);
}
double thrustN(double t)
{
    return 500.0 + 400.0 * std::sin(2 * kPi * 1.3 * t);
}
double emgMv(double t)
{
    return 2.0 * std::sin(2 * kPi * 87.0 * t) * std::sin(2 * kPi * 0.7 * t);
}

std::vector<EdfChannelSpec> threeRates()
{
    return {spec("SKS pressure", "kPa", 500, 0, 1000), spec("Thrust", "N", 200, -500, 2500),
            spec("EMG 1", "mV", 10000, -10, 10)};
}

// Feeds every channel its waveform for durationS, in chunks of different sizes per channel.
void feed(EdfRecorder &recorder, const std::vector<std::function<double(double)>> &waves, double durationS,
          const std::vector<std::size_t> &chunkSizes, const std::vector<double> &ratesHz = {500, 200, 10000})
{
    std::vector<std::size_t> done(waves.size(), 0);
    bool more = true;
    while (more) {
        more = false;
        for (std::size_t c = 0; c < waves.size(); ++c) {
            const double rate = ratesHz[c];
            const std::size_t total = std::size_t(std::llround(durationS * rate));
            std::vector<double> chunk;
            for (std::size_t i = done[c]; i < total && chunk.size() < chunkSizes[c]; ++i)
                chunk.push_back(waves[c](double(i) / rate));
            QVERIFY2(recorder.append(int(c), chunk.data(), chunk.size()), qPrintable(recorder.errorString()));
            done[c] += chunk.size();
            more = more || done[c] < total;
        }
    }
}

} // namespace

class TestEdfRecorder : public QObject {
    Q_OBJECT

private slots:
    void testSamplesAtEachRateReadBackWithinHalfAStep();
    void testAnnotationsReadBackWithTimesAndTexts();
    void testHeaderCarriesSubjectEquipmentAndSubsecondStart();
    void testEachCompletedRecordReachesTheFileAtOnce();
    void testOutOfRangeValuesAreClippedAndCounted();
    void testShorterRecordDurationKeepsRates();
    void testSilentChannelIsPaddedAndGapAnnotated();
    void testPartialLastRecordIsPaddedAndDataEndAnnotated();
    void testLongAnnotationIsCutAtCharacterBoundary();
    void testAnnotationsBeyondEdflibCapacityAreAllKept();
    void testRefusesToOverwriteExistingFile();
    void testRejectsRateThatIsNotWholePerRecord();
    void testRejectsBadChannelIndex();

private:
    QTemporaryDir m_dir;
    QString path(const char *name) const { return m_dir.filePath(QString::fromLatin1(name)); }
};

void TestEdfRecorder::testSamplesAtEachRateReadBackWithinHalfAStep()
{
    const QString file = path("rates.edf");
    EdfRecorder recorder;
    QVERIFY2(recorder.open(file, threeRates(), {}), qPrintable(recorder.errorString()));
    // Samples per record equal the rate with 1 s records.
    QCOMPARE(recorder.samplesPerRecord(2), 10000);
    feed(recorder, {pressureKpa, thrustN, emgMv}, 3.0, {37, 15, 740});
    QVERIFY(recorder.close());
    QVERIFY(!QFileInfo::exists(file + ".events")); // journal removed after a clean close

    const auto back = readEdf(file);
    QCOMPARE(back.openResult, 0);
    QCOMPARE(back.header->edfsignals, 3);
    QCOMPARE(back.header->datarecords_in_file, 3LL);
    QCOMPARE(back.header->filetype, EDFLIB_FILETYPE_EDFPLUS);
    const std::vector<std::function<double(double)>> waves = {pressureKpa, thrustN, emgMv};
    const double rates[] = {500, 200, 10000};
    const char *labels[] = {"SKS pressure", "Thrust", "EMG 1"};
    const char *units[] = {"kPa", "N", "mV"};
    for (int s = 0; s < 3; ++s) {
        QCOMPARE(back.sampleRateHz(s), rates[s]);
        QCOMPARE(QByteArray(back.header->signalparam[s].label).trimmed(), QByteArray(labels[s]));
        QCOMPARE(QByteArray(back.header->signalparam[s].physdimension).trimmed(), QByteArray(units[s]));
        QCOMPARE(back.samples[std::size_t(s)].size(), std::size_t(3 * rates[s]));
        const double halfStep = back.stepOf(s) / 2.0 + 1e-9;
        double worst = 0.0;
        for (std::size_t i = 0; i < back.samples[std::size_t(s)].size(); ++i)
            worst = std::max(worst, std::abs(back.samples[std::size_t(s)][i] -
                                             waves[std::size_t(s)](double(i) / rates[s])));
        QVERIFY2(worst <= halfStep,
                 qPrintable(QStringLiteral("signal %1: error %2 > %3").arg(s).arg(worst).arg(halfStep)));
    }
    QCOMPARE(recorder.clippedSamplesTotal(), 0);
}

void TestEdfRecorder::testAnnotationsReadBackWithTimesAndTexts()
{
    const QString file = path("annotations.edf");
    EdfRecorder recorder;
    QVERIFY(recorder.open(file, threeRates(), {}));
    QVERIFY(recorder.annotate(0.0, 0.0, QStringLiteral("scenario start")));
    feed(recorder, {pressureKpa, thrustN, emgMv}, 1.5, {50, 20, 1000});
    QVERIFY(recorder.annotate(1.2345, 0.8, QStringLiteral("lift 1")));
    QVERIFY(recorder.annotate(2.5, 0.0, QStringLiteral("assist on – ü")));
    feed(recorder, {pressureKpa, thrustN, emgMv}, 1.5, {50, 20, 1000});
    QVERIFY(recorder.annotate(2.9999, 0.0, QStringLiteral("scenario end")));
    QVERIFY(recorder.close());

    const auto back = readEdf(file);
    QCOMPARE(back.openResult, 0);
    QCOMPARE(back.annotations.size(), std::size_t(4));
    const auto *start = back.findAnnotation("scenario start");
    const auto *lift = back.findAnnotation("lift 1");
    const auto *assist = back.findAnnotation("assist on – ü");
    const auto *end = back.findAnnotation("scenario end");
    QVERIFY(start && lift && assist && end);
    QCOMPARE(start->onset, 0LL);
    QCOMPARE(lift->onset, 12345000LL); // 100 ns units
    QCOMPARE(lift->duration_l, 8000000LL);
    QCOMPARE(assist->onset, 25000000LL);
    QCOMPARE(end->onset, 29999000LL);
    QCOMPARE(start->duration_l, -EDFLIB_TIME_DIMENSION); // an instant: no duration
}

void TestEdfRecorder::testHeaderCarriesSubjectEquipmentAndSubsecondStart()
{
    const QString file = path("header.edf");
    EdfRecordingInfo info;
    info.subjectCode = QStringLiteral("S07");
    info.technician = QStringLiteral("op1");
    info.recordingNote = QStringLiteral("loaded-assisted");
    info.start = QDateTime(QDate(2026, 3, 14), QTime(15, 9, 26, 535));
    EdfRecorder recorder;
    QVERIFY(recorder.open(file, threeRates(), info));
    feed(recorder, {pressureKpa, thrustN, emgMv}, 1.0, {500, 200, 10000});
    QVERIFY(recorder.close());

    const auto back = readEdf(file);
    QCOMPARE(back.openResult, 0);
    QCOMPARE(QByteArray(back.header->patientcode), QByteArray("S07"));
    QCOMPARE(QByteArray(back.header->equipment), QByteArray("SARE Studio"));
    QCOMPARE(QByteArray(back.header->technician), QByteArray("op1"));
    QCOMPARE(QByteArray(back.header->recording_additional).trimmed(), QByteArray("loaded-assisted"));
    QCOMPARE(back.header->startdate_year, 2026);
    QCOMPARE(back.header->starttime_hour, 15);
    QCOMPARE(back.header->starttime_second, 26);
    QCOMPARE(back.header->starttime_subsecond, 5350000LL);
}

void TestEdfRecorder::testEachCompletedRecordReachesTheFileAtOnce()
{
    const QString file = path("flushed.edf");
    EdfRecorderOptions options;
    options.syncToDisk = false; // the flush alone must put the record in the file
    EdfRecorder recorder;
    QVERIFY(recorder.open(file, threeRates(), {}, options));
    feed(recorder, {pressureKpa, thrustN, emgMv}, 2.0, {500, 200, 10000});
    QCOMPARE(recorder.recordsWritten(), 2);
    const qint64 headerBytes = 256 * (1 + 3 + options.annotationSignals);
    const qint64 sampleBytes = 2 * (500 + 200 + 10000);
    // The file already holds both records (annotation signals add to each).
    QVERIFY(QFileInfo(file).size() >= headerBytes + 2 * sampleBytes);
    // And a journal exists while recording.
    QVERIFY(QFileInfo::exists(recorder.journalPath()));
    QVERIFY(recorder.close());
}

void TestEdfRecorder::testOutOfRangeValuesAreClippedAndCounted()
{
    const QString file = path("clipped.edf");
    EdfRecorder recorder;
    QVERIFY(recorder.open(file, {spec("Stroke", "mm", 200, -10, 150)}, {}));
    std::vector<double> values(200, 20.0);
    values[3] = 151.0;
    values[4] = -11.0;
    values[5] = 1e9;
    values[6] = -std::numeric_limits<double>::infinity();
    values[7] = std::numeric_limits<double>::quiet_NaN();
    QVERIFY(recorder.append(0, values.data(), values.size()));
    QCOMPARE(recorder.clippedSamples(0), 4);
    QCOMPARE(recorder.nonFiniteSamples(0), 1);
    QVERIFY(recorder.close());

    const auto back = readEdf(file);
    QCOMPARE(back.openResult, 0);
    const double step = back.stepOf(0);
    QVERIFY(std::abs(back.samples[0][3] - 150.0) <= step);
    QVERIFY(std::abs(back.samples[0][4] + 10.0) <= step);
    QVERIFY(std::abs(back.samples[0][5] - 150.0) <= step);
    QVERIFY(std::abs(back.samples[0][6] + 10.0) <= step);
    QVERIFY(std::abs(back.samples[0][7]) <= step); // NaN: the in-range value nearest 0
    QVERIFY(std::abs(back.samples[0][8] - 20.0) <= step);
}

void TestEdfRecorder::testShorterRecordDurationKeepsRates()
{
    const QString file = path("short-records.edf");
    EdfRecorderOptions options;
    options.recordDurationS = 0.1;
    EdfRecorder recorder;
    QVERIFY(recorder.open(file, threeRates(), {}, options));
    QCOMPARE(recorder.samplesPerRecord(0), 50);
    QCOMPARE(recorder.samplesPerRecord(1), 20);
    feed(recorder, {pressureKpa, thrustN, emgMv}, 1.0, {3, 1, 60});
    QCOMPARE(recorder.paddedSamples(1), 0);
    QCOMPARE(recorder.recordsWritten(), 10);
    QVERIFY(recorder.close());
    const auto back = readEdf(file);
    QCOMPARE(back.openResult, 0);
    QCOMPARE(back.header->datarecord_duration, EDFLIB_TIME_DIMENSION / 10);
    QCOMPARE(back.sampleRateHz(1), 200.0);
    QCOMPARE(back.samples[1].size(), std::size_t(200));
    QVERIFY(std::abs(back.samples[1][137] - thrustN(137 / 200.0)) <= back.stepOf(1) / 2 + 1e-9);
}

void TestEdfRecorder::testSilentChannelIsPaddedAndGapAnnotated()
{
    const QString file = path("gap.edf");
    EdfRecorder recorder;
    QVERIFY(recorder.open(
        file, {spec("SKS pressure", "kPa", 500, 0, 1000), spec("Thrust", "N", 200, -500, 2500)}, {}));
    const std::vector<double> thrust(100, 42.0); // half a second, then the actuator node falls silent
    QVERIFY(recorder.append(1, thrust.data(), thrust.size()));
    const std::vector<double> pressure(500, 300.0);
    for (int second = 0; second < 4; ++second)
        QVERIFY(recorder.append(0, pressure.data(), pressure.size()));
    // Records keep reaching the file, trailing the live channel by the silent-channel lag (1 s).
    QCOMPARE(recorder.recordsWritten(), 3);
    QCOMPARE(recorder.paddedSamples(1), 100 + 2 * 200);
    QCOMPARE(recorder.paddedSamples(0), 0);
    QVERIFY(recorder.close());

    const auto back = readEdf(file);
    QCOMPARE(back.openResult, 0);
    QCOMPARE(back.header->datarecords_in_file, 4LL);
    const auto *gap = back.findAnnotation("gap Thrust");
    QVERIFY(gap);
    QCOMPARE(gap->onset, 5000000LL); // 0.5 s: where the thrust samples stopped
    QVERIFY(std::abs(back.samples[1][150] - 42.0) <= back.stepOf(1)); // held at the last value
}

void TestEdfRecorder::testPartialLastRecordIsPaddedAndDataEndAnnotated()
{
    const QString file = path("partial.edf");
    EdfRecorder recorder;
    QVERIFY(recorder.open(file, threeRates(), {}));
    feed(recorder, {pressureKpa, thrustN, emgMv}, 1.5, {500, 200, 10000});
    QCOMPARE(recorder.recordsWritten(), 1);
    QVERIFY(recorder.close());
    QCOMPARE(recorder.recordsWritten(), 2);
    QCOMPARE(recorder.paddedSamples(0), 250);
    QCOMPARE(recorder.paddedSamples(2), 5000);
    const auto back = readEdf(file);
    QCOMPARE(back.openResult, 0);
    const auto *end = back.findAnnotation("data end");
    QVERIFY(end);
    QCOMPARE(end->onset, 15000000LL);
}

void TestEdfRecorder::testLongAnnotationIsCutAtCharacterBoundary()
{
    const QString file = path("long-text.edf");
    EdfRecorder recorder;
    QVERIFY(recorder.open(file, threeRates(), {}));
    // 38 ASCII bytes, then 'ü' (2 bytes) fits exactly at 40, then 'é' does not.
    const QString text = QString(38, QLatin1Char('x')) + QStringLiteral("üé and more");
    QVERIFY(recorder.annotate(0.1, 0, text));
    QCOMPARE(recorder.annotationsTruncated(), 1);
    feed(recorder, {pressureKpa, thrustN, emgMv}, 1.0, {500, 200, 10000});
    QVERIFY(recorder.close());
    const auto back = readEdf(file);
    QCOMPARE(back.annotations.size(), std::size_t(1));
    QCOMPARE(QString::fromUtf8(back.annotations[0].annotation),
             QString(38, QLatin1Char('x')) + QStringLiteral("ü"));
}

void TestEdfRecorder::testAnnotationsBeyondEdflibCapacityAreAllKept()
{
    const QString file = path("many-annotations.edf");
    EdfRecorderOptions options;
    options.annotationSignals = 1; // EDFlib keeps one annotation per record: 2 here
    EdfRecorder recorder;
    QVERIFY(recorder.open(file, threeRates(), {}, options));
    for (int i = 0; i < 10; ++i)
        QVERIFY(recorder.annotate(0.15 * i, 0, QStringLiteral("mark %1").arg(i)));
    feed(recorder, {pressureKpa, thrustN, emgMv}, 2.0, {500, 200, 10000});
    QVERIFY2(recorder.close(), qPrintable(recorder.errorString()));
    QCOMPARE(recorder.annotationsOverCapacity(), 8);
    QVERIFY(!QFileInfo::exists(file + ".events"));
    const auto back = readEdf(file);
    QCOMPARE(back.openResult, 0);
    QCOMPARE(back.annotations.size(), std::size_t(10));
    for (int i = 0; i < 10; ++i) {
        const auto *mark = back.findAnnotation(QStringLiteral("mark %1").arg(i).toUtf8().constData());
        QVERIFY(mark);
        QCOMPARE(mark->onset, 1500000LL * i);
    }
    // The rebuilt file still holds the samples bit for bit within the step.
    QVERIFY(std::abs(back.samples[2][12345] - emgMv(1.2345)) <= back.stepOf(2) / 2 + 1e-9);
}

void TestEdfRecorder::testRefusesToOverwriteExistingFile()
{
    const QString file = path("existing.edf");
    {
        QFile f(file);
        QVERIFY(f.open(QIODevice::WriteOnly));
        f.write("precious");
    }
    EdfRecorder recorder;
    QVERIFY(!recorder.open(file, threeRates(), {}));
    QVERIFY(recorder.errorString().contains(file));
    QFile f(file);
    QVERIFY(f.open(QIODevice::ReadOnly));
    QCOMPARE(f.readAll(), QByteArray("precious"));
}

void TestEdfRecorder::testRejectsRateThatIsNotWholePerRecord()
{
    EdfRecorder recorder;
    QVERIFY(!recorder.open(path("odd-rate.edf"), {spec("Odd", "V", 250.5, -1, 1)}, {}));
    QVERIFY(recorder.errorString().contains(QStringLiteral("'Odd'")));
    QVERIFY(recorder.errorString().contains(QStringLiteral("250.5")));
    QVERIFY(!QFileInfo::exists(path("odd-rate.edf")));
}

void TestEdfRecorder::testRejectsBadChannelIndex()
{
    EdfRecorder recorder;
    QVERIFY(recorder.open(path("index.edf"), threeRates(), {}));
    const double v = 1.0;
    QVERIFY(!recorder.append(3, &v, 1));
    QVERIFY(recorder.errorString().contains(QStringLiteral("channel index 3")));
    QVERIFY(!recorder.append(-1, &v, 1));
    // Nothing recorded: closing says so and leaves no unopenable file behind.
    QVERIFY(!recorder.close());
    QVERIFY(recorder.errorString().contains(QStringLiteral("no samples")));
    QVERIFY(!QFileInfo::exists(path("index.edf")));
    QVERIFY(!QFileInfo::exists(path("index.edf.events")));
}

QTEST_GUILESS_MAIN(TestEdfRecorder)
#include "tst_edfrecorder.moc"
