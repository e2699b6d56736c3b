// A study server that asks for a password (docs/architecture.md, "Studio database on PostgreSQL"):
// the URL never holds it; libpq takes it from PGPASSWORD or a pgpass file (PGPASSFILE, by default
// ~/.pgpass), and without one the open fails in words that never hold a password.
#include "core/storage/StudioDatabase.h"
#include "tests/storage/PostgresTestServer.h"

#include <QFile>
#include <QTemporaryDir>
#include <QTest>

using namespace sare::storage;
using sare::storage::test::PostgresTestServer;

namespace {
const char *const kPassword = "Pw-4711-secret";
}

class TestPostgresCredentials : public QObject {
    Q_OBJECT

    PostgresTestServer m_server;
    QTemporaryDir m_dir;
    QString m_url;

private slots:
    void initTestCase()
    {
        if (!PostgresTestServer::isInstalled())
            QSKIP("postgresql-15 is not installed (scripts/setup-debian.sh installs it)");
        QString error;
        QVERIFY2(m_server.start(&error), qPrintable(error));
        QVERIFY2(!m_server.url(QStringLiteral("creds"), &error).isEmpty(), qPrintable(error));
        QVERIFY2(m_server.execAsSuperuser(
                     QStringLiteral("postgres"),
                     QStringLiteral("CREATE ROLE lab LOGIN PASSWORD '%1'").arg(kPassword), &error),
                 qPrintable(error));
        QVERIFY2(m_server.execAsSuperuser(QStringLiteral("postgres"),
                                          QStringLiteral("ALTER DATABASE creds OWNER TO lab"), &error),
                 qPrintable(error));
        // The role lab must give its password; the cluster's superuser keeps trust.
        QFile hba(m_server.dataDir() + QStringLiteral("/pg_hba.conf"));
        QVERIFY(hba.open(QIODevice::ReadOnly));
        const QByteArray rest = hba.readAll();
        hba.close();
        QVERIFY(hba.open(QIODevice::WriteOnly | QIODevice::Truncate));
        hba.write("local all lab scram-sha-256\n" + rest);
        hba.close();
        QVERIFY2(m_server.execAsSuperuser(QStringLiteral("postgres"),
                                          QStringLiteral("SELECT pg_reload_conf()"), &error),
                 qPrintable(error));
        m_url = QStringLiteral("postgresql://lab@/creds?host=%1&port=%2")
                    .arg(m_server.socketDir())
                    .arg(m_server.port());
        qunsetenv("PGPASSWORD");
        qputenv("PGPASSFILE", m_dir.filePath(QStringLiteral("none")).toLocal8Bit());
    }

    void withoutAPasswordTheOpenFailsInWords()
    {
        QString error;
        QVERIFY(!StudioDatabase::open(m_url, &error));
        QVERIFY2(error.contains(QLatin1String("password")), qPrintable(error));
        QVERIFY(!error.contains(QLatin1String(kPassword)));
    }

    void passwordFromTheEnvironment()
    {
        qputenv("PGPASSWORD", kPassword);
        QString error;
        const auto db = StudioDatabase::open(m_url, &error);
        qunsetenv("PGPASSWORD");
        QVERIFY2(db, qPrintable(error));
        QCOMPARE(db->schemaVersion(), StudioDatabase::latestSchemaVersion());
        QVERIFY(!db->path().contains(QLatin1String(kPassword)));
    }

    void passwordFromAPgpassFile()
    {
        const QString path = m_dir.filePath(QStringLiteral("pgpass"));
        QFile f(path);
        QVERIFY(f.open(QIODevice::WriteOnly));
        f.write(QByteArray("*:*:creds:lab:") + kPassword + "\n");
        f.close();
        QVERIFY(f.setPermissions(QFileDevice::ReadOwner |
                                 QFileDevice::WriteOwner)); // libpq ignores a readable one
        qputenv("PGPASSFILE", path.toLocal8Bit());
        QString error;
        const auto db = StudioDatabase::openReadOnly(m_url, &error);
        qputenv("PGPASSFILE", m_dir.filePath(QStringLiteral("none")).toLocal8Bit());
        QVERIFY2(db, qPrintable(error));
    }
};

QTEST_GUILESS_MAIN(TestPostgresCredentials)
#include "tst_postgrescredentials.moc"
