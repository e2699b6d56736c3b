// The Reports screen's pooled study report offscreen (docs/reports.md, "Pooled reports"): a real
// SQLite study file written here, three sessions of two sites (two with a stored result built by
// core/report's builder on synthetic EMG, one without), opened through the dialog's checkable
// site list and pooled off the GUI thread; the Subjects tab has the site as its first column, the
// Sites tab the per-site breakdown, the exports carry both; a wrong study is said in words.
// Screenshots at 1280x800 of the Efficiency, Subjects and Sites tabs and of the dialog.
#include "core/report/PooledTrialResult.h"
#include "core/report/TrialResultJson.h"
#include "core/storage/StudioDatabase.h"
#include "core/storage/TrialStore.h"
#include "core/study/StudyCatalog.h"
#include "core/trialdb/SessionReanalysis.h"
#include "tests/report/SyntheticTrial.h"
#include "ui/WindowCapture.h"
#include "ui/report/PooledReportTables.h"
#include "ui/report/ReportTableModel.h"
#include "ui/report/StudyReportDialog.h"
#include "ui/screens/ReportsScreen.h"

#include <QApplication>
#include <QComboBox>
#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QLabel>
#include <QLineEdit>
#include <QListWidget>
#include <QPushButton>
#include <QSqlQuery>
#include <QTabWidget>
#include <QTemporaryDir>
#include <QTimer>
#include <QtTest>

using namespace sare;
using namespace sare::report;

namespace {

TrialResult siteResult(int firstSeed, int subjects)
{
    std::vector<SubjectInput> inputs;
    for (int i = 0; i < subjects; ++i)
        inputs.push_back(test::subject(QStringLiteral("S%1").arg(i + 1, 2, 10, QLatin1Char('0')),
                                       firstSeed + i, 0.5 + 0.07 * i + 0.003 * firstSeed,
                                       0.86 - 0.04 * i - 0.001 * firstSeed));
    return TrialResultBuilder(QStringLiteral("screen-protocol"), emg::NormalisationMethod::None)
        .build(inputs);
}

QStringList column(const ui::ReportTableModel *model, int c)
{
    QStringList out;
    for (int r = 0; r < model->rowCount(); ++r)
        out.append(model->data(model->index(r, c)).toString());
    return out;
}

QByteArray readBytes(const QString &path)
{
    QFile f(path);
    return f.open(QIODevice::ReadOnly) ? f.readAll() : QByteArray();
}

} // namespace

class TestReportsScreenStudy : public QObject {
    Q_OBJECT

    QTemporaryDir m_dir;
    QString m_db;
    TrialResult m_leeds, m_turin;

    QString capture(QWidget *w, const QString &name)
    {
        const QString dir = QCoreApplication::applicationDirPath() + QStringLiteral("/screenshots");
        QDir().mkpath(dir);
        return ui::captureWidgetToPng(w, dir + QLatin1Char('/') + name);
    }

    // What a push of each site's database leaves in the study file (docs/multisite.md), made by
    // hand: the sessions with their study, site and uid.
    void writeStudy()
    {
        QString error;
        auto db = storage::StudioDatabase::open(m_db, &error);
        QVERIFY2(db, qPrintable(error));
        storage::TrialStore store(*db);
        for (int i = 0; i < 3; ++i) {
            storage::TrialSessionRecord s;
            s.startedUtc = QDateTime::currentDateTimeUtc().addSecs(i);
            s.operatorName = QStringLiteral("test");
            s.protocolName = QStringLiteral("screen-protocol");
            s.protocolJson = "{}";
            s.subjects = QStringLiteral("1-3");
            s.outDir = m_dir.path();
            QVERIFY2(store.addSession(s, &error), qPrintable(error));
        }
        QVERIFY2(store.addResult(trialdb::storedResultOf(1, m_leeds, toJson(m_leeds)), &error),
                 qPrintable(error));
        QVERIFY2(store.addResult(trialdb::storedResultOf(2, m_turin, toJson(m_turin)), &error),
                 qPrintable(error));
        QSqlDatabase c = db->connection();
        QVERIFY2(study::createStudy(c, QStringLiteral("LIFT"), m_dir.path(), QStringLiteral("test"), &error),
                 qPrintable(error));
        QSqlQuery q(c);
        for (const QString &sql :
             {QStringLiteral(
                  "INSERT INTO sites (name, database_id, audit_key, first_push_utc) VALUES "
                  "('Leeds', '11111111-1111-4111-8111-111111111111', printf('%064d', 1), '2026-12-24'),"
                  " ('Turin', '22222222-2222-4222-8222-222222222222', printf('%064d', 2), '2026-12-24')"),
              QStringLiteral("UPDATE sessions SET study_id = 1, site_id = 1, uid = 'leeds:1' WHERE id = 1"),
              QStringLiteral("UPDATE sessions SET study_id = 1, site_id = 2, uid = 'turin:1' WHERE id = 2"),
              QStringLiteral("UPDATE sessions SET study_id = 1, site_id = 2, uid = 'turin:2' WHERE id = 3")})
            QVERIFY2(q.exec(sql), qPrintable(sql));
    }

private slots:
    void initTestCase()
    {
        QStandardPaths::setTestModeEnabled(true);
        QVERIFY(m_dir.isValid());
        m_db = m_dir.filePath(QStringLiteral("study.sqlite"));
        m_leeds = siteResult(31, 3);
        m_turin = siteResult(41, 2);
        writeStudy();
    }

