// The control thread's rings: bounded, never blocking, losses counted (docs/architecture.md, "Rings").
#include "devices/runtime/SpscQueue.h"

#include <QtTest>
#include <thread>

using sare::runtime::SpscQueue;

class TestSpscQueue : public QObject {
    Q_OBJECT
private Q_SLOTS:
    void testKeepsOrderAndRoundsCapacityUp()
    {
        SpscQueue<int> q(5);
        QCOMPARE(q.capacity(), std::size_t(8));
        for (int i = 0; i < 8; ++i)
            QVERIFY(q.tryPush(i));
        std::vector<int> out;
        QCOMPARE(q.consume([&](int v) { out.push_back(v); }), std::size_t(8));
        QCOMPARE(out, (std::vector<int>{0, 1, 2, 3, 4, 5, 6, 7}));
        QCOMPARE(q.size(), std::size_t(0));
    }

    void testFullQueueRefusesTheNewestAndCountsIt()
    {
        SpscQueue<int> q(4);
        for (int i = 0; i < 4; ++i)
            QVERIFY(q.tryPush(i));
        QVERIFY(!q.tryPush(99));
        QVERIFY(!q.tryPush(100));
        QCOMPARE(q.dropped(), std::uint64_t(2));
        std::vector<int> out;
        q.consume([&](int v) { out.push_back(v); });
        QCOMPARE(out, (std::vector<int>{0, 1, 2, 3})); // what was there is intact
        QVERIFY(q.tryPush(5));
    }

    void testConsumeRespectsItsLimit()
    {
        SpscQueue<int> q(16);
        for (int i = 0; i < 10; ++i)
            q.tryPush(i);
        int sum = 0;
        QCOMPARE(q.consume([&](int v) { sum += v; }, 3), std::size_t(3));
        QCOMPARE(sum, 0 + 1 + 2);
        QCOMPARE(q.size(), std::size_t(7));
    }

    void testTwoThreadsLoseNothingWhileTheConsumerKeepsUp()
    {
        // The threaded case ThreadSanitizer checks: every item arrives once, in order.
        struct Item {
            std::uint64_t seq;
            double payload[3];
        };
        SpscQueue<Item> q(1024);
        constexpr std::uint64_t kItems = 400'000;
        std::thread producer([&] {
            for (std::uint64_t i = 0; i < kItems;) {
                if (q.tryPush(Item{i, {double(i), 0, 0}}))
                    ++i;
                else
                    std::this_thread::yield();
            }
        });
        std::uint64_t expected = 0;
        bool ordered = true;
        while (expected < kItems) {
            q.consume([&](const Item &it) {
                ordered = ordered && it.seq == expected && it.payload[0] == double(expected);
                ++expected;
            });
        }
        producer.join();
        QVERIFY(ordered);
        QCOMPARE(q.pushed(), kItems);
    }
};

QTEST_GUILESS_MAIN(TestSpscQueue)
#include "tst_spscqueue.moc"
