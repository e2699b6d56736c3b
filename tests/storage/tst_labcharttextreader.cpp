// LabChartTextReader on the real six-block export in tests/data/labchart and
// on generated bad files. Expected values are copied from the file's text at
// the line numbers given.

#include "core/storage/ImportError.h"
#include "core/storage/LabChartTextReader.h"

#include <QFile>
#include <QFileInfo>
#include <QTemporaryDir>
#include <QTest>
#include <cmath>

using sare::storage::ImportError;
using sare::storage::ImportOptions;
using sare::storage::LabChartTextReader;
using sare::storage::Recording;

namespace {

const QString kExample = QStringLiteral(SARE_TEST_DATA_DIR "/labchart/labchart_file.example.txt");

// A small valid export: two channels, a time column, CRLF.
QByteArray header(const char *interval = "0.01 s", const char *titles = "\tEMG\tForce")
{
    return QByteArray("Interval=\t") + interval +
           "\r\nExcelDateTime=\t4.5855649139942347e+04\t07/17/25 15:34:45.691019\r\n"
           "TimeFormat=\tStartOfBlock\r\nDateFormat=\t\r\nChannelTitle=" +
           titles +
           "\r\nRange=\t2.000 mV\t10.00 V\r\nUnitName=\t*\tN\r\nTopValue=\t*\t*\r\nBottomValue=\t*\t*\r\n";
}

} // namespace

class TestLabChartTextReader : public QObject {
    Q_OBJECT

    QTemporaryDir m_dir;
    Recording m_example;

    QString write(const QString &name, const QByteArray &bytes)
    {
        const QString path = m_dir.filePath(name);
        QFile f(path);
        if (!f.open(QIODevice::WriteOnly) || f.write(bytes) != bytes.size())
            qFatal("cannot write %s", qPrintable(path));
        return path;
    }

    // Reads and expects an ImportError; returns it for the caller to inspect.
    static ImportError failure(const QString &path)
    {
        try {
            LabChartTextReader().read(path);
        } catch (const ImportError &e) {
            return e;
        }
        qFatal("no ImportError for %s", qPrintable(path));
    }

private Q_SLOTS:
    void initTestCase()
    {
        QVERIFY(m_dir.isValid());
        m_example = LabChartTextReader().read(kExample);
    }

    void testJoinsSixBlocksIntoNineContinuousChannels()
    {
        QCOMPARE(m_example.format, QString("labchart"));
        QCOMPARE(m_example.channels.size(), std::size_t(9));
        const QStringList names{"PushSWE",      "Flow",        "EMG",        "Pressure",  "Flow BIS",
                                "Inspi cyclic", "Expi cyclic", "L/m -> L/s", "VolumeResp"};
        for (std::size_t c = 0; c < 9; ++c) {
            QCOMPARE(m_example.channels[c].name, names[qsizetype(c)]);
            QCOMPARE(m_example.channels[c].sampleRateHz, 100.0);
            QCOMPARE(m_example.channels[c].samples.size(), std::size_t(36000)); // 6 blocks x 6000 rows
            QCOMPARE(m_example.channels[c].gapSamples, std::size_t(0));
            QCOMPARE(m_example.channels[c].startOffsetS, 0.5); // first row: time 0.5, StartOfBlock
        }
        QCOMPARE(m_example.blocks.size(), std::size_t(6));
        const qint64 headerLines[] = {1, 6010, 12019, 18028, 24037, 30046};
        for (std::size_t b = 0; b < 6; ++b) {
            QCOMPARE(m_example.blocks[b].firstSample, b * 6000);
            QCOMPARE(m_example.blocks[b].sourceLine, headerLines[b]);
            QVERIFY(std::abs(m_example.blocks[b].startS - (0.5 + 60.0 * double(b))) < 1e-9);
        }
    }

    void testValuesMatchTheTextAtKnownLines()
    {
        const auto &ch = m_example.channels;
        // line 10: 0.5  3.202508  -42.38833  0.6476563  24.43683 ... -0.003620859
        QCOMPARE(ch[0].samples[0], 3.202508);
        QCOMPARE(ch[1].samples[0], -42.38833);
        QCOMPARE(ch[2].samples[0], 0.6476563);
        QCOMPARE(ch[8].samples[0], -0.003620859);
        // line 203 (block 1, row 193): 2.43  3.202602 -1.810751 0.1210938 ... 1.469056e-08 ... -0.7678903  #*
        // INSPI
        QCOMPARE(ch[0].samples[193], 3.202602);
        QCOMPARE(ch[2].samples[193], 0.1210938);
        QCOMPARE(ch[7].samples[193], -0.03017919);
        QCOMPARE(ch[6].samples[193], 1.469056e-08);
        // line 6020 (block 2, second row -> sample 6001): 0.51  3.202484  -31.22312 ... -0.007872116
        QCOMPARE(ch[0].samples[6001], 3.202484);
        QCOMPARE(ch[1].samples[6001], -31.22312);
        QCOMPARE(ch[8].samples[6001], -0.007872116);
        // line 36054, the last: 60.49  3.201203  -18.68673  0.2810937 ... -0.1942832
        QCOMPARE(ch[0].samples[35999], 3.201203);
        QCOMPARE(ch[2].samples[35999], 0.2810937);
        QCOMPARE(ch[8].samples[35999], -0.1942832);
    }

