// File ▸ Push to study database… (issue 22; docs/architecture.md "Pushing from the GUI"), offscreen: the
// dialog pushes a site database the real `sare trial run --simulate --db` wrote into an SQLite
// study file made with createStudy, on a thread of its own (Push returns at once, the bar is
// busy until the total is known, then counts to it), and shows the summary; pushing again shows
// every session unchanged. Refused before anything runs: a URL with a password (in
// parseDatabaseLocation's words, never remembered), a study file that does not exist (not made).
// Cancel stops a three-session push between two sessions and a later push sends the rest. A
// tampered audit chain is refused with its first bad entry, prominently. Screenshots at
// 1024x640 in the test's directory (screenshots/study-push-*.png).

#include "core/storage/StudioDatabase.h"
#include "core/study/StudyCatalog.h"
#include "tests/app/SareCli.h"
#include "tests/storage/AuditTamperRig.h"
#include "ui/StudyPushDialog.h"
#include "ui/StudyPushJob.h"
#include "ui/WindowCapture.h"

#include <QDir>
#include <QFile>
#include <QLabel>
#include <QLineEdit>
#include <QPlainTextEdit>
#include <QProgressBar>
#include <QPushButton>
#include <QSemaphore>
#include <QSettings>
#include <QSignalSpy>
#include <QSqlDatabase>
#include <QSqlQuery>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <QtTest>

using namespace sare;

namespace {

const QString kStudy = QStringLiteral("Lumbar pilot");

template <typename T> T *child(QWidget &parent, const char *name)
{
    return parent.findChild<T *>(QString::fromLatin1(name));
}

QString text(QWidget &parent, const char *name)
{
    const auto *label = child<QLabel>(parent, name);
    return label ? label->text() : QStringLiteral("<no %1>").arg(QString::fromLatin1(name));
}

void shoot(QWidget &dialog, const QString &name)
{
    dialog.resize(1024, 640);
    QCoreApplication::processEvents();
    const QString dir = QCoreApplication::applicationDirPath() + QStringLiteral("/screenshots");
    QDir().mkpath(dir);
    const QString error =
        ui::captureWidgetToPng(&dialog, dir + QStringLiteral("/study-push-%1-1024x640.png").arg(name));
    QVERIFY2(error.isEmpty(), qPrintable(error));
}

} // namespace

class TestStudyPushDialog : public QObject {
    Q_OBJECT
    QTemporaryDir m_dir;
    QString m_site;      // one session
    QString m_threeSite; // three sessions

    QString path(const QString &name) const { return m_dir.filePath(name); }

    bool runTrial(const QString &db, const QString &out)
    {
        const auto r = test::runSare({"trial", "run", "--simulate", "--subjects", "1", "--skip-relaxation",
                                      "--db", db, "--out", path(out)},
                                     300000);
        if (r.exitCode != 0)
            qWarning("sare trial run: %s", r.err.constData());
        return r.exitCode == 0;
    }

    // An SQLite study database holding one study, its recordings kept in its own folder.
    QString makeStudy(const QString &name)
    {
        const QString file = path(name + QStringLiteral(".sqlite"));
        const QString store = path(name + QStringLiteral("-files"));
        QDir().mkpath(store);
        QString error;
        auto db = storage::StudioDatabase::open(file, &error);
        if (!db) {
            qWarning("%s", qPrintable(error));
            return {};
        }
        QSqlDatabase c = db->connection();
        if (!study::createStudy(c, kStudy, store, QStringLiteral("test"), &error)) {
            qWarning("%s", qPrintable(error));
            return {};
        }
        return file;
    }

    int studySessionCount(const QString &studyFile)
    {
        QString error;
        auto db = storage::StudioDatabase::openReadOnly(studyFile, &error);
        if (!db)
            return -1;
        QSqlDatabase c = db->connection();
        const auto s = study::resolveStudy(c, kStudy, &error);
        const auto sessions = s ? study::studySessions(c, s->id, {}, &error) : std::nullopt;
        return sessions ? int(sessions->size()) : -1;
    }

    static void fill(ui::StudyPushDialog &d, const QString &study, const QString &site)
    {
        child<QLineEdit>(d, "studyDatabaseEdit")->setText(study);
        child<QLineEdit>(d, "siteNameEdit")->setText(site);
        child<QLineEdit>(d, "studyNameEdit")->clear(); // the file's only study
    }

