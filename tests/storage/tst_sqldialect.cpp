// The schema is written once in SQLite's words and carried over to PostgreSQL by
// storage::sql::translate (docs/architecture.md, "Studio database on PostgreSQL"): what each
// rule does, and what it must leave alone.
#include "core/storage/SqlDialect.h"
#include "core/storage/StudioSchema.h"

#include <QTest>

using namespace sare::storage::sql;

class TestSqlDialect : public QObject {
    Q_OBJECT

private slots:
    void sqliteIsUnchanged()
    {
        const QString s = QStringLiteral("CREATE TABLE t (id INTEGER PRIMARY KEY AUTOINCREMENT, x REAL)");
        QCOMPARE(translate(s, Dialect::Sqlite), QStringList{s});
    }

    void typesBecomePostgresTypes()
    {
        const QStringList out = translate(
            QStringLiteral("CREATE TABLE t (id INTEGER PRIMARY KEY AUTOINCREMENT, n INTEGER NOT NULL, "
                           "x REAL CHECK (x IS NULL OR x > 0), realm TEXT, integers TEXT)"),
            Dialect::Postgres);
        QCOMPARE(out.size(), 1);
        QCOMPARE(out.first(), QStringLiteral("CREATE TABLE t (id BIGSERIAL PRIMARY KEY, n BIGINT NOT NULL, "
                                             "x DOUBLE PRECISION CHECK (x IS NULL OR x > 0), realm TEXT, "
                                             "integers TEXT)"));
    }

    void isNotBecomesIsDistinctFromButIsNotNullStays()
    {
        const QString out = translate(QStringLiteral("SELECT a IS NOT b, c IS NOT NULL, d IS NOT (SELECT 1)"),
                                      Dialect::Postgres)
                                .first();
        QCOMPARE(out,
                 QStringLiteral("SELECT a IS DISTINCT FROM b, c IS NOT NULL, d IS DISTINCT FROM (SELECT 1)"));
    }

    void raiseTriggerBecomesFunctionAndTrigger()
    {
        const QStringList out = translate(
            QStringLiteral(
                "CREATE TRIGGER keep BEFORE UPDATE ON t WHEN NEW.seq IS NOT (SELECT max(seq) + 1 FROM t)"
                " BEGIN SELECT RAISE(ABORT, 'a row''s seq is fixed'); END"),
            Dialect::Postgres);
        QCOMPARE(out.size(), 2);
        QCOMPARE(out[0], QStringLiteral(
                             "CREATE FUNCTION keep_fn() RETURNS trigger LANGUAGE plpgsql AS $body$ BEGIN IF "
                             "NEW.seq IS DISTINCT FROM (SELECT max(seq) + 1 FROM t) THEN RAISE EXCEPTION "
                             "'a row''s seq is fixed'; END IF; RETURN NEW; END $body$"));
        QCOMPARE(
            out[1],
            QStringLiteral("CREATE TRIGGER keep BEFORE UPDATE ON t FOR EACH ROW EXECUTE FUNCTION keep_fn()"));
        const PostgresTrigger t = postgresTriggerOf(
            QStringLiteral("CREATE TRIGGER gone BEFORE DELETE ON t BEGIN SELECT RAISE(ABORT, 'kept'); END"));
        QCOMPARE(t.function, QStringLiteral("gone_fn"));
        QCOMPARE(t.body, QStringLiteral(" BEGIN RAISE EXCEPTION 'kept'; END "));
        QVERIFY(postgresTriggerOf(QStringLiteral("CREATE TABLE t (x TEXT)")).function.isEmpty());
    }

    // Every statement of every migration is one the translator either carries over or leaves
    // as plain SQL: a trigger it failed to recognise would reach PostgreSQL in SQLite's syntax.
    void everyMigrationTriggerIsRecognised()
    {
        int triggers = 0;
        for (const auto &m : sare::storage::studioMigrations())
            for (const QString &s : m.statements)
                if (s.startsWith(QLatin1String("CREATE TRIGGER"))) {
                    ++triggers;
                    QVERIFY2(translate(s, Dialect::Postgres).size() == 2, qPrintable(s));
                }
        QVERIFY(triggers >= 5);
    }
};

QTEST_GUILESS_MAIN(TestSqlDialect)
#include "tst_sqldialect.moc"
