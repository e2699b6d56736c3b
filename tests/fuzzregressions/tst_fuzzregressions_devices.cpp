// Replays the fuzzers' finds and seeds for the CAN frame codec and the DBC parser through
// the normal code: frames decoded on one codec as the link does (the input format is
// fuzz/FrameInput.h), DBC text through parseDbc. Bad input must give a rejection with a
// reason or a DbcParseError, never another exception or a crash.

#include "FuzzInputs.h"

#include "devices/DbcParser.h"
#include "fuzz/FrameInput.h"

#include <exception>

class TestFuzzRegressionsDevices : public QObject {
    Q_OBJECT

private slots:
    void frameCodec_data() { sare::fuzzreg::addInputs("fuzz_frame_codec"); }
    void frameCodec()
    {
        QFETCH(QString, path);
        const QByteArray bytes = sare::fuzzreg::readInput(path);
        const auto frames = sare::fuzz::framesFromInput(
            reinterpret_cast<const std::uint8_t *>(bytes.constData()), std::size_t(bytes.size()));
        try {
            const auto broken = sare::fuzz::decodeAll(frames);
            QVERIFY2(!broken, broken ? broken->c_str() : "");
        } catch (const std::exception &e) {
            QFAIL(
                qPrintable(QStringLiteral("escaped the decoder: %1").arg(QString::fromLocal8Bit(e.what()))));
        }
    }

    void dbcParser_data() { sare::fuzzreg::addInputs("fuzz_dbc_parser"); }
    void dbcParser()
    {
        QFETCH(QString, path);
        try {
            const sare::devices::DbcFile dbc = sare::devices::parseDbc(sare::fuzzreg::readInput(path), path);
            for (const sare::devices::DbcMessage &m : dbc.messages)
                QVERIFY(dbc.message(m.id));
        } catch (const sare::devices::DbcParseError &e) {
            QVERIFY(*e.what() != '\0');
        } catch (const std::exception &e) {
            QFAIL(qPrintable(QStringLiteral("escaped the parser: %1").arg(QString::fromLocal8Bit(e.what()))));
        }
    }
};

QTEST_GUILESS_MAIN(TestFuzzRegressionsDevices)
#include "tst_fuzzregressions_devices.moc"
