// `sare can dbc` through the real binary: the table it prints is the devices frame table.
#include "devices/SuitProtocol.h"
#include "tests/app/SareCli.h"

#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QProcess>
#include <QTest>

using namespace sare::devices;

namespace {

using Run = sare::test::CliRun;
using sare::test::runSare;

} // namespace

class TestCanCli : public QObject {
    Q_OBJECT
private Q_SLOTS:
    void testJsonListsEveryFrameAndSignalOfTheTable()
    {
        const Run r = runSare({"can", "dbc", "--json"});
        QCOMPARE(r.exitCode, 0);
        QJsonParseError error;
        const QJsonObject o = QJsonDocument::fromJson(r.out, &error).object();
        QVERIFY2(error.error == QJsonParseError::NoError, qPrintable(error.errorString()));
        QCOMPARE(o["bitrate_bps"].toInt(), 1000000);
        const QJsonArray frames = o["frames"].toArray();
        QCOMPARE(frames.size(), qsizetype(suitFrames().size()));
        for (qsizetype i = 0; i < frames.size(); ++i) {
            const CanFrameSpec &spec = suitFrames()[std::size_t(i)];
            const QJsonObject f = frames[i].toObject();
            QCOMPARE(f["id_decimal"].toInt(), int(spec.id));
            QCOMPARE(f["name"].toString(), QString(spec.name));
            QCOMPARE(f["dlc"].toInt(), spec.dlc);
            QCOMPARE(f["cycle_ms"].toInt(), spec.cycleMs);
            const QJsonArray sigs = f["signals"].toArray();
            QCOMPARE(sigs.size(), qsizetype(spec.signalSpecs.size()));
            for (qsizetype k = 0; k < sigs.size(); ++k) {
                const CanSignalSpec &s = spec.signalSpecs[std::size_t(k)];
                const QJsonObject j = sigs[k].toObject();
                QCOMPARE(j["name"].toString(), QString(s.name));
                QCOMPARE(j["start_bit"].toInt(), s.startBit);
                QCOMPARE(j["length"].toInt(), s.lengthBits);
                QCOMPARE(j["factor"].toDouble(), s.factor);
                QCOMPARE(j["min"].toDouble(), s.minimum);
                QCOMPARE(j["max"].toDouble(), s.maximum);
                QCOMPARE(j["unit"].toString(), QString(s.unit));
            }
        }
        QCOMPARE(frames[0].toObject()["id"].toString(), QString("0x010"));
        QCOMPARE(frames[2].toObject()["id"].toString(), QString("0x110"));
    }
    void testJsonBusLoadIsTheComputedLoadBelowHalf()
    {
        const Run r = runSare({"can", "dbc", "--json"});
        QCOMPARE(r.exitCode, 0);
        const QJsonObject load = QJsonDocument::fromJson(r.out).object()["bus_load"].toObject();
        QCOMPARE(load["bits_per_second"].toDouble(), defaultBusLoad().bitsPerSecond);
        QVERIFY(load["fraction"].toDouble() > 0.0);
        QVERIFY(load["fraction"].toDouble() < 0.5);
        const QJsonObject stop = QJsonDocument::fromJson(r.out).object()["bus_load_with_estop"].toObject();
        QVERIFY(stop["bits_per_second"].toDouble() > load["bits_per_second"].toDouble());
    }
    void testTextPrintsTableAndLoad()
    {
        const Run r = runSare({"can", "dbc"});
        QCOMPARE(r.exitCode, 0);
        const QString text = QString::fromUtf8(r.out);
        QVERIFY(text.contains("0x110  SksPressure"));
        QVERIFY(text.contains("Pressure"));
        QVERIFY(text.contains("[0, 600] kPa"));
        QVERIFY(text.contains("[-2000, 2000] N"));
        QVERIFY2(text.contains("total 138155 bit/s = 13.8 %"), qPrintable(text));
    }
    void testUnknownOptionIsAUsageError()
    {
        const Run r = runSare({"can", "dbc", "--bogus"});
        QCOMPARE(r.exitCode, 2);
        QVERIFY(r.err.contains("--bogus"));
        QVERIFY(r.err.contains("usage: sare can dbc"));
        QVERIFY(r.out.isEmpty());
    }
    void testMissingOrUnknownSubcommandIsAUsageError()
    {
        QCOMPARE(runSare({"can"}).exitCode, 2);
        const Run r = runSare({"can", "monitor"});
        QCOMPARE(r.exitCode, 2);
        QVERIFY(r.err.contains("monitor"));
    }
};

QTEST_GUILESS_MAIN(TestCanCli)
#include "tst_cancli.moc"
