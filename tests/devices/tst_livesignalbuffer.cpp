#include "devices/LiveSignalBuffer.h"

#include <QTest>
#include <thread>

using sare::devices::LiveSample;
using sare::devices::LiveSignalBuffer;

class TestLiveSignalBuffer : public QObject {
    Q_OBJECT
private Q_SLOTS:
    void testDrainsInOrder()
    {
        LiveSignalBuffer buffer(8);
        for (int i = 0; i < 5; ++i)
            buffer.push(i * 0.002, 300.0 - i);
        std::vector<LiveSample> out;
        QCOMPARE(buffer.drainInto(out), std::size_t(5));
        QCOMPARE(out.front().value, 300.0);
        QCOMPARE(out.back().timeS, 4 * 0.002);
        QCOMPARE(buffer.drainInto(out), std::size_t(0));
    }
    void testDropsOldestWhenConsumerLags()
    {
        LiveSignalBuffer buffer(8); // capacity 8
        for (int i = 0; i < 20; ++i)
            buffer.push(i, i);
        std::vector<LiveSample> out;
        // a lagging consumer trusts capacity - 1 slots: the oldest may be under rewrite
        QCOMPARE(buffer.drainInto(out), std::size_t(7));
        QCOMPARE(out.front().value, 13.0);
        QCOMPARE(buffer.droppedForConsumer(), std::uint64_t(13));
    }
    void testConcurrentProducerNeverTearsOrReorders()
    {
        LiveSignalBuffer buffer(1024);
        constexpr int total = 400000;
        std::thread producer([&] {
            for (int i = 0; i < total; ++i)
                buffer.push(i, -i);
        });
        std::vector<LiveSample> out;
        while (buffer.pushedCount() < std::uint64_t(total) ||
               out.size() + buffer.droppedForConsumer() < std::uint64_t(total))
            buffer.drainInto(out);
        producer.join();
        QCOMPARE(out.size() + buffer.droppedForConsumer(), std::size_t(total));
        for (std::size_t i = 0; i < out.size(); ++i) {
            QCOMPARE(out[i].value, -out[i].timeS); // the pair came from one push
            if (i > 0)
                QVERIFY(out[i].timeS > out[i - 1].timeS);
        }
    }
};

QTEST_APPLESS_MAIN(TestLiveSignalBuffer)
#include "tst_livesignalbuffer.moc"
