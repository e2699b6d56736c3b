// `sare emg channels FILE` end to end through the built binary.

#include "tests/app/SareCli.h"
#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QProcess>
#include <QTemporaryDir>
#include <QTest>

namespace {

using Run = sare::test::CliRun;
using sare::test::runSare;

const QString kLabChart = QStringLiteral(SARE_TEST_DATA_DIR "/labchart/labchart_file.example.txt");
const QString kHypnogram = QStringLiteral(SARE_TEST_DATA_DIR "/edf/SC4001EC-Hypnogram.edf");

} // namespace

class TestChannelsCli : public QObject {
    Q_OBJECT

private Q_SLOTS:
    void testJsonListsLabChartChannelsAndEvents()
    {
        const Run r = runSare({"emg", "channels", kLabChart, "--json"});
        QCOMPARE(r.exitCode, 0);
        const QJsonObject o = QJsonDocument::fromJson(r.out).object();
        QCOMPARE(o.value("format").toString(), QString("labchart"));
        QCOMPARE(o.value("start").toString(), QString("2025-07-17T15:34:45.691"));
        QCOMPARE(o.value("events").toInt(), 312);
        const QJsonArray channels = o.value("channels").toArray();
        QCOMPARE(channels.size(), 9);
        const QJsonObject emg = channels.at(2).toObject();
        QCOMPARE(emg.value("name").toString(), QString("EMG"));
        QCOMPARE(emg.value("unit").toString(), QString("mV"));
        QCOMPARE(emg.value("fs_hz").toDouble(), 100.0);
        QCOMPARE(emg.value("samples").toInt(), 36000);
        QCOMPARE(emg.value("duration_s").toDouble(), 360.0);
        QVERIFY(emg.value("min").toDouble() < emg.value("max").toDouble());
    }

    void testTextOutputNamesFormatChannelsAndEvents()
    {
        const Run r = runSare({"emg", "channels", kHypnogram});
        QCOMPARE(r.exitCode, 0);
        const QString text = QString::fromUtf8(r.out);
        QVERIFY(text.contains("format: edf+"));
        QVERIFY(text.contains("channels: 0"));
        QVERIFY(text.contains("events: 154"));
    }

    void testCsvNeedsFsWithoutTimeColumn()
    {
        QTemporaryDir dir;
        const QString path = dir.filePath("nofs.csv");
        QFile f(path);
        QVERIFY(f.open(QIODevice::WriteOnly));
        f.write("EMG\n1\n2\nabc\n");
        f.close();
        Run r = runSare({"emg", "channels", path, "--fs", "1000", "--json"});
        QCOMPARE(r.exitCode, 1);
        QVERIFY2(r.err.contains(path.toUtf8() + ":4: field 'EMG': 'abc' is not a number"), r.err.constData());
        const QString clean = dir.filePath("clean.csv");
        QFile g(clean);
        QVERIFY(g.open(QIODevice::WriteOnly));
        g.write("EMG\n1\n2\n");
        g.close();
        r = runSare({"emg", "channels", clean});
        QCOMPARE(r.exitCode, 1);
        QVERIFY2(r.err.contains("field 'fs'"), r.err.constData());
        r = runSare({"emg", "channels", clean, "--fs", "250", "--json"});
        QCOMPARE(r.exitCode, 0);
        QCOMPARE(QJsonDocument::fromJson(r.out)
                     .object()
                     .value("channels")
                     .toArray()
                     .at(0)
                     .toObject()
                     .value("fs_hz")
                     .toDouble(),
                 250.0);
    }

    void testBadUsageExitsTwo()
    {
        QCOMPARE(runSare({"emg", "channels"}).exitCode, 2);
        QCOMPARE(runSare({"emg", "channels", kLabChart, "--format", "xls"}).exitCode, 2);
        QCOMPARE(runSare({"emg", "channels", kLabChart, "--fs", "abc"}).exitCode, 2);
        QCOMPARE(runSare({"bench", "import", "--megabytes", "-3"}).exitCode, 2);
    }

    void testMissingFileExitsOne()
    {
        const Run r = runSare({"emg", "channels", "/nonexistent/file.txt"});
        QCOMPARE(r.exitCode, 1);
        QVERIFY(r.err.contains("/nonexistent/file.txt"));
    }

    void testBenchImportReportsBothFormats()
    {
        const Run r = runSare({"bench", "import", "--megabytes", "0.5", "--json"});
        QCOMPARE(r.exitCode, 0);
        const QJsonArray formats = QJsonDocument::fromJson(r.out).object().value("formats").toArray();
        QCOMPARE(formats.size(), 2);
        QCOMPARE(formats.at(0).toObject().value("format").toString(), QString("labchart"));
        QVERIFY(formats.at(1).toObject().value("megabytes").toDouble() >= 0.5);
        QVERIFY(formats.at(1).toObject().value("samples").toDouble() > 0);
    }
};

QTEST_GUILESS_MAIN(TestChannelsCli)
#include "tst_channelscli.moc"
