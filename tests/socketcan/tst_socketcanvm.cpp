// SocketCanVmTest.h says what this is; here the set-up, checks a and b and the helpers.
#include "SocketCanVmTest.h"

#include "CandumpRates.h"

#include <QFileInfo>
#include <QJsonArray>

using sare::test::CandumpLog;
using sare::test::Program;
using sare::test::runTool;

const QString kSare = QStringLiteral(SARE_CLI_PATH);
const QString kBus = QStringLiteral("socketcan:vcan0");

QString readText(const QString &path)
{
    QFile f(path);
    return f.open(QIODevice::ReadOnly) ? QString::fromLatin1(f.readAll()).trimmed() : QString();
}

QString jsonText(const QJsonObject &o)
{
    return QString::fromUtf8(QJsonDocument(o).toJson(QJsonDocument::Compact));
}

void verifyNodesOnline(const QJsonObject &json, const char *who)
{
    const QJsonObject nodes = json[QStringLiteral("nodes")].toObject();
    QVERIFY2(!nodes.isEmpty(), qPrintable(QStringLiteral("%1: no \"nodes\" in %2").arg(who, jsonText(json))));
    for (const char *node : {"sks", "actuator"})
        QVERIFY2(nodes[QLatin1String(node)].toObject()[QStringLiteral("online")].toBool(),
                 qPrintable(QStringLiteral("%1: node %2 not online: %3").arg(who, node, jsonText(nodes))));
}

namespace {

// A sare command exists when its --help exits 0 (an unknown command is a usage error, 2).
bool sareHas(const QString &command)
{
    Program p(QStringLiteral("has-") + command, kSare, {command, QStringLiteral("--help")});
    return p.start() && p.finish(30000) == 0;
}

} // namespace

// candump on "any": a socket bound to vcan0 itself gets ENETDOWN and candump exits when the
// interface goes down (check d); one bound to all interfaces keeps listening. Its log goes to
// the guest's tmpfs: written over 9p, candump fell behind and the kernel dropped half the
// frames from its socket. -d reports such drops in the log, -r gives it a deep socket buffer.
std::unique_ptr<Program> TestSocketCanVm::startCandump(const QString &name)
{
    auto p = std::make_unique<Program>(name, QStringLiteral("candump"),
                                       QStringList{"-L", "-d", "-r", "4194304", "any"});
    p->setOutputFile(workPath(name + QLatin1String(".log")));
    if (!p->start())
        return nullptr;
    return p;
}

// Stops candump and reads its log (kept with the other output for the post-mortem).
CandumpLog TestSocketCanVm::stopCandump(Program &candump, const QString &name)
{
    candump.terminate();
    const QString log = workPath(name + QLatin1String(".log"));
    QFile::remove(outPath(name + QLatin1String(".log")));
    QFile::copy(log, outPath(name + QLatin1String(".log")));
    return CandumpLog::read(log);
}

// The simulated suit alone on vcan0; waits for its "emulate: " line (bus device connected).
std::unique_ptr<Program> TestSocketCanVm::startEmulate(const QString &name, const QString &scenario)
{
    auto p = std::make_unique<Program>(
        name, kSare,
        QStringList{"emulate", "--connect", kBus, "--scenario", scenario, "--duration", "600", "--json"});
    if (!p->start() || !p->waitForStderr("emulate: ", 60000)) {
        qWarning("%s", qPrintable(p->describe()));
        return nullptr;
    }
    return p;
}

std::unique_ptr<Program> TestSocketCanVm::startRecord(const QString &name, const QString &edf, int seconds)
{
    auto p = std::make_unique<Program>(name, kSare,
                                       QStringList{"record", "--connect", kBus, "--out", edf, "--duration",
                                                   QString::number(seconds), "--arm", "--json"});
    if (!p->start())
        return nullptr;
    return p;
}

// Waits until candump's log holds a frame of `id`.
bool TestSocketCanVm::waitForFrame(const QString &logName, quint32 id, int timeoutMs)
{
    const QByteArray needle =
        QByteArray(" ") + QByteArray::number(id, 16).toUpper().rightJustified(3, '0') + '#';
    QDeadlineTimer deadline(timeoutMs);
    for (;;) {
        QFile f(workPath(logName + QLatin1String(".log")));
        if (f.open(QIODevice::ReadOnly) && f.readAll().contains(needle))
            return true;
        if (deadline.hasExpired())
            return false;
        QTest::qWait(100);
    }
}

