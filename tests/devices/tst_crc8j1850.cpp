#include "devices/Crc8J1850.h"
#include "devices/FrameLayout.h"

#include <QTest>

using namespace sare::devices;

class TestCrc8J1850 : public QObject {
    Q_OBJECT
private Q_SLOTS:
    void testCheckValueOf123456789Is0x4B()
    {
        const char *text = "123456789";
        QCOMPARE(crc8J1850(reinterpret_cast<const std::uint8_t *>(text), 9), std::uint8_t{0x4B});
    }
    void testAutosarReferenceVectors()
    {
        // AUTOSAR SWS CRC Library, CRC8 (SAE J1850) examples.
        const std::uint8_t zeros[] = {0x00, 0x00, 0x00, 0x00};
        const std::uint8_t mixed[] = {0xF2, 0x01, 0x83};
        const std::uint8_t ones[] = {0xFF, 0xFF, 0xFF, 0xFF};
        const std::uint8_t seq[] = {0x0F, 0xAA, 0x00, 0x55};
        const std::uint8_t mid[] = {0x00, 0xFF, 0x55, 0x11};
        const std::uint8_t nine[] = {0x33, 0x22, 0x55, 0xAA, 0xBB, 0xCC, 0xDD, 0xEE, 0xFF};
        const std::uint8_t three[] = {0x92, 0x6B, 0x55};
        QCOMPARE(crc8J1850(zeros, 4), std::uint8_t{0x59});
        QCOMPARE(crc8J1850(mixed, 3), std::uint8_t{0x37});
        QCOMPARE(crc8J1850(ones, 4), std::uint8_t{0x74});
        QCOMPARE(crc8J1850(seq, 4), std::uint8_t{0x79});
        QCOMPARE(crc8J1850(mid, 4), std::uint8_t{0xB8});
        QCOMPARE(crc8J1850(nine, 9), std::uint8_t{0xCB});
        QCOMPARE(crc8J1850(three, 3), std::uint8_t{0x8C});
    }
    void testUpdateInPiecesEqualsWhole()
    {
        const std::uint8_t data[] = {1, 2, 3, 4, 5, 6, 7};
        std::uint8_t reg = crc8J1850Update(kCrc8J1850Init, data, 3);
        reg = crc8J1850Update(reg, data + 3, 4);
        QCOMPARE(std::uint8_t(reg ^ kCrc8J1850FinalXor), crc8J1850(data, 7));
    }
    void testEverySingleBitFlipChangesTheCrc()
    {
        std::uint8_t data[] = {0x12, 0x34, 0x56, 0x78, 0x9A, 0xBC, 0xDE};
        const std::uint8_t good = crc8J1850(data, sizeof data);
        for (std::size_t byte = 0; byte < sizeof data; ++byte)
            for (int bit = 0; bit < 8; ++bit) {
                data[byte] ^= std::uint8_t(1u << bit);
                QVERIFY2(crc8J1850(data, sizeof data) != good,
                         qPrintable(QString("byte %1 bit %2").arg(byte).arg(bit)));
                data[byte] ^= std::uint8_t(1u << bit);
            }
    }
    void testFrameCrcCoversIdAndDataBeforeCrcByte()
    {
        // [ID low, ID high, data bytes before the CRC byte]
        const QByteArray payload = QByteArray::fromHex("3075000a00");
        const std::uint8_t expected[] = {0x10, 0x01, 0x30, 0x75, 0x00, 0x0a};
        QCOMPARE(frame_layout::frameCrc(0x110, payload), crc8J1850(expected, sizeof expected));
        // The same data under another ID gives another CRC.
        QVERIFY(frame_layout::frameCrc(0x010, payload) != frame_layout::frameCrc(0x110, payload));
        // The CRC byte itself is not covered.
        QByteArray other = payload;
        other[4] = char(0x5A);
        QCOMPARE(frame_layout::frameCrc(0x110, other), frame_layout::frameCrc(0x110, payload));
    }
};

QTEST_APPLESS_MAIN(TestCrc8J1850)
#include "tst_crc8j1850.moc"
