// sare fit: the Fitting screen's procedure from the command line (docs/fitting.md), on the lockstep
// simulated suit: a new worker fitted and stored with its fitting and the parameter set suggested
// from it, a second fitting for the same worker, and every refusal exiting 1 with nothing stored.

#include "SareCli.h"

#include "core/storage/StudioDatabase.h"

#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QSqlQuery>
#include <QTcpServer>
#include <QTemporaryDir>
#include <QTest>

using sare::test::CliRun;
using sare::test::runSare;

namespace {

struct StoredCounts {
    int workers = 0;
    int fittings = 0;
    int parameterSets = 0;
};

StoredCounts countsIn(const QString &dbPath)
{
    QString error;
    const auto db = sare::storage::StudioDatabase::open(dbPath, &error);
    if (!db)
        qFatal("cannot open %s: %s", qPrintable(dbPath), qPrintable(error));
    StoredCounts c;
    for (const sare::storage::WorkerRecord &w : db->workers()) {
        ++c.workers;
        c.fittings += int(db->fittings(w.id).size());
    }
    c.parameterSets = int(db->parameterSets(std::nullopt).size());
    return c;
}

// A local port nobody serves now: the fit's own device will serve an empty virtualcan bus on it.
QString unusedVirtualCan()
{
    QTcpServer probe;
    if (!probe.listen(QHostAddress::LocalHost))
        qFatal("no free local port");
    return QStringLiteral("virtualcan:tcp://127.0.0.1:%1/can0").arg(probe.serverPort());
}

QStringList simulatedFit(const QString &dbPath, const QStringList &extra = {})
{
    return QStringList{QStringLiteral("fit"),   QStringLiteral("--simulate"), QStringLiteral("--worker"),
                       QStringLiteral("W-100"), QStringLiteral("--db"),       dbPath,
                       QStringLiteral("--json")} +
           extra;
}

const QStringList kNewWorker{QStringLiteral("--height"), QStringLiteral("1.78"), QStringLiteral("--mass"),
                             QStringLiteral("80")};

} // namespace

class TestFitCli : public QObject {
    Q_OBJECT
private Q_SLOTS:
    void fitsANewWorkerAndStoresTheSuggestedSet()
    {
        QTemporaryDir dir;
        const QString dbPath = dir.filePath(QStringLiteral("studio.sqlite"));
        const CliRun run = runSare(simulatedFit(dbPath, kNewWorker + QStringList{"--operator", "op-7"}));
        QVERIFY2(run.exitCode == 0, run.err.constData());
        const QJsonObject report = QJsonDocument::fromJson(run.out).object();
        QVERIFY2(!report.isEmpty(), run.out.constData());
        QVERIFY(report[QStringLiteral("calibration")][QStringLiteral("r_squared")].toDouble() >= 0.98);
        QCOMPARE(report[QStringLiteral("full_stoops")].toInt(), 3);
        const double baseline = report[QStringLiteral("baseline")][QStringLiteral("mean_kpa")].toDouble();
        QVERIFY2(baseline > 250.0 && baseline < 350.0, qPrintable(QString::number(baseline)));
        QVERIFY(report[QStringLiteral("worker")][QStringLiteral("created")].toBool());

        QString error;
        const auto db = sare::storage::StudioDatabase::open(dbPath, &error);
        QVERIFY2(db, qPrintable(error));
        const QList<sare::storage::WorkerRecord> workers = db->workers();
        QCOMPARE(workers.size(), 1);
        const sare::storage::WorkerRecord &w = workers.first();
        QCOMPARE(w.code, QStringLiteral("W-100"));
        QCOMPARE(w.heightM, 1.78);
        QCOMPARE(w.massKg, 80.0);
        const QList<sare::storage::FittingRecord> fittings = db->fittings(w.id);
        QCOMPARE(fittings.size(), 1);
        const sare::storage::FittingRecord &f = fittings.first();
        QCOMPARE(double(f.id), report[QStringLiteral("fitting_id")].toDouble());
        QCOMPARE(f.operatorName, QStringLiteral("op-7"));
        QCOMPARE(f.rSquared, report[QStringLiteral("calibration")][QStringLiteral("r_squared")].toDouble());
        QCOMPARE(f.baselineMeanKpa, baseline);

        const QList<sare::storage::ParameterSetRecord> sets = db->parameterSets(w.id);
        QCOMPARE(sets.size(), 1);
        const sare::storage::ParameterSetRecord &set = sets.first();
        QCOMPARE(double(set.id), report[QStringLiteral("parameter_set")][QStringLiteral("id")].toDouble());
        QVERIFY2(set.name.startsWith(QLatin1String("fitted ")), qPrintable(set.name));
        QCOMPARE(set.savedBy, QStringLiteral("op-7"));
        const QJsonObject values =
            QJsonDocument::fromJson(set.json).object()[QStringLiteral("values")].toObject();
        const QJsonArray thresholds = report[QStringLiteral("thresholds")].toArray();
        QVERIFY(thresholds.size() >= 3);
        for (const QJsonValue &v : thresholds) {
            const QJsonObject t = v.toObject();
            const QString key = t[QStringLiteral("key")].toString();
            QVERIFY2(values.contains(key), qPrintable(key));
            QCOMPARE(values[key].toDouble(), t[QStringLiteral("suggested")].toDouble());
            QCOMPARE(f.suggestedParameters.value(key), t[QStringLiteral("suggested")].toDouble());
            QVERIFY2(!t[QStringLiteral("unit")].toString().isEmpty(), qPrintable(key));
            QVERIFY(t.contains(QStringLiteral("current")));
        }
    }