    void testUnitsComeFromUnitNameOrTheRange()
    {
        const QStringList units{"V", "", "mV", "cmH2O", "L/min", "", "", "L/s", "L/s.s"};
        for (std::size_t c = 0; c < 9; ++c)
            QCOMPARE(m_example.channels[c].unit, units[qsizetype(c)]);
        QCOMPARE(m_example.channels[1].physicalMax, 148.52);
        QCOMPARE(m_example.channels[1].physicalMin, -163.55);
        QVERIFY(std::isnan(m_example.channels[0].physicalMax)); // '*'
    }

    void testStartAndBlockTimesComeFromExcelDateTime()
    {
        QCOMPARE(m_example.start, QDateTime(QDate(2025, 7, 17), QTime(15, 34, 45, 691), Qt::UTC));
        QCOMPARE(m_example.blocks[1].recordedAt,
                 QDateTime(QDate(2025, 7, 17), QTime(15, 57, 43, 126), Qt::UTC));
        QCOMPARE(m_example.blocks[5].recordedAt,
                 QDateTime(QDate(2025, 7, 17), QTime(17, 6, 25, 651), Qt::UTC));
    }

    void testInlineCommentsBecomeEventsAtTheirRowTime()
    {
        // 311 rows carry comments; line 18246 carries two ("#* INSPI #* Para").
        QCOMPARE(m_example.events.size(), std::size_t(312));
        QCOMPARE(m_example.events[0].text, QString("INSPI")); // line 203, time 2.43
        QVERIFY(std::abs(m_example.events[0].timeS - 2.43) < 1e-9);
        QCOMPARE(m_example.events[1].text, QString("Dia1")); // line 229, time 2.69
        QVERIFY(std::abs(m_example.events[1].timeS - 2.69) < 1e-9);
        // line 18246: block 4, row 209 -> joined time 0.5 + (3 * 6000 + 209) / 100
        int found = 0;
        for (const auto &e : m_example.events) {
            if (std::abs(e.timeS - 182.59) < 1e-9) {
                QVERIFY(e.text == QLatin1String("INSPI") || e.text == QLatin1String("Para"));
                ++found;
            }
        }
        QCOMPARE(found, 2);
    }

    void testLfLineEndingsReadTheSameAsCrlf()
    {
        QFile f(kExample);
        QVERIFY(f.open(QIODevice::ReadOnly));
        QByteArray text = f.readAll();
        text.replace("\r\n", "\n");
        const Recording lf = LabChartTextReader().read(write("lf.txt", text));
        QCOMPARE(lf.channels.size(), m_example.channels.size());
        QCOMPARE(lf.channels[3].samples, m_example.channels[3].samples);
        QCOMPARE(lf.events.size(), m_example.events.size());
    }

    void testProgressIsReportedAndCanCancel()
    {
        qint64 lastDone = -1, total = 0;
        ImportOptions options;
        options.progress = [&](qint64 done, qint64 all) {
            lastDone = done;
            total = all;
            return true;
        };
        LabChartTextReader(options).read(kExample);
        QCOMPARE(total, QFileInfo(kExample).size());
        QCOMPARE(lastDone, total);

        options.progress = [](qint64, qint64) { return false; };
        bool cancelled = false;
        try {
            LabChartTextReader(options).read(kExample);
        } catch (const ImportError &e) {
            cancelled = e.isCancellation();
        }
        QVERIFY(cancelled);
    }

    void testNanAndBlankFieldsAreGapsNotZeros()
    {
        const Recording r = LabChartTextReader().read(
            write("gaps.txt", header() + "0\t1.5\t2\r\n0.01\tNaN\t3\r\n0.02\t\t4\r\n0.03\t2.5\t*\r\n"));
        QCOMPARE(r.channels[0].samples.size(), std::size_t(4));
        QVERIFY(std::isnan(r.channels[0].samples[1]));
        QVERIFY(std::isnan(r.channels[0].samples[2]));
        QVERIFY(std::isnan(r.channels[1].samples[3]));
        QCOMPARE(r.channels[0].gapSamples, std::size_t(2));
        QCOMPARE(r.channels[1].gapSamples, std::size_t(1));
        QCOMPARE(r.channels[1].unit, QString("N"));
        QCOMPARE(r.channels[0].unit, QString("mV"));
    }

    void testChannelCommentIsAttachedToItsChannel()
    {
        const Recording r = LabChartTextReader().read(
            write("chcomment.txt", header() + "0\t1\t2\r\n0.01\t1\t2\t#2 strap loose\r\n"));
        QCOMPARE(r.events.size(), std::size_t(1));
        QCOMPARE(r.events[0].text, QString("strap loose"));
        QCOMPARE(r.events[0].channel, QString("Force"));
        QVERIFY(std::abs(r.events[0].timeS - 0.01) < 1e-12);
    }

