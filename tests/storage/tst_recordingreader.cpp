// RecordingReader: format detection from content, the caller's format
// choice, and the channel lookup error.

#include "core/storage/ImportError.h"
#include "core/storage/RecordingReader.h"

#include <QFile>
#include <QTemporaryDir>
#include <QTest>

using sare::storage::ImportError;
using sare::storage::ImportFormat;
using sare::storage::ImportOptions;
using sare::storage::Recording;
using sare::storage::RecordingReader;

namespace {
const QString kLabChart = QStringLiteral(SARE_TEST_DATA_DIR "/labchart/labchart_file.example.txt");
const QString kEdf = QStringLiteral(SARE_TEST_DATA_DIR "/edf/test_subsecond.edf");
} // namespace

class TestRecordingReader : public QObject {
    Q_OBJECT

    QTemporaryDir m_dir;

    QString write(const QString &name, const QByteArray &bytes)
    {
        const QString path = m_dir.filePath(name);
        QFile f(path);
        if (!f.open(QIODevice::WriteOnly) || f.write(bytes) != bytes.size())
            qFatal("cannot write %s", qPrintable(path));
        return path;
    }
    QString copyAs(const QString &source, const QString &name)
    {
        QFile in(source);
        if (!in.open(QIODevice::ReadOnly))
            qFatal("cannot read %s", qPrintable(source));
        return write(name, in.readAll());
    }

private Q_SLOTS:
    void initTestCase() { QVERIFY(m_dir.isValid()); }

    void testDetectsFormatFromContentNotExtension()
    {
        QCOMPARE(RecordingReader::detectFormat(copyAs(kLabChart, "export.csv")), ImportFormat::LabChart);
        QCOMPARE(RecordingReader::detectFormat(copyAs(kEdf, "signals.dat")), ImportFormat::Edf);
        QCOMPARE(RecordingReader::detectFormat(write("plain.txt", "time,EMG\n0,1\n")), ImportFormat::Csv);
    }

    void testReadsEachFormatThroughOneEntryPoint()
    {
        QCOMPARE(RecordingReader().read(copyAs(kLabChart, "a.txt")).format, QString("labchart"));
        QCOMPARE(RecordingReader().read(copyAs(kEdf, "b.bin")).format, QString("edf+"));
        const Recording csv = RecordingReader().read(write("c.csv", "time_s,EMG\n0,1\n0.5,2\n"));
        QCOMPARE(csv.format, QString("csv"));
        QCOMPARE(csv.channels[0].sampleRateHz, 2.0);
    }

    void testCallerFormatAndRateAreUsed()
    {
        ImportOptions options;
        options.format = ImportFormat::Csv;
        options.fsHz = 1000;
        // Would be detected as CSV anyway; the point is that fsHz reaches the CSV reader.
        const Recording r = RecordingReader(options).read(write("nofs.csv", "EMG\n1\n2\n"));
        QCOMPARE(r.channels[0].sampleRateHz, 1000.0);

        options.format = ImportFormat::Edf;
        bool edfError = false;
        try {
            RecordingReader(options).read(write("text.csv", "time,EMG\n0,1\n"));
        } catch (const ImportError &e) {
            edfError = e.field() == QLatin1String("version") || e.text().contains("EDF");
        }
        QVERIFY(edfError);
    }

    void testEdfExtensionWithoutEdfContentGetsTheEdfMessage()
    {
        const QString path = write("broken.edf", QByteArray(300, 'x'));
        try {
            RecordingReader().read(path);
            QFAIL("no error");
        } catch (const ImportError &e) {
            QCOMPARE(e.field(), QString("version"));
            QVERIFY(e.text().startsWith(path + ": field 'version': "));
        }
    }

    void testBinaryThatIsNotEdfIsRefused()
    {
        const QString path = write("blob.bin", QByteArray("\x01\x02\x00\x03 binary", 12));
        QVERIFY_THROWS_EXCEPTION(ImportError, RecordingReader::detectFormat(path));
    }

    void testEmptyAndMissingFilesAreErrors()
    {
        const QString empty = write("empty.txt", {});
        try {
            RecordingReader().read(empty);
            QFAIL("no error");
        } catch (const ImportError &e) {
            QCOMPARE(e.text(), empty + ": file is empty");
        }
        QVERIFY_THROWS_EXCEPTION(ImportError, RecordingReader().read(m_dir.filePath("missing.txt")));
    }

    void testUnknownChannelNamesFileChannelAndWhatExists()
    {
        const QString path = write("ch.csv", "time,EMG L,EMG R\n0,1,2\n0.1,1,2\n");
        const Recording r = RecordingReader().read(path);
        QCOMPARE(RecordingReader::requireChannel(r, "EMG R").name, QString("EMG R"));
        QCOMPARE(RecordingReader::requireChannel(r, "1").name, QString("EMG L"));
        try {
            RecordingReader::requireChannel(r, "EMG X");
            QFAIL("no error");
        } catch (const ImportError &e) {
            QCOMPARE(e.field(), QString("EMG X"));
            QVERIFY2(e.text().startsWith(path + ": field 'EMG X': no such channel"), qPrintable(e.text()));
            QVERIFY(e.text().contains("'EMG L', 'EMG R'"));
        }
    }
};

QTEST_GUILESS_MAIN(TestRecordingReader)
#include "tst_recordingreader.moc"
