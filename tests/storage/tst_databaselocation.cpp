// Where a studio database is (core/storage/DatabaseLocation.h): a file, or a postgresql:// URL
// that never carries a password, because a command line is visible to every user of the
// machine and ends up in logs.
#include "core/storage/DatabaseLocation.h"

#include <QTest>

using namespace sare::storage;

class TestDatabaseLocation : public QObject {
    Q_OBJECT

private slots:
    void fileStaysAFile()
    {
        QString error;
        const auto loc = parseDatabaseLocation(QStringLiteral("/tmp/x/studio.sqlite"), &error);
        QVERIFY(loc);
        QVERIFY(!loc->isPostgres());
        QCOMPARE(loc->display(), QStringLiteral("/tmp/x/studio.sqlite"));
        QVERIFY(!parseDatabaseLocation(QStringLiteral("  "), &error));
    }

    void hostPortUserDatabase()
    {
        QString error;
        const auto loc =
            parseDatabaseLocation(QStringLiteral("postgresql://lab@db.example.org:6543/sare_study"), &error);
        QVERIFY2(loc, qPrintable(error));
        QVERIFY(loc->isPostgres());
        QCOMPARE(loc->host, QStringLiteral("db.example.org"));
        QCOMPARE(loc->port, 6543);
        QCOMPARE(loc->user, QStringLiteral("lab"));
        QCOMPARE(loc->database, QStringLiteral("sare_study"));
        QCOMPARE(loc->options, QStringLiteral("connect_timeout=10"));
        QCOMPARE(loc->display(), QStringLiteral("postgresql://lab@db.example.org:6543/sare_study"));
        QVERIFY(isDatabaseUrl(QStringLiteral("postgres://h/d")));
    }

    void socketDirectoryAsQueryParameter()
    {
        QString error;
        const auto loc = parseDatabaseLocation(
            QStringLiteral("postgresql://sare_test@/study?host=/tmp/sare-pg-1/s&port=5432&sslmode=disable"),
            &error);
        QVERIFY2(loc, qPrintable(error));
        QCOMPARE(loc->host, QStringLiteral("/tmp/sare-pg-1/s"));
        QCOMPARE(loc->port, 5432);
        QCOMPARE(loc->options, QStringLiteral("sslmode=disable;connect_timeout=10"));
        QCOMPARE(loc->display(),
                 QStringLiteral("postgresql://sare_test@/study?host=/tmp/sare-pg-1/s&port=5432"));
    }

    void passwordIsRefusedAndNeverRepeated_data()
    {
        QTest::addColumn<QString>("url");
        QTest::newRow("in the user info") << QStringLiteral("postgresql://lab:s3cretPW@db/sare");
        QTest::newRow("as a parameter") << QStringLiteral("postgresql://lab@db/sare?password=s3cretPW");
    }
    void passwordIsRefusedAndNeverRepeated()
    {
        QFETCH(QString, url);
        QString error;
        QVERIFY(!parseDatabaseLocation(url, &error));
        QVERIFY2(error.contains(QLatin1String("pgpass")) && error.contains(QLatin1String("PGPASSWORD")),
                 qPrintable(error));
        QVERIFY2(!error.contains(QLatin1String("s3cretPW")), qPrintable(error));
        QVERIFY(!databaseDisplayName(url).contains(QLatin1String("s3cretPW")));
    }

    void badUrls_data()
    {
        QTest::addColumn<QString>("url");
        QTest::addColumn<QString>("words");
        QTest::newRow("no database") << QStringLiteral("postgresql://db.example.org/")
                                     << QStringLiteral("names no database");
        QTest::newRow("unknown parameter")
            << QStringLiteral("postgresql://h/d?colour=red") << QStringLiteral("unknown parameter 'colour'");
        QTest::newRow("port not a number")
            << QStringLiteral("postgresql://h/d?port=abc") << QStringLiteral("not a port number");
    }
    void badUrls()
    {
        QFETCH(QString, url);
        QFETCH(QString, words);
        QString error;
        QVERIFY(!parseDatabaseLocation(url, &error));
        QVERIFY2(error.contains(words), qPrintable(error));
    }
};

QTEST_GUILESS_MAIN(TestDatabaseLocation)
#include "tst_databaselocation.moc"