    // Clicks Push and waits for the result; nullopt if it never came.
    static std::optional<study::StudyPushResult> pushAndWait(ui::StudyPushDialog &d)
    {
        QSignalSpy done(&d, &ui::StudyPushDialog::pushFinished);
        QTest::mouseClick(child<QPushButton>(d, "pushButton"), Qt::LeftButton);
        if (!d.isPushing())
            return std::nullopt;
        if (!done.wait(120000))
            return std::nullopt;
        return done.at(0).at(0).value<study::StudyPushResult>();
    }

private Q_SLOTS:
    void initTestCase()
    {
        QVERIFY(m_dir.isValid());
        QStandardPaths::setTestModeEnabled(true);
        QCoreApplication::setOrganizationName(QStringLiteral("SARE Studio Test"));
        QCoreApplication::setApplicationName(QStringLiteral("studypush"));
        QSettings::setDefaultFormat(QSettings::IniFormat);
        QSettings::setPath(QSettings::IniFormat, QSettings::UserScope, path(QStringLiteral("settings")));
        // The sites' audit keys, for `sare` and for the push here alike.
        QVERIFY(QDir().mkpath(path(QStringLiteral("keys"))));
        QFile(path(QStringLiteral("keys")))
            .setPermissions(QFileDevice::ReadOwner | QFileDevice::WriteOwner | QFileDevice::ExeOwner);
        qputenv("SARE_AUDIT_KEY_DIR", path(QStringLiteral("keys")).toLocal8Bit());
        m_site = path(QStringLiteral("site.sqlite"));
        QVERIFY(runTrial(m_site, QStringLiteral("run")));
        m_threeSite = path(QStringLiteral("three.sqlite"));
        for (const char *out : {"three-1", "three-2", "three-3"})
            QVERIFY(runTrial(m_threeSite, QString::fromLatin1(out)));
    }

    void testPushesTheSiteAndShowsTheSummary()
    {
        const QString studyFile = makeStudy(QStringLiteral("study-a"));
        QVERIFY(!studyFile.isEmpty());
        ui::StudyPushDialog d(m_site, QStringLiteral("Dr Test"));
        d.show();
        QVERIFY(QTest::qWaitForWindowExposed(&d));
        fill(d, studyFile, QStringLiteral("Leeds"));
        auto *bar = child<QProgressBar>(d, "pushProgress");
        QSignalSpy progress(&d.job(), &ui::StudyPushJob::progressed);
        QSignalSpy done(&d, &ui::StudyPushDialog::pushFinished);
        QTest::mouseClick(child<QPushButton>(d, "pushButton"), Qt::LeftButton);
        // Push returned before the push ended: it runs off the GUI thread, the bar busy meanwhile.
        QVERIFY(d.isPushing());
        QCOMPARE(done.count(), 0);
        QCOMPARE(bar->maximum(), 0);
        QVERIFY(child<QPushButton>(d, "cancelButton")->isEnabled());
        QVERIFY(!child<QPushButton>(d, "closeButton")->isEnabled());
        QVERIFY(done.wait(120000));
        const auto result = done.at(0).at(0).value<study::StudyPushResult>();
        QVERIFY2(result.ok, qPrintable(result.error));
        QCOMPARE(result.sessionsPushed, 1);
        QVERIFY(progress.count() > 0);
        QCOMPARE(bar->maximum(), 1);
        QCOMPARE(bar->value(), bar->maximum());
        QVERIFY(bar->isVisibleTo(&d));
        QCOMPARE(bar->text(), QStringLiteral("sessions: 1 of 1"));
        QVERIFY2(result.filesCopied > 0 && result.bytesCopied > 0, qPrintable(text(d, "resultLabel")));
        const QString summary = text(d, "resultLabel");
        QVERIFY2(summary.contains(QStringLiteral("Pushed to study “%1” as site “Leeds”").arg(kStudy)) &&
                     summary.contains(QStringLiteral("1 session pushed, 0 unchanged, 0 skipped")) &&
                     summary.contains(QStringLiteral("%1 files copied").arg(result.filesCopied)),
                 qPrintable(summary));
        QVERIFY(!child<QPlainTextEdit>(d, "pushLog")->toPlainText().isEmpty());
        QCOMPARE(studySessionCount(studyFile), 1);
        QVERIFY(child<QPushButton>(d, "closeButton")->isEnabled());
        shoot(d, QStringLiteral("pushed"));

        // Remembered for the next dialog.
        ui::StudyPushDialog again(m_site, QStringLiteral("Dr Test"));
        QCOMPARE(child<QLineEdit>(again, "studyDatabaseEdit")->text(), studyFile);
        QCOMPARE(child<QLineEdit>(again, "siteNameEdit")->text(), QStringLiteral("Leeds"));
    }

