// The Reports screen offscreen: a results.json written here (core/report's
// builder on synthetic EMG) opened from its file and from its directory; the
// tables show each E as the PDF prints it, the bar chart carries the group
// means and the paper's values; exports are real files that never replace the
// results shown; a bad file is named and leaves the shown result alone.
// Screenshots at 1024x640 and 1920x1080.
#include "core/report/TrialResultCsv.h"
#include "core/report/TrialResultJson.h"
#include "tests/report/SyntheticTrial.h"
#include "ui/WindowCapture.h"
#include "ui/report/EfficiencyBarPlot.h"
#include "ui/report/ReportTableModel.h"
#include "ui/screens/ReportsScreen.h"

#include <QDir>
#include <QFile>
#include <QJsonDocument>
#include <QLabel>
#include <QPushButton>
#include <QTabWidget>
#include <QTableView>
#include <QTemporaryDir>
#include <QtTest>
#include <qwt_plot_barchart.h>
#include <qwt_plot_curve.h>

using namespace sare;
using namespace sare::report;

namespace {

TrialResult sampleResult()
{
    std::vector<SubjectInput> inputs;
    for (int i = 0; i < 4; ++i)
        inputs.push_back(
            test::subject(QStringLiteral("P%1").arg(i + 1), 21 + i, 0.6 + 0.05 * i, 0.8 - 0.03 * i));
    test::runOf(inputs[2], trial::TrialScenario::UnloadedAssisted)->lifts[0].valid = false;
    test::runOf(inputs[2], trial::TrialScenario::UnloadedAssisted)->lifts[0].invalidReason =
        QStringLiteral("lost balance");
    return TrialResultBuilder(QStringLiteral("screen-protocol"), emg::NormalisationMethod::None)
        .build(inputs);
}

bool writeBytes(const QString &path, const QByteArray &bytes)
{
    QFile f(path);
    return f.open(QIODevice::WriteOnly) && f.write(bytes) == bytes.size();
}

QByteArray readBytes(const QString &path)
{
    QFile f(path);
    return f.open(QIODevice::ReadOnly) ? f.readAll() : QByteArray();
}

QStringList column(const ui::ReportTableModel *model, int c)
{
    QStringList out;
    for (int r = 0; r < model->rowCount(); ++r)
        out.append(model->data(model->index(r, c)).toString());
    return out;
}

QString pct(double fraction)
{
    return QString::number(fraction * 100.0, 'f', 1) + QStringLiteral(" %");
}

} // namespace

class TestReportsScreen : public QObject {
    Q_OBJECT

    QTemporaryDir m_dir;
    QString m_results;
    QByteArray m_bytes;
    TrialResult m_expected;

    QString capture(QWidget *w, const QString &name)
    {
        const QString dir = QCoreApplication::applicationDirPath() + QStringLiteral("/screenshots");
        QDir().mkpath(dir);
        const QString path = dir + QLatin1Char('/') + name;
        return ui::captureWidgetToPng(w, path);
    }

private slots:
    void initTestCase()
    {
        QStandardPaths::setTestModeEnabled(true);
        m_expected = sampleResult();
        m_results = m_dir.filePath(QStringLiteral("results.json"));
        m_bytes = QJsonDocument(toJson(m_expected)).toJson();
        QVERIFY(writeBytes(m_results, m_bytes));
    }

