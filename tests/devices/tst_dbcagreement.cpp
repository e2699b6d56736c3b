// resources/can/sare.dbc (as compiled into the programs) must say exactly what the frame
// table in devices/SuitProtocol.cpp says, signal by signal.
#include "devices/DbcParser.h"
#include "devices/SuitProtocol.h"
#include "resources/ResourcePaths.h"

#include <QTest>
#include <cmath>
#include <set>

using namespace sare::devices;

namespace {

DbcFile compiledDbc()
{
    const QByteArray text = sare::resources::readResource(sare::resources::canDbcPath());
    if (text.isEmpty())
        qFatal("resource %s is missing or empty", qPrintable(sare::resources::canDbcPath()));
    return parseDbc(text, QStringLiteral("sare.dbc"));
}

QStringList receiverList(const char *receivers)
{
    return QString::fromLatin1(receivers).split(',');
}

} // namespace

class TestDbcAgreement : public QObject {
    Q_OBJECT
private Q_SLOTS:
    void testDbcDeclaresTheThreeNodes()
    {
        QCOMPARE(compiledDbc().nodes, (QStringList{"SKS", "ACT", "HOST"}));
    }
    void testDbcHasExactlyTheTableFrames()
    {
        const DbcFile dbc = compiledDbc();
        std::set<std::uint32_t> tableIds, dbcIds;
        for (const CanFrameSpec &f : suitFrames())
            tableIds.insert(f.id);
        for (const DbcMessage &m : dbc.messages)
            dbcIds.insert(m.id);
        QVERIFY(tableIds == dbcIds);
    }
    void testEveryFrameAgreesSignalBySignal()
    {
        const DbcFile dbc = compiledDbc();
        for (const CanFrameSpec &f : suitFrames()) {
            const QString where = QStringLiteral("frame 0x%1 %2").arg(f.id, 3, 16, QChar('0')).arg(f.name);
            const DbcMessage *m = dbc.message(f.id);
            QVERIFY2(m, qPrintable(where + " missing from the DBC"));
            QCOMPARE(m->name, QString::fromLatin1(f.name));
            QCOMPARE(m->dlc, f.dlc);
            QCOMPARE(m->cycleTimeMs, f.cycleMs);
            if (f.sender == kAnySender) {
                QCOMPARE(m->sender, QString("Vector__XXX"));
                QCOMPARE(m->extraSenders, (QStringList{"SKS", "ACT", "HOST"}));
            } else {
                QCOMPARE(m->sender, QString::fromLatin1(senderName(f.sender)));
            }
            QCOMPARE(m->signalList.size(), f.signalSpecs.size());
            for (const CanSignalSpec &s : f.signalSpecs) {
                const QString sigWhere = where + "." + s.name;
                const DbcSignal *d = m->signal(QString::fromLatin1(s.name));
                QVERIFY2(d, qPrintable(sigWhere + " missing from the DBC"));
                QVERIFY2(d->littleEndian, qPrintable(sigWhere + " is not @1 (Intel)"));
                QVERIFY2(d->startBit == s.startBit, qPrintable(sigWhere + " start bit"));
                QVERIFY2(d->lengthBits == s.lengthBits, qPrintable(sigWhere + " length"));
                QVERIFY2(d->isSigned == s.isSigned, qPrintable(sigWhere + " signedness"));
                QVERIFY2(d->factor == s.factor, qPrintable(sigWhere + " factor"));
                QVERIFY2(d->offset == s.offset, qPrintable(sigWhere + " offset"));
                QVERIFY2(d->minimum == s.minimum, qPrintable(sigWhere + " minimum"));
                QVERIFY2(d->maximum == s.maximum, qPrintable(sigWhere + " maximum"));
                QVERIFY2(d->unit == QString::fromLatin1(s.unit), qPrintable(sigWhere + " unit"));
                QVERIFY2(d->receivers == receiverList(f.receivers), qPrintable(sigWhere + " receivers"));
                std::map<int, QString> names;
                for (const ValueName &v : s.valueNames)
                    names[v.value] = QString::fromLatin1(v.name);
                QVERIFY2(d->valueNames == names, qPrintable(sigWhere + " VAL_ table"));
            }
        }
    }
    void testSignalsFitTheirFramesWithoutOverlap()
    {
        for (const CanFrameSpec &f : suitFrames()) {
            std::uint64_t used = 0;
            for (const CanSignalSpec &s : f.signalSpecs) {
                QVERIFY2(s.startBit + s.lengthBits <= 8 * f.dlc, s.name);
                const std::uint64_t bits = ((std::uint64_t{1} << s.lengthBits) - 1) << s.startBit;
                QVERIFY2((used & bits) == 0, qPrintable(QString("%1.%2 overlaps").arg(f.name, s.name)));
                used |= bits;
                // The range must be representable in the signal's bits.
                const double rawLo = (s.minimum - s.offset) / s.factor,
                             rawHi = (s.maximum - s.offset) / s.factor;
                const double limLo = s.isSigned ? -std::ldexp(1.0, s.lengthBits - 1) : 0.0;
                const double limHi =
                    s.isSigned ? std::ldexp(1.0, s.lengthBits - 1) - 1 : std::ldexp(1.0, s.lengthBits) - 1;
                QVERIFY2(rawLo >= limLo - 1e-9 && rawHi <= limHi + 1e-9,
                         qPrintable(QString("%1.%2 range").arg(f.name, s.name)));
            }
        }
    }
    void testPeriodicFramesEndInCrcAndCarryA4BitCounter()
    {
        for (const CanFrameSpec &f : suitFrames()) {
            if (!f.countsInDefaultLoad && f.id != frame_id::EStop)
                continue; // the identity request is a plain event frame
            const CanSignalSpec *crc = f.signalWithRole(SignalRole::Crc);
            const CanSignalSpec *counter = f.signalWithRole(SignalRole::Counter);
            QVERIFY2(crc && counter, f.name);
            QCOMPARE(crc->startBit, 8 * (f.dlc - 1));
            QCOMPARE(crc->lengthBits, 8);
            QCOMPARE(counter->lengthBits, 4);
        }
    }
    void testEStopHasTheLowestId()
    {
        for (const CanFrameSpec &f : suitFrames())
            QVERIFY(f.id >= frame_id::EStop);
        QCOMPARE(suitFrames().front().id, frame_id::EStop);
    }
    void testParserNamesLineOfMalformedSignal()
    {
        const QByteArray text =
            "BU_: SKS\n\nBO_ 272 SksPressure: 5 SKS\n SG_ Pressure : 0|16@1+ (0.01,0) [0|600 \"kPa\" HOST\n";
        try {
            parseDbc(text, "broken.dbc");
            QFAIL("expected DbcParseError");
        } catch (const DbcParseError &e) {
            QVERIFY2(QString(e.what()).startsWith("broken.dbc:4:"), e.what());
        }
    }
    void testDefaultBusLoadIsBelowHalfTheBus()
    {
        QCOMPARE(worstCaseFrameBits(8), 135);
        const BusLoad load = defaultBusLoad();
        QCOMPARE(load.bitsPerSecond, 138155.0); // the figure in the DBC's comment
        QVERIFY(load.fraction < 0.5);
        QVERIFY(defaultBusLoad(true).fraction < 0.5);
        QVERIFY(compiledDbcComment().contains("138155 bit/s"));
    }

private:
    static QString compiledDbcComment()
    {
        return QString::fromUtf8(sare::resources::readResource(sare::resources::canDbcPath()));
    }
};

QTEST_APPLESS_MAIN(TestDbcAgreement)
#include "tst_dbcagreement.moc"