    void testDialogListsTheStudiesAndCheckableSites()
    {
        ui::StudyReportDialog dialog(m_db);
        QSignalSpy loaded(&dialog, &ui::StudyReportDialog::catalogueLoaded);
        QVERIFY(dialog.isLoading() || loaded.count() == 1); // read off the GUI thread
        QVERIFY(loaded.count() == 1 || loaded.wait(10000));
        QCOMPARE(loaded.first().first().toBool(), true);
        QCOMPARE(dialog.study(), QStringLiteral("LIFT"));
        QCOMPARE(dialog.siteList()->count(), 2);
        QVERIFY(dialog.sites().isEmpty()); // all checked: every site
        dialog.siteList()->item(1)->setCheckState(Qt::Unchecked);
        QCOMPARE(dialog.sites(), QStringList{QStringLiteral("Leeds")});
        dialog.resize(640, 360);
        QCOMPARE(capture(&dialog, QStringLiteral("reports-study-dialog.png")), QString());

        ui::StudyReportDialog missing(m_dir.filePath(QStringLiteral("absent.sqlite")));
        QSignalSpy failed(&missing, &ui::StudyReportDialog::catalogueLoaded);
        QVERIFY(failed.count() == 1 || failed.wait(10000));
        QCOMPARE(failed.last().first().toBool(), false);
        QVERIFY2(missing.statusText().contains("absent.sqlite: no such database"),
                 qPrintable(missing.statusText()));
        QVERIFY(!QFileInfo::exists(m_dir.filePath(QStringLiteral("absent.sqlite"))));
    }

    void testShowsThePooledReportWithTheSiteColumnAndBreakdown()
    {
        ui::ReportsScreen screen;
        screen.resize(1280, 800);
        QSignalSpy opened(&screen, &ui::ReportsScreen::studyReportOpened);
        QVERIFY(screen.openStudyReport(m_db, QStringLiteral("LIFT"), {}));
        QVERIFY(screen.isAnalysing()); // the answer comes later, on the GUI thread
        QVERIFY(opened.wait(10000));
        QCOMPARE(opened.first().first().toBool(), true);
        QVERIFY(screen.studyReport());
        const PooledTrialResult &pooled = screen.studyReport()->pooled;
        QCOMPARE(screen.result()->group->subjects.size(), std::size_t(5));

        // Subjects: site, then each subject's own code.
        QCOMPARE(screen.subjectModel()->headerData(0, Qt::Horizontal).toString(), QStringLiteral("Site"));
        QCOMPARE(column(screen.subjectModel(), 0),
                 (QStringList{"Leeds", "Leeds", "Leeds", "Turin", "Turin"}));
        QCOMPARE(column(screen.subjectModel(), 1), (QStringList{"S01", "S02", "S03", "S01", "S02"}));
        // Sites: each site's own group (as its session alone), then all of them.
        QVERIFY(screen.tabs()->isTabVisible(screen.sitesTabIndex()));
        QCOMPARE(column(screen.siteModel(), 0), (QStringList{"Leeds", "Turin", "All sites"}));
        QCOMPARE(column(screen.siteModel(), 1), (QStringList{"1", "2", "1, 2"}));
        QCOMPARE(column(screen.siteModel(), 2), (QStringList{"3", "2", "5"}));
        QCOMPARE(screen.siteModel()->data(screen.siteModel()->index(1, 3)).toString(),
                 PooledReportText::measureCell(m_turin.group->peakLoaded));
        QCOMPARE(screen.siteModel()->data(screen.siteModel()->index(2, 6)).toString(),
                 PooledReportText::measureCell(pooled.pooled.group->iemgUnloaded));
        // The session without a result is said.
        const QString status = screen.findChild<QLabel *>(QStringLiteral("reportsStatus"))->text();
        QVERIFY2(status.startsWith(
                     "Study LIFT · 2 sessions of 2 sites pooled, 1 left out (Sites tab) · 5 subjects"),
                 qPrintable(status));
        const QString note = screen.findChild<QLabel *>(QStringLiteral("reportsSiteTableNote"))->text();
        QVERIFY2(note.contains("Left out: session 3 (site Turin, uid turin:2): no result stored yet."),
                 qPrintable(note));

        screen.show(); // laid out as a window is (the chart's legend row too)
        QVERIFY(QTest::qWaitForWindowExposed(&screen));
        QCOMPARE(capture(&screen, QStringLiteral("reports-study-efficiency.png")), QString());
        screen.tabs()->setCurrentIndex(1);
        QCOMPARE(capture(&screen, QStringLiteral("reports-study-subjects.png")), QString());
        screen.tabs()->setCurrentIndex(screen.sitesTabIndex());
        QCOMPARE(capture(&screen, QStringLiteral("reports-study-sites.png")), QString());

        // Exports carry the sites.
        QCOMPARE(screen.exportCsv(m_dir.filePath("pooled.csv")), QString());
        QVERIFY(readBytes(m_dir.filePath("pooled.csv")).startsWith("site,level,"));
        QCOMPARE(screen.exportJson(m_dir.filePath("pooled.json")), QString());
        const QJsonObject json = QJsonDocument::fromJson(readBytes(m_dir.filePath("pooled.json"))).object();
        QCOMPARE(json["sites"].toArray().size(), 2);
        QCOMPARE(json["skipped_sessions"].toArray().size(), 1);
        QCOMPARE(screen.exportPdf(m_dir.filePath("pooled.pdf")), QString());
        QVERIFY(readBytes(m_dir.filePath("pooled.pdf")).startsWith("%PDF-"));

        // One site only.
        QVERIFY(screen.openStudyReport(m_db, QStringLiteral("LIFT"), {QStringLiteral("Leeds")}));
        QVERIFY(opened.wait(10000));
        QCOMPARE(column(screen.siteModel(), 0), QStringList{"Leeds"});
        QCOMPARE(toJson(*screen.result())["group"].toObject()["efficiency"],
                 toJson(m_leeds)["group"].toObject()["efficiency"]);

        // A plain results file afterwards: no site column, no Sites tab.
        const QString file = m_dir.filePath(QStringLiteral("results.json"));
        QFile out(file);
        QVERIFY(out.open(QIODevice::WriteOnly));
        out.write(QJsonDocument(toJson(m_leeds)).toJson());
        out.close();
        QVERIFY(screen.openResults(file));
        QVERIFY(!screen.studyReport());
        QVERIFY(!screen.tabs()->isTabVisible(screen.sitesTabIndex()));
        QCOMPARE(screen.subjectModel()->headerData(0, Qt::Horizontal).toString(), QStringLiteral("Subject"));
    }

