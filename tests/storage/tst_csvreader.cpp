// CsvReader on generated files: time column or --fs, separators, gaps, a
// headerless file, a byte order mark, the sample limit, large files read
// through the mapped window, and the
// errors that must name file, line and column.

#include "core/storage/CsvReader.h"
#include "core/storage/ImportBenchmark.h"
#include "core/storage/ImportError.h"
#include "core/storage/LabChartTextReader.h"
#include "core/storage/RecordingReader.h"

#include <QFile>
#include <QTemporaryDir>
#include <QTest>
#include <cmath>

using sare::storage::CsvReader;
using sare::storage::ImportError;
using sare::storage::ImportOptions;
using sare::storage::Recording;

class TestCsvReader : public QObject {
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

    static ImportError failure(const QString &path, double fsHz = 0)
    {
        ImportOptions options;
        options.fsHz = fsHz;
        try {
            CsvReader(options).read(path);
        } catch (const ImportError &e) {
            return e;
        }
        qFatal("no ImportError for %s", qPrintable(path));
    }

private Q_SLOTS:
    void initTestCase() { QVERIFY(m_dir.isValid()); }

    void testTimeColumnGivesRateStartAndChannels()
    {
        const Recording r = CsvReader().read(write(
            "t.csv",
            "time_s,EMG L (mV),EMG R [uV],Force\n1.000,0.5,10,-1\n1.001,0.25,20,-2e-3\n1.002,-0.5,30,3\n"));
        QCOMPARE(r.format, QString("csv"));
        QCOMPARE(r.channels.size(), std::size_t(3));
        QCOMPARE(r.channels[0].name, QString("EMG L"));
        QCOMPARE(r.channels[0].unit, QString("mV"));
        QCOMPARE(r.channels[1].name, QString("EMG R"));
        QCOMPARE(r.channels[1].unit, QString("uV"));
        QCOMPARE(r.channels[2].unit, QString());
        QVERIFY(std::abs(r.channels[0].sampleRateHz - 1000.0) < 1e-6);
        QCOMPARE(r.channels[0].startOffsetS, 1.0);
        QCOMPARE(r.channels[0].samples, (std::vector<double>{0.5, 0.25, -0.5}));
        QCOMPARE(r.channels[2].samples, (std::vector<double>{-1, -2e-3, 3}));
        QVERIFY(!r.start.isValid());
    }

    void testTimeColumnMayBeAnywhereAndNamedTime()
    {
        const Recording r = CsvReader().read(write("t2.csv", "a,Time,b\n1,0,2\n3,0.5,4\n"));
        QCOMPARE(r.channels.size(), std::size_t(2));
        QCOMPARE(r.channels[1].samples, (std::vector<double>{2, 4}));
        QCOMPARE(r.channels[0].sampleRateHz, 2.0);
    }

    void testSampleRateOptionWhenThereIsNoTimeColumn()
    {
        ImportOptions options;
        options.fsHz = 2000;
        const Recording r = CsvReader(options).read(write("fs.csv", "EMG\n1\n2\n3\n"));
        QCOMPARE(r.channels[0].sampleRateHz, 2000.0);
        QCOMPARE(r.channels[0].samples.size(), std::size_t(3));
    }

    void testSemicolonTabAndQuotesAreAccepted()
    {
        const Recording semi =
            CsvReader().read(write("semi.csv", "\"time\";\"EMG\"\r\n0;1.5\r\n0.1;2.5\r\n"));
        QCOMPARE(semi.channels[0].name, QString("EMG"));
        QCOMPARE(semi.channels[0].samples, (std::vector<double>{1.5, 2.5}));
        const Recording tab = CsvReader().read(write("tab.csv", "time\tEMG\tX\n0\t1\t\"2\"\n0.1\t3\t4\n"));
        QCOMPARE(tab.channels[1].samples, (std::vector<double>{2, 4}));
    }

