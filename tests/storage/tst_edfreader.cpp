// EdfReader on the real EDF+ edge cases in tests/data/edf (inverted physical
// range, sub-second start, annotations-only file), on EDF+ written here with
// EDFlib and read back, and on damaged copies.

#include "core/storage/EdfReader.h"
#include "core/storage/ImportError.h"

#include <QFile>
#include <QTemporaryDir>
#include <QTest>
#include <QtEndian>
#include <cmath>
#include <edflib.h>

using sare::storage::EdfReader;
using sare::storage::ImportError;
using sare::storage::Recording;

namespace {

const QString kSubsecond = QStringLiteral(SARE_TEST_DATA_DIR "/edf/test_subsecond.edf");
const QString kHypnogram = QStringLiteral(SARE_TEST_DATA_DIR "/edf/SC4001EC-Hypnogram.edf");

// test_subsecond.edf layout from its header: 768 header bytes, records of
// 128 Fp1 samples + 20 annotation samples (296 bytes), 698 records.
constexpr qint64 kHeaderBytes = 768;
constexpr qint64 kRecordBytes = 296;

ImportError failure(const QString &path)
{
    try {
        EdfReader().read(path);
    } catch (const ImportError &e) {
        return e;
    }
    qFatal("no ImportError for %s", qPrintable(path));
}

} // namespace

class TestEdfReader : public QObject {
    Q_OBJECT

    QTemporaryDir m_dir;

    QString copyOf(const QString &source, const QString &name, qint64 keepBytes = -1)
    {
        QFile in(source);
        if (!in.open(QIODevice::ReadOnly))
            qFatal("cannot read %s", qPrintable(source));
        QByteArray bytes = in.readAll();
        if (keepBytes >= 0)
            bytes.truncate(keepBytes);
        const QString path = m_dir.filePath(name);
        QFile out(path);
        if (!out.open(QIODevice::WriteOnly) || out.write(bytes) != bytes.size())
            qFatal("cannot write %s", qPrintable(path));
        return path;
    }

private Q_SLOTS:
    void initTestCase() { QVERIFY(m_dir.isValid()); }

    void testInvertedRangeGivesPhysicalValuesWithTheRightSign()
    {
        const Recording r = EdfReader().read(kSubsecond);
        QCOMPARE(r.format, QString("edf+"));
        QCOMPARE(r.channels.size(), std::size_t(1));
        const auto &fp1 = r.channels[0];
        QCOMPARE(fp1.name, QString("Fp1"));
        QCOMPARE(fp1.unit, QString("uV"));
        QCOMPARE(fp1.sampleRateHz, 128.0);
        QCOMPARE(fp1.samples.size(), std::size_t(698 * 128));
        QCOMPARE(fp1.physicalMin, 8711.0);
        QCOMPARE(fp1.physicalMax, -8711.0);

        // By hand from the raw little-endian int16 values and the header's
        // ranges: physical = pmin + (digital - dmin) * (pmax - pmin) / (dmax - dmin).
        QFile f(kSubsecond);
        QVERIFY(f.open(QIODevice::ReadOnly));
        const QByteArray bytes = f.readAll();
        const double pmin = 8711, pmax = -8711, dmin = -32768, dmax = 32767;
        for (const qint64 record : {0, 1, 350, 697}) {
            for (const qint64 i : {0, 1, 64, 127}) {
                const qint64 offset = kHeaderBytes + record * kRecordBytes + 2 * i;
                const auto digital = qFromLittleEndian<qint16>(bytes.constData() + offset);
                const double expected = pmin + (digital - dmin) * (pmax - pmin) / (dmax - dmin);
                QVERIFY2(std::abs(fp1.samples[std::size_t(record * 128 + i)] - expected) < 1e-9,
                         qPrintable(QString("record %1 sample %2").arg(record).arg(i)));
            }
        }
        // The first sample is digital -24: with the negative gain it is +6.247 uV.
        QCOMPARE(qFromLittleEndian<qint16>(bytes.constData() + kHeaderBytes), qint16(-24));
        QVERIFY(std::abs(fp1.samples[0] - 6.24733) < 1e-4);
    }

    void testSubSecondStartAndAnnotationsAreKept()
    {
        const Recording r = EdfReader().read(kSubsecond);
        // Header: 24.01.20 04.05.56, first time-keeping TAL "+0.3945312".
        QCOMPARE(r.start, QDateTime(QDate(2020, 1, 24), QTime(4, 5, 56, 394), Qt::UTC));
        QVERIFY(std::abs(r.startSubMillisecondS - 0.0005312) < 1e-10);
        QCOMPARE(r.events.size(), std::size_t(4));
        QCOMPARE(r.events[0].text, QString("XLSpike"));
        // TAL onset +2.3457031 s from the header's whole second, i.e. 1.9511719 s after the real start.
        QVERIFY(std::abs(r.events[0].timeS - 1.9511719) < 1e-9);
        QCOMPARE(r.events[1].text, QString("Clip Note"));
        QCOMPARE(r.events[2].text, QString("XLEvent"));
        QCOMPARE(r.events[0].durationS, 0.0);
    }

