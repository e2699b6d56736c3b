// The Reports screen's "Fatigue" tab (ui/report/FatiguePanel) offscreen: a results.json with
// spectral fatigue written here and opened as a user opens it shows the PDF's two fatigue tables
// and figure curves; one written before the spectral stage shows why there is nothing.
// Screenshot at 1024x640.
#include "core/report/TrialResultJson.h"
#include "tests/report/PreSpectralResultJson.h"
#include "tests/report/SyntheticFatigue.h"
#include "ui/WindowCapture.h"
#include "ui/report/FatiguePanel.h"
#include "ui/report/FatigueTables.h"
#include "ui/report/ReportTableModel.h"
#include "ui/screens/ReportsScreen.h"

#include <QDir>
#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QLabel>
#include <QTabWidget>
#include <QTemporaryDir>
#include <QtTest>

using namespace sare;
using namespace sare::report;

namespace {

QString writeJson(const QTemporaryDir &dir, const QString &name, const QJsonObject &j)
{
    const QString path = dir.filePath(name);
    QFile f(path);
    const QByteArray bytes = QJsonDocument(j).toJson();
    return f.open(QIODevice::WriteOnly) && f.write(bytes) == bytes.size() ? path : QString();
}

QString cell(const ui::ReportTableModel *m, int r, int c)
{
    return m->data(m->index(r, c)).toString();
}

TrialResult fatigueResult()
{
    std::vector<SubjectInput> inputs;
    for (int i = 0; i < 3; ++i)
        inputs.push_back(test::fatigueSubject(QStringLiteral("W%1").arg(i + 1), 200 + 10 * i, -1.0 - 0.3 * i,
                                              -3.5 + 0.2 * i));
    return TrialResultBuilder(QStringLiteral("fatigue-panel"), emg::NormalisationMethod::None).build(inputs);
}

} // namespace

class TestFatiguePanel : public QObject {
    Q_OBJECT
private slots:
    void testTheTabShowsTheFigureAndBothTables()
    {
        QStandardPaths::setTestModeEnabled(true);
        const TrialResult expected = fatigueResult();
        QTemporaryDir dir;
        const QString path = writeJson(dir, QStringLiteral("results.json"), toJson(expected));
        QVERIFY(!path.isEmpty());

        ui::ReportsScreen screen;
        screen.resize(1024, 640);
        QVERIFY(screen.openResults(path));
        ui::FatiguePanel *panel = screen.fatigue();
        QVERIFY(panel);
        QCOMPARE(screen.tabs()->tabText(screen.tabs()->indexOf(panel)), QStringLiteral("Fatigue"));
        // The numbers the PDF prints, read back from the file.
        const ReportTable slopes = FatigueText::slopeTable(expected);
        QCOMPARE(panel->slopeModel()->rowCount(), 12);
        for (int r = 0; r < 12; ++r)
            for (int c = 0; c < slopes.headers.size(); ++c)
                QCOMPARE(cell(panel->slopeModel(), r, c), slopes.rows[r][c]);
        const ReportTable comparison = FatigueText::comparisonTable(expected);
        QCOMPARE(panel->comparisonModel()->rowCount(), 4);
        for (int r = 0; r < 4; ++r)
            for (int c = 0; c < comparison.headers.size(); ++c)
                QCOMPARE(cell(panel->comparisonModel(), r, c), comparison.rows[r][c]);
        QCOMPARE(cell(panel->comparisonModel(), 0, 6),
                 QStringLiteral("t(2) = %1").arg(expected.group->fatigueLoaded->mdf.test->t, 0, 'f', 2));
        QCOMPARE(int(panel->figure()->curves().size()), 4);
        QCOMPARE(panel->figure()->curves().front().subjects, 3);
        auto *note = panel->findChild<QLabel *>(QStringLiteral("reportsFatigueComparisonTableNote"));
        QVERIFY(note && note->text().contains(QStringLiteral("primary unit")));

        screen.tabs()->setCurrentWidget(panel);
        screen.show();
        QVERIFY(QTest::qWaitForWindowExposed(&screen));
        QVERIFY(panel->figure()->isVisible() && panel->figure()->height() >= 200);
        const QString shots = QCoreApplication::applicationDirPath() + QStringLiteral("/screenshots");
        QDir().mkpath(shots);
        const QString error =
            ui::captureWidgetToPng(&screen, shots + QStringLiteral("/reports-fatigue-1024x640.png"));
        QVERIFY2(error.isEmpty(), qPrintable(error));
    }

    void testAnOlderResultSaysWhyThereIsNothing()
    {
        // results.json as written before the spectral stage: no "spectral", no "fatigue", no MDF.
        const QJsonObject j = withoutSpectralKeys(toJson(fatigueResult()));
        QTemporaryDir dir;
        ui::ReportsScreen screen;
        QVERIFY(screen.openResults(writeJson(dir, QStringLiteral("results.json"), j)));
        QCOMPARE(screen.fatigue()->slopeModel()->rowCount(), 0);
        QCOMPARE(screen.fatigue()->comparisonModel()->rowCount(), 0);
        QVERIFY(screen.fatigue()->figure()->curves().empty());
        auto *note = screen.fatigue()->findChild<QLabel *>(QStringLiteral("reportsFatigueSlopeTableNote"));
        QVERIFY(note && note->text().contains(QStringLiteral("without the spectral stage")));
    }
};

QTEST_MAIN(TestFatiguePanel)
#include "tst_fatiguepanel.moc"