    void testPushingAgainShowsEverySessionUnchanged()
    {
        const QString studyFile = makeStudy(QStringLiteral("study-b"));
        ui::StudyPushDialog d(m_site, QStringLiteral("Dr Test"));
        fill(d, studyFile, QStringLiteral("Leeds"));
        auto first = pushAndWait(d);
        QVERIFY(first && first->ok);
        auto second = pushAndWait(d);
        QVERIFY(second);
        QVERIFY2(second->ok, qPrintable(second->error));
        QCOMPARE(second->sessionsPushed, 0);
        QCOMPARE(second->sessionsUnchanged, 1);
        QCOMPARE(second->filesCopied, 0);
        QVERIFY2(text(d, "resultLabel").contains(QStringLiteral("0 sessions pushed, 1 unchanged")),
                 qPrintable(text(d, "resultLabel")));
        QCOMPARE(studySessionCount(studyFile), 1);
    }

    void testAUrlWithAPasswordIsRefusedBeforeAnythingRuns()
    {
        QSettings().setValue(ui::StudyPushDialog::settingsKeyStudyDatabase(), QStringLiteral("kept.sqlite"));
        ui::StudyPushDialog d(m_site, QStringLiteral("Dr Test"));
        fill(d, QStringLiteral("postgresql://alice:s3cret@db.example.org/study"), QStringLiteral("Leeds"));
        QSignalSpy progress(&d.job(), &ui::StudyPushJob::progressed);
        QVERIFY(!d.push());
        QVERIFY(!d.isPushing());
        QTest::qWait(50);
        QCOMPARE(progress.count(), 0);
        const QString why = text(d, "resultLabel");
        QVERIFY2(why.startsWith(
                     QStringLiteral("Study database: the database URL is not usable: it holds a password")) &&
                     why.contains(QStringLiteral("~/.pgpass")) &&
                     why.contains(QStringLiteral("PGPASSWORD")) && !why.contains(QStringLiteral("s3cret")),
                 qPrintable(why));
        QVERIFY(child<QLabel>(d, "resultLabel")->isVisibleTo(&d));
        QCOMPARE(QSettings().value(ui::StudyPushDialog::settingsKeyStudyDatabase()).toString(),
                 QStringLiteral("kept.sqlite")); // the password never reaches the settings file
        QVERIFY(child<QLineEdit>(d, "studyDatabaseEdit")->toolTip().contains(QStringLiteral("~/.pgpass")));
    }

    void testAMissingStudyFileIsRefusedAndNotMade()
    {
        ui::StudyPushDialog d(m_site, QStringLiteral("Dr Test"));
        const QString missing = path(QStringLiteral("no-such-folder/study.sqlite"));
        fill(d, missing, QStringLiteral("Leeds"));
        QVERIFY(!d.push());
        QVERIFY2(text(d, "resultLabel") ==
                     QStringLiteral("Study database: the file %1 does not exist.").arg(missing),
                 qPrintable(text(d, "resultLabel")));
        QVERIFY(!QFile::exists(missing));
        fill(d, QString(), QStringLiteral("Leeds"));
        QVERIFY(!d.push());
        QVERIFY2(text(d, "resultLabel")
                     .contains(QStringLiteral("give a postgresql:// URL or a study database file")),
                 qPrintable(text(d, "resultLabel")));
        fill(d, m_site, QStringLiteral("Leeds"));
        QVERIFY(!d.push());
        QVERIFY2(text(d, "resultLabel").contains(QStringLiteral("is this site's own database")),
                 qPrintable(text(d, "resultLabel")));
    }