    void testAnnotationsOnlyFileGivesEventsWithoutChannels()
    {
        const Recording r = EdfReader().read(kHypnogram);
        QCOMPARE(r.format, QString("edf+"));
        QVERIFY(r.channels.empty());
        QCOMPARE(r.events.size(), std::size_t(154));
        QCOMPARE(r.events[0].text, QString("Sleep stage W"));
        QCOMPARE(r.events[0].timeS, 0.0);
        QCOMPARE(r.events[0].durationS, 30630.0);
        QCOMPARE(r.events[1].text, QString("Sleep stage 1"));
        QCOMPARE(r.events[1].timeS, 30630.0);
        QCOMPARE(r.events[1].durationS, 120.0);
        QCOMPARE(r.start, QDateTime(QDate(1989, 4, 24), QTime(16, 13, 0), Qt::UTC));
    }

    void testReadsBackEdfPlusWrittenWithEdflib()
    {
        const QString path = m_dir.filePath("written.edf");
        const int h = edfopen_file_writeonly(QFile::encodeName(path).constData(), EDFLIB_FILETYPE_EDFPLUS, 2);
        QVERIFY(h >= 0);
        QCOMPARE(edf_set_samplefrequency(h, 0, 200), 0);
        QCOMPARE(edf_set_samplefrequency(h, 1, 50), 0);
        QCOMPARE(edf_set_physical_maximum(h, 0, 5.0), 0);
        QCOMPARE(edf_set_physical_minimum(h, 0, -5.0), 0);
        QCOMPARE(edf_set_physical_maximum(h, 1, -300.0), 0); // inverted on purpose
        QCOMPARE(edf_set_physical_minimum(h, 1, 300.0), 0);
        for (int s = 0; s < 2; ++s) {
            QCOMPARE(edf_set_digital_maximum(h, s, 32767), 0);
            QCOMPARE(edf_set_digital_minimum(h, s, -32768), 0);
        }
        QCOMPARE(edf_set_label(h, 0, "EMG LES"), 0);
        QCOMPARE(edf_set_label(h, 1, "SKS"), 0);
        QCOMPARE(edf_set_physical_dimension(h, 0, "mV"), 0);
        QCOMPARE(edf_set_physical_dimension(h, 1, "kPa"), 0);
        QCOMPARE(edf_set_startdatetime(h, 2026, 3, 4, 10, 20, 30), 0);
        QCOMPARE(edf_set_subsecond_starttime(h, 2500000), 0); // 0.25 s in 100 ns units
        std::vector<double> emg(200), sks(50);
        for (int record = 0; record < 3; ++record) {
            for (int i = 0; i < 200; ++i)
                emg[std::size_t(i)] = 4.0 * std::sin(0.05 * (record * 200 + i));
            for (int i = 0; i < 50; ++i)
                sks[std::size_t(i)] = 210.0 + record * 10 + i;
            QCOMPARE(edfwrite_physical_samples(h, emg.data()), 0);
            QCOMPARE(edfwrite_physical_samples(h, sks.data()), 0);
        }
        QCOMPARE(edfwrite_annotation_utf8(h, 15000, -1, "lift 1 start"), 0); // 1.5 s in 100 us units
        QCOMPARE(edfwrite_annotation_utf8(h, 20000, 5000, "assist on"), 0);
        QCOMPARE(edfclose_file(h), 0);

        const Recording r = EdfReader().read(path);
        QCOMPARE(r.channels.size(), std::size_t(2));
        QCOMPARE(r.channels[0].name, QString("EMG LES"));
        QCOMPARE(r.channels[0].unit, QString("mV"));
        QCOMPARE(r.channels[0].sampleRateHz, 200.0);
        QCOMPARE(r.channels[1].sampleRateHz, 50.0);
        QCOMPARE(r.channels[0].samples.size(), std::size_t(600));
        QCOMPARE(r.channels[1].samples.size(), std::size_t(150));
        const double emgStep = 10.0 / 65535, sksStep = 600.0 / 65535;
        QVERIFY(std::abs(r.channels[0].samples[417] - 4.0 * std::sin(0.05 * 417)) <= emgStep);
        QVERIFY(std::abs(r.channels[1].samples[120] - (210.0 + 20 + 20)) <= sksStep);
        QCOMPARE(r.channels[1].physicalMin, 300.0);
        QCOMPARE(r.start, QDateTime(QDate(2026, 3, 4), QTime(10, 20, 30, 250), Qt::UTC));
        QCOMPARE(r.events.size(), std::size_t(2));
        QCOMPARE(r.events[0].text, QString("lift 1 start"));
        QVERIFY(std::abs(r.events[0].timeS - 1.5) < 1e-9);
        QVERIFY(std::abs(r.events[1].durationS - 0.5) < 1e-9);
    }