    void testBlankAndNanFieldsAreGaps()
    {
        const Recording r = CsvReader().read(write("gap.csv", "time,EMG\n0,1\n0.1,\n0.2,NaN\n0.3,4\n\n\n"));
        QCOMPARE(r.channels[0].samples.size(), std::size_t(4));
        QVERIFY(std::isnan(r.channels[0].samples[1]) && std::isnan(r.channels[0].samples[2]));
        QCOMPARE(r.channels[0].gapSamples, std::size_t(2));
    }

    void testRejectsTextInANumberFieldNamingLineAndColumn()
    {
        const QString path = write("text.csv", "time_s,EMG,Force\n0,1,2\n0.001,abc,2\n");
        const ImportError e = failure(path);
        QCOMPARE(e.text(), path + ":3: field 'EMG': 'abc' is not a number");
    }

    void testRejectsNonUniformTimeNamingTheLine()
    {
        const QString path =
            write("jitter.csv", "time,EMG\n0,1\n0.001,1\n0.002,1\n0.0045,1\n0.005,1\n0.006,1\n");
        const ImportError e = failure(path);
        QCOMPARE(e.line(), qint64(5));
        QCOMPARE(e.field(), QString("time"));
        QVERIFY(e.text().startsWith(path + ":5: field 'time': "));
    }

    void testRejectsMissingRateNamingTheOption()
    {
        const ImportError e = failure(write("nofs.csv", "EMG\n1\n2\n"));
        QCOMPARE(e.field(), QString("fs"));
        QVERIFY(e.text().contains("time_s"));
    }

    void testRejectsRateOptionThatContradictsTheTimeColumn()
    {
        const ImportError e = failure(write("both.csv", "time,EMG\n0,1\n0.001,2\n0.002,3\n"), 500);
        QCOMPARE(e.field(), QString("fs"));
    }

    void testRejectsShortAndLongRows()
    {
        const ImportError shortRow = failure(write("short.csv", "time,a,b\n0,1,2\n0.1,1\n"));
        QCOMPARE(shortRow.line(), qint64(3));
        QVERIFY(shortRow.text().contains("row has 2 columns but the header (line 1) has 3"));
        const ImportError longRow = failure(write("long.csv", "time,a\n0,1\n0.1,1,7\n"));
        QCOMPARE(longRow.line(), qint64(3));
    }

    void testRejectsEmptyFileEmptyLinesAndHeaderOnly()
    {
        const QString empty = write("empty.csv", {});
        QCOMPARE(failure(empty).text(), empty + ": file is empty");
        QCOMPARE(failure(write("hole.csv", "time,a\n0,1\n\n0.2,1\n")).line(), qint64(3));
        QVERIFY(failure(write("header.csv", "time,a\n")).text().contains("no data rows"));
    }

    void testHeaderlessFileIsRefusedWithoutARateAndNeverLosesItsFirstRow()
    {
        const QString path = write("noheader.csv", "0.5,1.5\n0.25,-2\n0.125,3\n");
        const ImportError e = failure(path);
        QCOMPARE(e.line(), qint64(1));
        QVERIFY2(e.text().contains("no header row: the first row holds numbers only"), qPrintable(e.text()));
        QVERIFY2(e.text().contains("--fs"), qPrintable(e.text()));
    }

    void testHeaderlessFileWithARateIsReadWithGeneratedNames()
    {
        ImportOptions options;
        options.fsHz = 1000;
        const Recording r = CsvReader(options).read(write("noheader-fs.csv", "\xEF\xBB\xBF"
                                                                             "0.5;1.5\n0.25;-2\n0.125;3\n"));
        QCOMPARE(r.channels.size(), std::size_t(2));
        QCOMPARE(r.channels[0].name, QString("Column 1"));
        QCOMPARE(r.channels[1].name, QString("Column 2"));
        QCOMPARE(r.channels[0].samples, std::vector<double>({0.5, 0.25, 0.125})); // the first row is data
        QCOMPARE(r.channels[1].samples, std::vector<double>({1.5, -2.0, 3.0}));
        QCOMPARE(r.channels[0].sampleRateHz, 1000.0);
        QCOMPARE(failure(write("noheader-short.csv", "1,2\n3\n"), 1000).text(),
                 m_dir.filePath("noheader-short.csv") +
                     ":2: row has 1 columns but the first row (line 1) has 2");
    }