    // The headless day: the worker fitted by `sare fit` runs a trial with `sare trial run --worker`,
    // which starts the controller on the fitted set, audits what it changed and records the set.
    void theFittedWorkersSetReachesTheTrial()
    {
        QTemporaryDir dir;
        const QString dbPath = dir.filePath(QStringLiteral("studio.sqlite"));
        const CliRun fit = runSare(simulatedFit(dbPath, kNewWorker + QStringList{"--operator", "op-7"}));
        QVERIFY2(fit.exitCode == 0, fit.err.constData());
        const QJsonObject fitted = QJsonDocument::fromJson(fit.out).object();
        const qint64 setId = qint64(fitted[QStringLiteral("parameter_set")][QStringLiteral("id")].toDouble());
        QVERIFY(setId > 0);
        const CliRun trial = runSare({"trial", "run", "--simulate", "--subjects", "1", "--skip-relaxation",
                                      "--worker", "W-100", "--operator", "op-7", "--db", dbPath, "--out",
                                      dir.filePath(QStringLiteral("trial")), "--json"});
        QVERIFY2(trial.exitCode == 0, trial.err.constData());

        QString error;
        const auto db = sare::storage::StudioDatabase::open(dbPath, &error);
        QVERIFY2(db, qPrintable(error));
        QSqlQuery q(db->connection());
        QVERIFY(q.exec(
            QStringLiteral("SELECT t.subject, w.code, t.parameter_set_id, t.audit_seq, t.operator_name,"
                           " t.state FROM trials t JOIN workers w ON w.id = t.worker_id")));
        QVERIFY(q.next());
        QCOMPARE(q.value(0).toString(), QStringLiteral("W-100"));
        QCOMPARE(q.value(1).toString(), QStringLiteral("W-100"));
        QCOMPARE(q.value(2).toLongLong(), setId);
        QCOMPARE(q.value(4).toString(), QStringLiteral("op-7"));
        QCOMPARE(q.value(5).toString(), QStringLiteral("complete"));
        QVERIFY(!q.next());
        // Each value the fitted set changed from the controller's defaults is in the audit trail,
        // up to the seq the trial names.
        const auto audit = db->auditTrail();
        QCOMPARE(q.exec(QStringLiteral("SELECT audit_seq FROM trials")) && q.next(), true);
        QVERIFY(!audit.isEmpty());
        QCOMPARE(q.value(0).toLongLong(), audit.last().seq);
        for (const auto &a : audit)
            QVERIFY2(a.context.contains(QStringLiteral("parameter set %1").arg(setId)),
                     qPrintable(a.context));
    }

    void aSecondRunAddsASecondFittingForTheSameWorker()
    {
        QTemporaryDir dir;
        const QString dbPath = dir.filePath(QStringLiteral("studio.sqlite"));
        const CliRun first = runSare(simulatedFit(dbPath, kNewWorker));
        QVERIFY2(first.exitCode == 0, first.err.constData());
        const CliRun second = runSare(simulatedFit(dbPath)); // stored: no height or mass needed
        QVERIFY2(second.exitCode == 0, second.err.constData());
        const QJsonObject report = QJsonDocument::fromJson(second.out).object();
        QVERIFY(!report[QStringLiteral("worker")][QStringLiteral("created")].toBool());
        const StoredCounts c = countsIn(dbPath);
        QCOMPARE(c.workers, 1);
        QCOMPARE(c.fittings, 2);
        QCOMPARE(c.parameterSets, 2);
    }