void TestSocketCanVm::initTestCase()
{
    if (readText(QStringLiteral("/sys/class/net/vcan0/type")) != QLatin1String("280")) // ARPHRD_CAN
        QSKIP("no vcan0 here: this test runs inside scripts/socketcan-vm/run-in-vm.sh");
    QVERIFY(m_work.isValid());
    m_out = qEnvironmentVariable("SARE_VM_OUT", m_work.path());
    Program dbc(QStringLiteral("can-dbc"), kSare, {"can", "dbc", "--json"});
    QVERIFY(dbc.start());
    QCOMPARE(dbc.finish(60000), 0);
    QString error;
    const QJsonObject table = dbc.json(&error);
    QVERIFY2(error.isEmpty(), qPrintable(error));
    for (const QJsonValue v :
         table[QStringLiteral("bus_load")].toObject()[QStringLiteral("frames")].toArray()) {
        const QJsonObject f = v.toObject();
        m_frames.append({f[QStringLiteral("id")].toString().toUInt(nullptr, 16),
                         f[QStringLiteral("name")].toString(), f[QStringLiteral("rate_hz")].toDouble()});
    }
    QVERIFY2(m_frames.size() >= 5, "sare can dbc --json lists too few periodic frames");
    m_hasEmulate = sareHas(QStringLiteral("emulate"));
    m_hasRecord = sareHas(QStringLiteral("record"));
    qInfo("sare emulate: %s; sare record: %s", m_hasEmulate ? "yes" : "not in this build",
          m_hasRecord ? "yes" : "not in this build");
}

void TestSocketCanVm::cleanupTestCase()
{
    // Whatever check f left behind, for any check run after it by name.
    runTool(QStringLiteral("tc"), {"qdisc", "del", "dev", "vcan0", "root"});
}

void TestSocketCanVm::vcanRoundTrip()
{
    const int flags = readText(QStringLiteral("/sys/class/net/vcan0/flags")).toInt(nullptr, 16);
    QVERIFY2(flags & 0x1, "vcan0 is not up (IFF_UP)");
    auto dump = startCandump(QStringLiteral("roundtrip-candump"));
    QVERIFY(dump);
    // candump binds a moment after it starts: send until it has seen one, then the frame whose
    // bytes are compared.
    bool seen = false;
    for (int i = 0; i < 50 && !seen; ++i) {
        QCOMPARE(runTool(QStringLiteral("cansend"), {"vcan0", "7A0#00"}), QString());
        seen = waitForFrame(QStringLiteral("roundtrip-candump"), 0x7A0, 200);
    }
    QVERIFY2(seen, "candump never saw a frame cansend wrote");
    QCOMPARE(runTool(QStringLiteral("cansend"), {"vcan0", "7A1#DEADBEEF01020304"}), QString());
    QVERIFY(waitForFrame(QStringLiteral("roundtrip-candump"), 0x7A1, 5000));
    stopCandump(*dump, QStringLiteral("roundtrip-candump"));
    QVERIFY(
        readText(workPath(QStringLiteral("roundtrip-candump.log"))).contains("vcan0 7A1#DEADBEEF01020304"));
}

void TestSocketCanVm::studioOnVcan()
{
#ifndef SARE_STUDIO_PATH
    QSKIP("built without the GUI");
#else
    auto dump = startCandump(QStringLiteral("studio-candump"));
    QVERIFY(dump);
    std::unique_ptr<Program> suit;
    if (m_hasEmulate) {
        suit = startEmulate(QStringLiteral("studio-emulate"), QStringLiteral("unloaded-unassisted"));
        QVERIFY(suit);
    }
    const QString png = outPath(QStringLiteral("studio.png"));
    Program studio(QStringLiteral("studio"), QStringLiteral(SARE_STUDIO_PATH),
                   {"--connect", kBus, "--status-json", "--screenshot", png, "--quit-after", "4000",
                    "--database", workPath(QStringLiteral("studio.sqlite"))});
    QVERIFY(studio.start());
    const int rc = studio.finish(120000);
    if (suit)
        suit->terminate();
    const CandumpLog log = stopCandump(*dump, QStringLiteral("studio-candump"));
    QVERIFY2(rc == 0, qPrintable(studio.describe()));

    QString error;
    const QJsonObject status = studio.json(&error);
    QVERIFY2(error.isEmpty(), qPrintable(error));
    qInfo("sare-studio --status-json: %s (ran %lld ms)", qPrintable(jsonText(status)), studio.elapsedMs());
    QVERIFY2(status[QStringLiteral("connected")].toBool(), qPrintable(studio.describe()));
    QFile shot(png);
    QVERIFY2(shot.open(QIODevice::ReadOnly) && shot.read(8) == QByteArray("\x89PNG\r\n\x1a\n", 8),
             "no PNG screenshot written");
    // The link is up when the host's own heartbeat went over vcan0 (the kernel saw it).
    QVERIFY2(log.times.value(0x200).size() >= 3, "no host heartbeat (0x200) from sare-studio on vcan0");
    if (suit) {
        QVERIFY2(status[QStringLiteral("frames_received")].toDouble() > 0, "sare-studio received no frames");
        verifyNodesOnline(status, "sare-studio --status-json");
    }
    // Qt's socketcan plugin asks libsocketcan for its default 500 kbit/s, which a vcan (or an
    // interface systemd-networkd configured) refuses: the program must not ask for a bitrate.
    QVERIFY2(!studio.err().contains("Cannot apply parameter"), qPrintable(studio.describe()));
#endif
}

QTEST_GUILESS_MAIN(TestSocketCanVm)