    void testShowsTheEfficiencyTables()
    {
        ui::ReportsScreen screen;
        QCOMPARE(ui::ReportsScreen::screenId(), QStringLiteral("reports"));
        auto *exportPdf = screen.findChild<QPushButton *>(QStringLiteral("reportsExportPdfButton"));
        QVERIFY(exportPdf && !exportPdf->isEnabled());
        QVERIFY(screen.tabs()->isHidden());        // no empty tables before results are open
        QVERIFY(screen.openResults(m_dir.path())); // the trial's directory
        QVERIFY(exportPdf->isEnabled());
        QVERIFY(!screen.tabs()->isHidden());

        // Group table: the mean ± SD and CI of every measure, formatted here independently.
        const GroupResult &g = *m_expected.group;
        const QStringList means = column(screen.groupModel(), 3);
        const QStringList cis = column(screen.groupModel(), 4);
        int row = 0;
        for (const emg::MeasureResult *m : {&g.peakLoaded, &g.peakUnloaded, &g.iemgLoaded, &g.iemgUnloaded}) {
            QCOMPARE(means[row], QStringLiteral("%1 ± %2 %")
                                     .arg(m->efficiency.mean * 100.0, 0, 'f', 1)
                                     .arg(*m->efficiency.sd * 100.0, 0, 'f', 1));
            QCOMPARE(cis[row], QStringLiteral("%1 to %2 %")
                                   .arg(*m->efficiency.ciLow * 100.0, 0, 'f', 1)
                                   .arg(*m->efficiency.ciHigh * 100.0, 0, 'f', 1));
            ++row;
        }
        QCOMPARE(column(screen.groupModel(), 7),
                 QStringList({QStringLiteral("32 ± 15 %"), QStringLiteral("22 ± 8.2 %"),
                              QStringLiteral("24.2 ± 13.6 %"), QStringLiteral("23.6 ± 9 %")}));
        // Subject table: each subject's four E values.
        QCOMPARE(screen.subjectModel()->rowCount(), 4);
        for (int r = 0; r < 4; ++r) {
            const SubjectResult &s = m_expected.subjects[std::size_t(r)];
            QCOMPARE(screen.subjectModel()->data(screen.subjectModel()->index(r, 0)).toString(), s.subject);
            QCOMPARE(screen.subjectModel()->data(screen.subjectModel()->index(r, 1)).toString(),
                     pct(s.loaded->peak));
            QCOMPARE(screen.subjectModel()->data(screen.subjectModel()->index(r, 4)).toString(),
                     pct(s.unloaded->iemg));
        }
        QCOMPARE(screen.scenarioModel()->rowCount(), 16);
        QCOMPARE(screen.exclusionModel()->rowCount(), int(m_expected.exclusions.size()));
        QVERIFY(column(screen.exclusionModel(), 3)
                    .join(QLatin1Char('|'))
                    .contains(QStringLiteral("lost balance")));
        QCOMPARE(screen.tabs()->tabText(3),
                 QStringLiteral("Exclusions (%1)").arg(m_expected.exclusions.size()));

        // The bar chart: this trial's group means and the paper's, in percent.
        QwtPlotBarChart *trial = screen.barPlot()->trialBars();
        QwtPlotBarChart *paper = screen.barPlot()->paperBars();
        QCOMPARE(int(trial->dataSize()), 4);
        QCOMPARE(int(paper->dataSize()), 4);
        QCOMPARE(trial->sample(0).y(), g.peakLoaded.efficiency.mean * 100.0);
        QCOMPARE(trial->sample(3).y(), g.iemgUnloaded.efficiency.mean * 100.0);
        QCOMPARE(paper->sample(0).y(), 32.0);
        QCOMPARE(paper->sample(2).y(), 24.2);
        QCOMPARE(int(screen.barPlot()->subjectPoints()->dataSize()), 16);

        for (const QSize size : {QSize(1024, 640), QSize(1920, 1080)}) {
            screen.resize(size);
            screen.show();
            QVERIFY(QTest::qWaitForWindowExposed(&screen));
            const QString error =
                capture(&screen, QStringLiteral("reports-%1x%2.png").arg(size.width()).arg(size.height()));
            QVERIFY2(error.isEmpty(), qPrintable(error));
        }
        screen.tabs()->setCurrentIndex(2);
        QVERIFY(capture(&screen, QStringLiteral("reports-scenarios-1920x1080.png")).isEmpty());
    }

    // The Sample size tab: per E measure this trial's mean ± SD beside the paper's and the subjects a
    // paired t test needs at 80 % power. Four subjects with every lift (sampleResult's exclusion
    // would move E off 1 - k): E 40..25 % loaded and 20..29 % unloaded, d = 5.03 and 6.33, need 3
    // subjects; the paper's d 2.13, 2.68, 1.78 and 2.62 need 4, 4, 5 and 4 (SciPy 1.10.1,
    // tests/report/make_samplesize_golden.py's power()).
    void testShowsTheSampleSize()
    {
        std::vector<SubjectInput> inputs;
        for (int i = 0; i < 4; ++i)
            inputs.push_back(
                test::subject(QStringLiteral("P%1").arg(i + 1), 21 + i, 0.6 + 0.05 * i, 0.8 - 0.03 * i));
        const QString path = m_dir.filePath(QStringLiteral("samplesize-results.json"));
        QVERIFY(writeBytes(
            path,
            QJsonDocument(
                toJson(TrialResultBuilder(QStringLiteral("p"), emg::NormalisationMethod::None).build(inputs)))
                .toJson()));
        ui::ReportsScreen screen;
        QVERIFY(screen.openResults(path));
        int tab = -1;
        for (int i = 0; i < screen.tabs()->count(); ++i)
            if (screen.tabs()->tabText(i) == QStringLiteral("Sample size"))
                tab = i;
        QVERIFY(tab >= 0);
        const ui::ReportTableModel *model = screen.sampleSizeModel();
        QCOMPARE(model->rowCount(), 4);
        // Each cell: this trial's line over the paper's.
        QCOMPARE(column(model, 0),
                 QStringList({QStringLiteral("Peak EMG\nloaded"), QStringLiteral("Peak EMG\nunloaded"),
                              QStringLiteral("iEMG\nloaded"), QStringLiteral("iEMG\nunloaded")}));
        QCOMPARE(column(model, 1), QStringList({QStringLiteral("32.5 ± 6.5 % (n = 4)\npaper: 32 ± 15 %"),
                                                QStringLiteral("24.5 ± 3.9 % (n = 4)\npaper: 22 ± 8.2 %"),
                                                QStringLiteral("32.5 ± 6.5 % (n = 4)\npaper: 24.2 ± 13.6 %"),
                                                QStringLiteral("24.5 ± 3.9 % (n = 4)\npaper: 23.6 ± 9 %")}));
        const QString line = QStringLiteral(
            "n = 3 subjects for 80 % power (paired t, α = 0.05, observed d = %1)\npaper's E: %2");
        QCOMPARE(column(model, 2),
                 QStringList({line.arg(QStringLiteral("5.03"), QStringLiteral("n = 4 (d = 2.13)")),
                              line.arg(QStringLiteral("6.33"), QStringLiteral("n = 4 (d = 2.68)")),
                              line.arg(QStringLiteral("5.03"), QStringLiteral("n = 5 (d = 1.78)")),
                              line.arg(QStringLiteral("6.33"), QStringLiteral("n = 4 (d = 2.62)"))}));
        auto *note = screen.findChild<QLabel *>(QStringLiteral("reportsSampleSizeTableNote"));
        QVERIFY(note && note->text().startsWith(QStringLiteral("Subjects needed to detect E")));
        screen.tabs()->setCurrentIndex(tab);
        screen.resize(1024, 640);
        screen.show();
        QVERIFY(QTest::qWaitForWindowExposed(&screen));
        QVERIFY(capture(&screen, QStringLiteral("reports-samplesize-1024x640.png")).isEmpty());
        // Both lines of a cell are shown: the row is as tall as two lines of text.
        auto *view = screen.findChild<QTableView *>(QStringLiteral("reportsSampleSizeTable"));
        QVERIFY(view);
        QVERIFY2(view->rowHeight(0) >= 2 * view->fontMetrics().lineSpacing(),
                 qPrintable(QString::number(view->rowHeight(0))));
    }