    void refusesAnUnknownWorkerWithoutHeightAndMass()
    {
        QTemporaryDir dir;
        const QString dbPath = dir.filePath(QStringLiteral("studio.sqlite"));
        const CliRun run =
            runSare(simulatedFit(dbPath, {QStringLiteral("--height"), QStringLiteral("1.78")}));
        QCOMPARE(run.exitCode, 1);
        QVERIFY2(run.err.contains("--mass"), run.err.constData());
        QVERIFY2(run.err.contains("Nothing was stored"), run.err.constData());
        QCOMPARE(countsIn(dbPath).workers, 0);
    }

    void refusesAHeightOfZero()
    {
        QTemporaryDir dir;
        const QString dbPath = dir.filePath(QStringLiteral("studio.sqlite"));
        const CliRun run = runSare(simulatedFit(dbPath, {"--height", "0", "--mass", "80"}));
        QCOMPARE(run.exitCode, 1);
        QVERIFY2(run.err.contains("Height 0.00 m"), run.err.constData());
        const StoredCounts c = countsIn(dbPath);
        QCOMPARE(c.workers, 0);
        QCOMPARE(c.parameterSets, 0);
    }

    void refusesAStoredWorkerGivenAnotherHeight()
    {
        QTemporaryDir dir;
        const QString dbPath = dir.filePath(QStringLiteral("studio.sqlite"));
        QCOMPARE(runSare(simulatedFit(dbPath, kNewWorker)).exitCode, 0);
        const CliRun run = runSare(simulatedFit(dbPath, {"--height", "1.60"}));
        QCOMPARE(run.exitCode, 1);
        QVERIFY2(run.err.contains("--height"), run.err.constData());
        QCOMPARE(countsIn(dbPath).fittings, 1);
    }

    void refusesAFileThatIsNotADatabase()
    {
        QTemporaryDir dir;
        const QString path = dir.filePath(QStringLiteral("notes.sqlite"));
        const QByteArray text("these are notes, not a database\n");
        {
            QFile f(path);
            QVERIFY(f.open(QIODevice::WriteOnly));
            f.write(text);
        }
        const CliRun run = runSare(simulatedFit(path, kNewWorker));
        QCOMPARE(run.exitCode, 1);
        QVERIFY2(run.err.contains("not an SQLite database"), run.err.constData());
        QFile f(path);
        QVERIFY(f.open(QIODevice::ReadOnly));
        QCOMPARE(f.readAll(), text);
    }

    void refusesWhenNoSuitAnswers_data()
    {
        QTest::addColumn<QString>("connection");
        QTest::newRow("virtualcan, an empty bus") << unusedVirtualCan();
        QTest::newRow("socketcan, no such interface") << QStringLiteral("socketcan:sarefit9");
    }

    void refusesWhenNoSuitAnswers()
    {
        QFETCH(QString, connection);
        QTemporaryDir dir;
        const QString dbPath = dir.filePath(QStringLiteral("studio.sqlite"));
        const CliRun run = runSare(QStringList{"fit", "--connect", connection, "--donned", "--worker",
                                               "W-100", "--db", dbPath, "--connect-timeout", "0.5"} +
                                   kNewWorker);
        QCOMPARE(run.exitCode, 1);
        QVERIFY2(run.err.contains("Nothing was stored"), run.err.constData());
        QVERIFY2(run.out.isEmpty(), run.out.constData());
        const StoredCounts c = countsIn(dbPath);
        QCOMPARE(c.workers, 0);
        QCOMPARE(c.fittings, 0);
        QCOMPARE(c.parameterSets, 0);
    }

    void refusesARealSuitUntilTheDonningListIsChecked()
    {
        QTemporaryDir dir;
        const QString dbPath = dir.filePath(QStringLiteral("studio.sqlite"));
        const CliRun run =
            runSare(QStringList{"fit", "--connect", unusedVirtualCan(), "--worker", "W-100", "--db", dbPath} +
                    kNewWorker);
        QCOMPARE(run.exitCode, 1);
        QVERIFY2(run.err.contains("SKS sensor lies flat"), run.err.constData());
        QVERIFY2(run.err.contains("--donned"), run.err.constData());
        QCOMPARE(countsIn(dbPath).workers, 0);
    }

    void needsExactlyOneSuit()
    {
        QTemporaryDir dir;
        const QString dbPath = dir.filePath(QStringLiteral("studio.sqlite"));
        QCOMPARE(runSare(simulatedFit(dbPath, {"--connect", "sim"})).exitCode, 2);
        QCOMPARE(runSare({"fit", "--worker", "W-100", "--db", dbPath}).exitCode, 2);
    }
};

QTEST_GUILESS_MAIN(TestFitCli)
#include "tst_fitcli.moc"