    void testTheButtonOpensTheDialogAndTheChosenSites()
    {
        ui::ReportsScreen screen;
        QSignalSpy opened(&screen, &ui::ReportsScreen::studyReportOpened);
        bool dialogSeen = false;
        // The dialog is modal: driven from the event loop it runs, as a user would.
        QTimer::singleShot(0, this, [&] {
            auto *dialog = qobject_cast<ui::StudyReportDialog *>(QApplication::activeModalWidget());
            if (!dialog)
                return;
            dialogSeen = true;
            dialog->findChild<QLineEdit *>(QStringLiteral("studyReportDatabase"))->setText(m_db);
            QTest::mouseClick(dialog->findChild<QPushButton *>(QStringLiteral("studyReportListButton")),
                              Qt::LeftButton);
            if (!QTest::qWaitFor([&] { return dialog->siteList()->count() == 2; }, 10000)) {
                dialog->reject(); // the test fails below, instead of hanging in the dialog
                return;
            }
            dialog->siteList()->item(0)->setCheckState(Qt::Unchecked); // Turin only
            dialog->accept();
        });
        QTest::mouseClick(screen.findChild<QPushButton *>(QStringLiteral("reportsOpenStudyButton")),
                          Qt::LeftButton);
        QVERIFY(dialogSeen);
        QVERIFY2(opened.count() == 1 || screen.isAnalysing(), "the dialog did not list the sites");
        QVERIFY(opened.count() == 1 || opened.wait(10000));
        QCOMPARE(opened.first().first().toBool(), true);
        QCOMPARE(column(screen.siteModel(), 0), QStringList{"Turin"});
        QCOMPARE(toJson(*screen.result())["group"].toObject()["efficiency"],
                 toJson(m_turin)["group"].toObject()["efficiency"]);
    }

    void testAWrongStudyOrSiteIsSaidAndTheShownResultStays()
    {
        ui::ReportsScreen screen;
        QSignalSpy opened(&screen, &ui::ReportsScreen::studyReportOpened);
        QVERIFY(screen.openStudyReport(m_db, QStringLiteral("LIFT"), {}));
        QVERIFY(opened.wait(10000));
        QVERIFY(screen.openStudyReport(m_db, QStringLiteral("NOPE"), {}));
        QVERIFY(opened.wait(10000));
        QCOMPARE(opened.last().first().toBool(), false);
        QVERIFY2(screen.lastError().contains("no study called NOPE"), qPrintable(screen.lastError()));
        QVERIFY(screen.studyReport()); // the pooled report shown before stays
        QVERIFY(screen.openStudyReport(m_db, QStringLiteral("LIFT"), {QStringLiteral("Oslo")}));
        QVERIFY(opened.wait(10000));
        QVERIFY2(screen.lastError().contains("no site called Oslo"), qPrintable(screen.lastError()));
        QVERIFY(!screen.openStudyReport(QString(), QStringLiteral("LIFT"), {}));
    }
};

QTEST_MAIN(TestReportsScreenStudy)
#include "tst_reportsscreenstudy.moc"