    void testExports()
    {
        ui::ReportsScreen screen;
        QVERIFY(!screen.exportCsv(m_dir.filePath(QStringLiteral("early.csv"))).isEmpty()); // nothing open yet
        QVERIFY(!QFileInfo::exists(m_dir.filePath(QStringLiteral("early.csv"))));
        QVERIFY(screen.openResults(m_results));
        const QString pdf = m_dir.filePath(QStringLiteral("screen.pdf"));
        const QString csv = m_dir.filePath(QStringLiteral("screen.csv"));
        const QString json = m_dir.filePath(QStringLiteral("screen.json"));
        QCOMPARE(screen.exportPdf(pdf), QString());
        QCOMPARE(screen.exportCsv(csv), QString());
        QCOMPARE(screen.exportJson(json), QString());
        QVERIFY(readBytes(pdf).startsWith("%PDF-"));
        QCOMPARE(readBytes(csv), toCsv(m_expected));
        QCOMPARE(QJsonDocument::fromJson(readBytes(json)).object(), toJson(m_expected));
        // Never over the results shown, however it is named.
        QVERIFY(!screen.exportJson(m_results).isEmpty());
        QVERIFY(!screen.exportCsv(m_dir.path() + QStringLiteral("/./results.json")).isEmpty());
        QCOMPARE(readBytes(m_results), m_bytes);
        QVERIFY(!screen.exportPdf(m_dir.filePath(QStringLiteral("no/such/dir/x.pdf"))).isEmpty());
    }

    void testBadFilesAreNamed()
    {
        ui::ReportsScreen screen;
        QVERIFY(screen.openResults(m_results));
        const QString bad = m_dir.filePath(QStringLiteral("bad.json"));
        QVERIFY(writeBytes(bad, "{\"format\": \"sare-trial-result\", \"version\": 1}"));
        QVERIFY(!screen.openResults(bad));
        QVERIFY2(screen.lastError().contains(QStringLiteral("bad.json")), qPrintable(screen.lastError()));
        auto *status = screen.findChild<QLabel *>(QStringLiteral("reportsStatus"));
        QCOMPARE(status->text(), screen.lastError());
        // The result shown before is still shown.
        QCOMPARE(screen.subjectModel()->rowCount(), 4);
        QVERIFY(!screen.openResults(m_dir.filePath(QStringLiteral("absent.json"))));
        QVERIFY(screen.lastError().contains(QStringLiteral("absent.json")));
        QVERIFY(writeBytes(bad, "not json"));
        QVERIFY(!screen.openResults(bad));
        QVERIFY(screen.lastError().contains(QStringLiteral("not JSON")));
        screen.resize(1024, 640);
        screen.show();
        QVERIFY(QTest::qWaitForWindowExposed(&screen));
        QVERIFY(capture(&screen, QStringLiteral("reports-error-1024x640.png")).isEmpty());
    }
};

QTEST_MAIN(TestReportsScreen)
#include "tst_reportsscreen.moc"
