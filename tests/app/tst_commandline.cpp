#include "app/cli/CommandLine.h"

#include <QTest>

using sare::cli::CommandLine;
using sare::cli::UsageError;

class TestCommandLine : public QObject {
    Q_OBJECT
private Q_SLOTS:
    void testReadsValuesFlagsAndPositionals()
    {
        const CommandLine cl({"sks", "--strain", "12.5", "--json", "--out=x.csv"}, {"strain", "out"},
                             {"json"});
        QCOMPARE(cl.positional(), QStringList{"sks"});
        QVERIFY(cl.flag("json"));
        QCOMPARE(cl.number("strain", 0, 20), 12.5);
        QCOMPARE(cl.text("out"), QString("x.csv"));
    }
    void testRejectsUnknownOption()
    {
        QVERIFY_THROWS_EXCEPTION(UsageError, CommandLine({"--bogus"}, {"strain"}, {"json"}));
    }
    void testRejectsMissingValue()
    {
        QVERIFY_THROWS_EXCEPTION(UsageError, CommandLine({"--strain"}, {"strain"}, {}));
    }
    void testRejectsTextInNumber()
    {
        const CommandLine cl({"--strain", "abc"}, {"strain"}, {});
        try {
            cl.number("strain", 0, 20);
            QFAIL("expected UsageError");
        } catch (const UsageError &e) {
            QVERIFY(e.message().contains("--strain"));
            QVERIFY(e.message().contains("abc"));
        }
    }
    void testRejectsOutOfRangeAndNonFinite()
    {
        QVERIFY_THROWS_EXCEPTION(UsageError,
                                 CommandLine({"--strain", "25"}, {"strain"}, {}).number("strain", 0, 20));
        QVERIFY_THROWS_EXCEPTION(UsageError,
                                 CommandLine({"--strain", "nan"}, {"strain"}, {}).number("strain", 0, 20));
        QVERIFY_THROWS_EXCEPTION(UsageError,
                                 CommandLine({"--strain", "inf"}, {"strain"}, {}).number("strain", 0, 1e9));
    }
    void testRequiredOptionMissing()
    {
        QVERIFY_THROWS_EXCEPTION(UsageError, CommandLine({}, {"strain"}, {}).number("strain", 0, 20));
    }
    void testIntegerRejectsFraction()
    {
        QVERIFY_THROWS_EXCEPTION(UsageError, CommandLine({"--n", "2.5"}, {"n"}, {}).integer("n", 1, 1, 10));
        QCOMPARE(CommandLine({"--n", "7"}, {"n"}, {}).integer("n", 1, 1, 10), 7);
    }
};

QTEST_APPLESS_MAIN(TestCommandLine)
#include "tst_commandline.moc"
