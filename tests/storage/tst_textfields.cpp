// The text importers' number fast path (Clinger's: exact mantissa times an
// exact power of ten) must give bit for bit what std::from_chars gives, and
// must step aside (nullptr) for everything it cannot do exactly.

#include "core/storage/TextFields.h"

#include <QTest>
#include <charconv>
#include <cstring>
#include <random>
#include <string>

using namespace sare::storage::text;

namespace {

bool sameBits(double a, double b)
{
    return std::memcmp(&a, &b, sizeof a) == 0;
}

// Compares the fast path with from_chars on one text; returns false on a difference.
bool agrees(const std::string &s, bool *usedFastPath = nullptr)
{
    double fast = 0.0, exact = 0.0;
    const char *end = s.data() + s.size();
    const char *stop = parsePlainDecimal(s.data(), end, fast);
    if (usedFastPath)
        *usedFastPath = stop != nullptr;
    if (!stop)
        return true; // declined: the general parser takes it
    const auto [ptr, ec] = std::from_chars(s.data(), end, exact);
    return ec == std::errc() && ptr == stop && sameBits(fast, exact);
}

} // namespace

class TestTextFields : public QObject {
    Q_OBJECT

private Q_SLOTS:
    void testFastPathEqualsFromCharsOnExportedValues()
    {
        std::mt19937_64 rng(42);
        std::uniform_real_distribution<double> mantissa(-10.0, 10.0);
        std::uniform_int_distribution<int> scale(-12, 12), digits(1, 17);
        int fastPathUsed = 0;
        for (int i = 0; i < 200000; ++i) {
            const double v = mantissa(rng) * std::pow(10.0, scale(rng));
            char buf[64];
            const auto fmt = i % 3 == 0 ? std::chars_format::scientific : std::chars_format::general;
            const auto r = std::to_chars(buf, buf + sizeof buf, v, fmt, digits(rng));
            bool used = false;
            const std::string s(buf, r.ptr);
            QVERIFY2(agrees(s, &used), s.c_str());
            fastPathUsed += used ? 1 : 0;
        }
        QVERIFY(fastPathUsed > 150000); // the common case really is the fast one
    }

    void testEdgeCasesAgreeOrAreDeclined()
    {
        for (const char *s : {"0",
                              "-0",
                              "1.",
                              ".5",
                              "-.5",
                              "00012",
                              "1e22",
                              "1e23",
                              "123456789012345678",
                              "1234567890123456789",
                              "12345678901234567890",
                              "9007199254740992",
                              "9007199254740993",
                              "0.1",
                              "-2.5e-3",
                              "2.5E+3",
                              "1e-22",
                              "1e-23",
                              "4.9e-324",
                              "1.7976931348623157e308",
                              "0.000000000000000000001",
                              "7e",
                              "7e+",
                              "-",
                              ".",
                              "",
                              "+1",
                              "nan",
                              "inf",
                              "1e00005"})
            QVERIFY2(agrees(s), s);
        double v = 0.0;
        QVERIFY(!parsePlainDecimal("", static_cast<const char *>(nullptr), v));
        const std::string bad = "7e";
        QCOMPARE(parsePlainDecimal(bad.data(), bad.data() + bad.size(), v), nullptr);
    }

    void testFieldCursorFastPathStopsAtTheDelimiterOnly()
    {
        FieldCursor f("1.5,-2,x,3", ',');
        double v = 0.0;
        QVERIFY(f.nextPlainNumber(v));
        QCOMPARE(v, 1.5);
        QVERIFY(f.nextPlainNumber(v));
        QCOMPARE(v, -2.0);
        QVERIFY(!f.nextPlainNumber(v)); // "x": nothing consumed
        std::string_view field;
        QVERIFY(f.next(field));
        QCOMPARE(field, std::string_view("x"));
        QVERIFY(f.nextPlainNumber(v));
        QCOMPARE(v, 3.0);
        QVERIFY(f.atEnd());
        FieldCursor spaced(" 1.5,2", ',');
        QVERIFY(!spaced.nextPlainNumber(v)); // leading space: the general parser's job
        FieldCursor glued("1.5x,2", ',');
        QVERIFY(!glued.nextPlainNumber(v));
    }
};

QTEST_GUILESS_MAIN(TestTextFields)
#include "tst_textfields.moc"