    void testTimeRestartWithoutHeaderStartsABlock()
    {
        const Recording r = LabChartTextReader().read(
            write("restart.txt", header() + "0\t1\t2\r\n0.01\t1\t2\r\n0\t3\t4\r\n0.01\t3\t4\r\n"));
        QCOMPARE(r.channels[0].samples.size(), std::size_t(4));
        QCOMPARE(r.blocks.size(), std::size_t(2));
        QCOMPARE(r.blocks[1].firstSample, std::size_t(2));
        QCOMPARE(r.blocks[1].sourceLine, qint64(12));
    }

    void testRejectsRowWithFewerColumnsThanItsHeader()
    {
        const QString path = write("short.txt", header() + "0\t1\t2\r\n0.01\t1\r\n");
        const ImportError e = failure(path);
        QCOMPARE(e.line(), qint64(11));
        QVERIFY2(e.text().startsWith(path + ":11: "), qPrintable(e.text()));
        QVERIFY2(e.text().contains("row has 2 columns") && e.text().contains("(line 5) has 3"),
                 qPrintable(e.text()));
    }

    void testRejectsTextInANumberFieldNamingLineAndChannel()
    {
        const QString path = write("text.txt", header() + "0\t1\t2\r\n0.01\t1\tabc\r\n");
        const ImportError e = failure(path);
        QCOMPARE(e.text(), path + ":11: field 'Force': 'abc' is not a number");
        QCOMPARE(e.field(), QString("Force"));
    }

    void testRejectsRateMismatchBetweenBlocksNamingTheIntervalLine()
    {
        const QString path = write("rates.txt", header() + "0\t1\t2\r\n" + header("0.001 s") + "0\t1\t2\r\n");
        const ImportError e = failure(path);
        QCOMPARE(e.line(), qint64(11)); // the second block's Interval= line
        QCOMPARE(e.field(), QString("Interval"));
        QVERIFY2(e.text().contains("1000 Hz") && e.text().contains("100 Hz"), qPrintable(e.text()));
    }

    void testRejectsChangedChannelListBetweenBlocks()
    {
        const QString path =
            write("titles.txt", header() + "0\t1\t2\r\n" + header("0.01 s", "\tEMG\tTorque") + "0\t1\t2\r\n");
        const ImportError e = failure(path);
        QCOMPARE(e.line(), qint64(15)); // the second block's ChannelTitle= line
        QCOMPARE(e.field(), QString("ChannelTitle"));
    }

    void testRejectsMissingRowsFoundByTheTimeColumn()
    {
        const ImportError e =
            failure(write("jump.txt", header() + "0\t1\t2\r\n0.01\t1\t2\r\n0.05\t1\t2\r\n"));
        QCOMPARE(e.line(), qint64(12));
        QCOMPARE(e.field(), QString("time"));
    }

    void testRejectsEmptyFileAndHeaderWithoutData()
    {
        const QString empty = write("empty.txt", {});
        QVERIFY(failure(empty).text().startsWith(empty + ": "));
        QVERIFY(failure(empty).text().contains("empty"));
        QVERIFY(failure(write("nodata.txt", header())).text().contains("no data rows"));
    }

    void testRejectsDataBeforeAnyHeader()
    {
        const ImportError e = failure(write("noheader.txt", "0\t1\t2\r\n"));
        QCOMPARE(e.line(), qint64(1));
    }

    void testRejectsMalformedInterval()
    {
        const ImportError e = failure(write("interval.txt", header("fast") + "0\t1\t2\r\n"));
        QCOMPARE(e.line(), qint64(1));
        QCOMPARE(e.field(), QString("Interval"));
    }

    void testByteOrderMarkIsSkipped()
    {
        const QByteArray text = "\xEF\xBB\xBF" + header() + "0\t1\t2\r\n0.01\t3\t4\r\n";
        QVERIFY(LabChartTextReader::looksLikeLabChart(text.toStdString()));
        const Recording r = LabChartTextReader().read(write("bom.txt", text));
        QCOMPARE(r.channels.size(), std::size_t(2));
        QCOMPARE(r.channels[0].samples, std::vector<double>({1.0, 3.0}));
        QCOMPARE(r.channels[1].samples, std::vector<double>({2.0, 4.0}));
    }

    void testMoreSamplesThanTheLimitIsRefusedNamingTheLine()
    {
        sare::storage::ImportOptions options;
        options.maxSamples = 5; // 2 channels: the third row is one too many
        try {
            LabChartTextReader(options).read(
                write("limit.txt", header() + "0\t1\t2\r\n0.01\t1\t2\r\n0.02\t1\t2\r\n"));
            QFAIL("the sample limit was not applied");
        } catch (const ImportError &e) {
            QCOMPARE(e.line(), qint64(12));
            QVERIFY2(e.text().contains("more than 5 samples"), qPrintable(e.text()));
        }
    }

    void testLooksLikeLabChartRecognisesTheHeader()
    {
        QVERIFY(LabChartTextReader::looksLikeLabChart(header().toStdString()));
        QVERIFY(!LabChartTextReader::looksLikeLabChart("time_s,EMG\n0,1\n"));
    }
};

QTEST_GUILESS_MAIN(TestLabChartTextReader)
#include "tst_labcharttextreader.moc"