    void testByteOrderMarkBeforeTheHeaderIsSkipped()
    {
        const Recording r = CsvReader().read(write("bom.csv", "\xEF\xBB\xBFtime_s,EMG\n0,1\n0.001,2\n"));
        QCOMPARE(r.channels.size(), std::size_t(1));
        QCOMPARE(r.channels[0].name, QString("EMG"));
        QCOMPARE(r.channels[0].sampleRateHz, 1000.0);
    }

    void testMoreSamplesThanTheLimitIsRefusedNamingTheLine()
    {
        ImportOptions options;
        options.maxSamples = 4; // time + 2 channels: 3 per row, the second row is too many
        try {
            CsvReader(options).read(write("limit.csv", "time,a,b\n0,1,2\n1,1,2\n2,1,2\n"));
            QFAIL("the sample limit was not applied");
        } catch (const ImportError &e) {
            QCOMPARE(e.line(), qint64(3));
            QVERIFY2(e.text().contains("more than 4 samples (3 columns x 2 rows)"), qPrintable(e.text()));
        }
    }

    void testZeroFilledFileIsRefusedAtOnceAsBinary()
    {
        // A sparse 256 MiB file of zero bytes and no line break (like a 2 GB one):
        // refused from its first bytes, not decoded as a header of that size.
        const QString path = m_dir.filePath("zeros.csv");
        QVERIFY(QFile::resize(write("zeros.csv", QByteArray(1, '\0')), qint64(256) << 20));
        const ImportError e = failure(path);
        QCOMPARE(e.line(), qint64(1));
        QVERIFY2(e.text().contains("binary content"), qPrintable(e.text()));
    }

    void testReadsTheBenchmarkGeneratorOutputBack()
    {
        const QString path = m_dir.filePath("bench.csv");
        sare::storage::ImportBenchmark::writeCsv(path, 0.2);
        const Recording r = CsvReader().read(path);
        QCOMPARE(r.channels.size(), std::size_t(8));
        QVERIFY(std::abs(r.channels[0].sampleRateHz - 10000.0) < 1e-6);
        QVERIFY(r.channels[0].samples.size() > 1000);
        QCOMPARE(r.channels[0].samples[0], 0.0); // sin(0) terms: 0.8 sin(0) + 0.3 sin(0)
    }

    void testLargeFilesReadThroughTheMappedWindowAsFromMemory()
    {
        // A mapped file read through its MappedReadWindow (tst_mappedreadwindow
        // drops pages behind on a file past the whole-file size) gives the
        // samples of the same bytes parsed from memory, CSV and LabChart, twice.
        const QString csv = m_dir.filePath("window.csv"), labchart = m_dir.filePath("window.txt");
        sare::storage::ImportBenchmark::writeCsv(csv, 24.0);
        sare::storage::ImportBenchmark::writeLabChartText(labchart, 24.0);
        for (const QString &path : {csv, labchart}) {
            QFile f(path);
            QVERIFY(f.open(QIODevice::ReadOnly));
            const QByteArray bytes = f.readAll();
            QVERIFY(bytes.size() > 20 * 1024 * 1024);
            const std::string_view text(bytes.constData(), std::size_t(bytes.size()));
            const bool isCsv = path == csv;
            const Recording fromMemory =
                isCsv ? CsvReader().parse(text, path) : sare::storage::LabChartTextReader().parse(text, path);
            for (int pass = 0; pass < 2; ++pass) {
                const Recording mapped = sare::storage::RecordingReader().read(path);
                QCOMPARE(mapped.format, fromMemory.format);
                QCOMPARE(mapped.channels.size(), fromMemory.channels.size());
                for (std::size_t c = 0; c < mapped.channels.size(); ++c)
                    QVERIFY(mapped.channels[c].samples == fromMemory.channels[c].samples);
            }
            QVERIFY(f.seek(0));
            QCOMPARE(f.readAll(), bytes); // dropping pages of a read-only mapping leaves the file alone
        }
    }
};

QTEST_GUILESS_MAIN(TestCsvReader)
#include "tst_csvreader.moc"