    void testCancelStopsBetweenSessionsAndALaterPushSendsTheRest()
    {
        const QString studyFile = makeStudy(QStringLiteral("study-c"));
        ui::StudyPushDialog d(m_threeSite, QStringLiteral("Dr Test"));
        fill(d, studyFile, QStringLiteral("Sheffield"));
        // The push is held at its first session report until Cancel has been clicked.
        QSemaphore clicked;
        std::atomic_bool held{false};
        d.job().setWorkerProgressHook([&](const study::StudyPushProgress &p) {
            if (p.stage == study::StudyPushProgress::Stage::Sessions && p.total > 0 && !held.exchange(true))
                clicked.tryAcquire(1, 60000);
        });
        auto *bar = child<QProgressBar>(d, "pushProgress");
        QSignalSpy done(&d, &ui::StudyPushDialog::pushFinished);
        QTest::mouseClick(child<QPushButton>(d, "pushButton"), Qt::LeftButton);
        QVERIFY(QTest::qWaitFor([&] { return bar->maximum() == 3; }, 60000));
        QVERIFY(held.load());
        QTest::mouseClick(child<QPushButton>(d, "cancelButton"), Qt::LeftButton);
        QVERIFY(d.job().isCancelRequested());
        QVERIFY(!child<QPushButton>(d, "cancelButton")->isEnabled());
        clicked.release();
        QVERIFY(done.wait(120000));
        const auto cancelled = done.at(0).at(0).value<study::StudyPushResult>();
        const int before = cancelled.sessionsPushed;
        QCOMPARE(before,
                 1); // held at its first session: that one is pushed, the check before the next stops it
        QVERIFY2(
            text(d, "resultLabel")
                .startsWith(QStringLiteral("Cancelled after %1 of 3 sessions; the sessions pushed so far are "
                                           "stored, push again to finish.\n%1 session")
                                .arg(before)),
            qPrintable(text(d, "resultLabel")));
        QVERIFY(!cancelled.ok);
        QCOMPARE(text(d, "stageLabel"), QStringLiteral("Cancelled."));
        QCOMPARE(studySessionCount(studyFile), before);

        d.job().setWorkerProgressHook({});
        const auto rest = pushAndWait(d);
        QVERIFY(rest);
        QVERIFY2(rest->ok, qPrintable(rest->error));
        QCOMPARE(rest->sessionsPushed, 3 - before);
        QCOMPARE(rest->sessionsUnchanged, before);
        QCOMPARE(studySessionCount(studyFile), 3);
        QCOMPARE(bar->value(), 3);
    }

    void testATamperedAuditChainIsRefusedNamingTheFirstBadEntry()
    {
        const QString site = path(QStringLiteral("tampered.sqlite"));
        {
            QString error;
            auto db = storage::StudioDatabase::open(site, &error);
            QVERIFY2(db, qPrintable(error));
            for (double v : {279.0, 278.0, 277.0}) {
                storage::AuditRecord r;
                r.who = QStringLiteral("Dr Test");
                r.role = QStringLiteral("engineer");
                r.key = QStringLiteral("activation_pressure_kpa");
                r.oldValue = v + 1;
                r.newValue = v;
                r.unit = QStringLiteral("kPa");
                QVERIFY2(db->appendAudit(r, &error), qPrintable(error));
            }
        }
        QString sqlError;
        QVERIFY2(audit_rig::rawSql(site,
                                   {QStringLiteral("DROP TRIGGER audit_trail_no_update"),
                                    QStringLiteral("UPDATE audit_trail SET new_value = 200 WHERE seq = 2")},
                                   &sqlError),
                 qPrintable(sqlError));
        const QString studyFile = makeStudy(QStringLiteral("study-d"));
        ui::StudyPushDialog d(site, QStringLiteral("Dr Test"));
        d.show();
        QVERIFY(QTest::qWaitForWindowExposed(&d));
        fill(d, studyFile, QStringLiteral("Tampered"));
        const auto result = pushAndWait(d);
        QVERIFY(result);
        QVERIFY(!result->ok);
        QCOMPARE(result->firstBadAuditSeq, qint64(2));
        const QString why = text(d, "resultLabel");
        QVERIFY2(
            why.startsWith(QStringLiteral("This site's audit trail was refused at entry 2, its first bad "
                                          "entry: nothing of this push was stored.\nThe site's audit trail "
                                          "is broken, so nothing was pushed: ")),
            qPrintable(why));
        QVERIFY(child<QLabel>(d, "resultLabel")->styleSheet().contains(QStringLiteral("border")));
        QCOMPARE(text(d, "stageLabel"), QStringLiteral("Not pushed."));
        QCOMPARE(studySessionCount(studyFile), 0);
        QVERIFY(!child<QProgressBar>(d, "pushProgress")->isVisibleTo(&d)); // it never counted a session
        shoot(d, QStringLiteral("tampered"));
    }
};

QTEST_MAIN(TestStudyPushDialog)
#include "tst_studypushdialog.moc"