    void testTruncatedFileNamesFileAndRecord()
    {
        // 100 complete records, then 12 bytes of record 101.
        const QString path = copyOf(kSubsecond, "truncated.edf", kHeaderBytes + 100 * kRecordBytes + 12);
        const ImportError e = failure(path);
        QCOMPARE(e.record(), qint64(101));
        QVERIFY2(e.text().startsWith(path + ": record 101: "), qPrintable(e.text()));
        QVERIFY2(e.text().contains("12 bytes into data record 101 of 698"), qPrintable(e.text()));
        // Cut at a record boundary: the first missing record is named.
        QCOMPARE(failure(copyOf(kSubsecond, "cut.edf", kHeaderBytes + 500 * kRecordBytes)).record(),
                 qint64(501));
    }

    void testTruncatedHeaderAndEmptyFileAreErrors()
    {
        const QString empty = copyOf(kSubsecond, "empty.edf", 0);
        QCOMPARE(failure(empty).text(), empty + ": file is empty");
        QVERIFY(failure(copyOf(kSubsecond, "short.edf", 100)).text().contains("256-byte EDF header"));
        QVERIFY(failure(copyOf(kSubsecond, "sig.edf", 600)).text().contains("signal headers"));
    }

    void testDamagedHeaderFieldIsNamed()
    {
        const QString path = copyOf(kSubsecond, "badcount.edf");
        QFile f(path);
        QVERIFY(f.open(QIODevice::ReadWrite));
        f.seek(236);
        f.write("abc     "); // number of data records
        f.close();
        const ImportError e = failure(path);
        QCOMPARE(e.field(), QString("number of data records"));
        QCOMPARE(e.text(), path + ": field 'number of data records': byte 236: 'abc' is not a whole number");
    }

    void testUnclosedRecordingPointsToRecover()
    {
        const QString path = copyOf(kSubsecond, "open.edf");
        QFile f(path);
        QVERIFY(f.open(QIODevice::ReadWrite));
        f.seek(236);
        f.write("-1      ");
        f.close();
        QVERIFY(failure(path).text().contains("sare recover"));
    }

    void testDiscontinuousEdfJoinsRecordsAndKeepsTheGap()
    {
        // EDF+D copy of the real file whose records from the third on start 10 s later.
        const QString path = copyOf(kSubsecond, "disc.edf");
        QFile f(path);
        QVERIFY(f.open(QIODevice::ReadWrite));
        f.seek(192);
        f.write("EDF+D");
        for (qint64 record = 2; record < 698; ++record) {
            QByteArray tal = QByteArray("+") + QByteArray::number(0.3945312 + double(record) + 10.0, 'f', 7) +
                             QByteArray("\x14\x14\0", 3);
            tal.append(QByteArray(40 - tal.size(), '\0'));
            f.seek(kHeaderBytes + record * kRecordBytes + 256);
            f.write(tal);
        }
        f.close();

        const Recording continuous = EdfReader().read(kSubsecond);
        const Recording r = EdfReader().read(path);
        QCOMPARE(r.format, QString("edf+"));
        QCOMPARE(r.channels.size(), std::size_t(1));
        QCOMPARE(r.channels[0].sampleRateHz, 128.0);
        QCOMPARE(r.channels[0].samples.size(), continuous.channels[0].samples.size());
        for (std::size_t i = 0; i < r.channels[0].samples.size(); i += 997)
            QVERIFY(std::abs(r.channels[0].samples[i] - continuous.channels[0].samples[i]) < 1e-9);
        QCOMPARE(r.start, continuous.start);
        QVERIFY(std::abs(r.startSubMillisecondS - continuous.startSubMillisecondS) < 1e-9);
        QCOMPARE(r.blocks.size(), std::size_t(2));
        QCOMPARE(r.blocks[1].firstSample, std::size_t(256));
        QCOMPARE(r.blocks[1].startS, 2.0);
        QCOMPARE(r.blocks[1].recordedAt, continuous.start.addSecs(12));
        // Records 0 and 1 keep their annotations (XLSpike, Clip Note); the rewritten ones lost theirs.
        QCOMPARE(r.events.size(), std::size_t(2));
        QCOMPARE(r.events[0].text, QString("XLSpike"));
        QVERIFY(std::abs(r.events[0].timeS - 1.9511719) < 1e-9);
    }

    void testLooksLikeEdfChecksVersionAndHeaderSize()
    {
        QFile f(kSubsecond);
        QVERIFY(f.open(QIODevice::ReadOnly));
        const QByteArray head = f.read(256);
        QVERIFY(EdfReader::looksLikeEdf(std::string_view(head.constData(), 256)));
        QByteArray bad = head;
        bad[184] = '9';
        QVERIFY(!EdfReader::looksLikeEdf(std::string_view(bad.constData(), 256)));
        QVERIFY(!EdfReader::looksLikeEdf("0       short"));
    }
};

QTEST_GUILESS_MAIN(TestEdfReader)
#include "tst_edfreader.moc"
