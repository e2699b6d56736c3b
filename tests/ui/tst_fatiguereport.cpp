// The report's fatigue section (ui/report/FatigueTables, FatigueFigure; docs/reports.md, "Fatigue")
// from results built here on runs whose MDF falls at a known rate per lift (SyntheticFatigue.h):
// the slope table prints each run's slope with its CI and n, the comparison table the group's
// paired test from the model, the figure's curves the mean MDF per lift; the PDF carries the
// section, and a result made without the spectral stage prints without it.
#include "core/report/TrialResultJson.h"
#include "tests/report/SyntheticFatigue.h"
#include "ui/report/EfficiencyReportPdf.h"
#include "ui/report/FatigueTables.h"

#include <QFile>
#include <QProcess>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <QtTest>

#include <cmath>

using namespace sare::report;
using sare::trial::TrialScenario;

namespace {

TrialResult fatigueResult(int subjects)
{
    std::vector<SubjectInput> inputs;
    for (int i = 0; i < subjects; ++i)
        inputs.push_back(test::fatigueSubject(QStringLiteral("S%1").arg(i + 1), 100 + 10 * i, -1.0 - 0.2 * i,
                                              -4.0 + 0.3 * i));
    return TrialResultBuilder(QStringLiteral("fatigue-protocol"), sare::emg::NormalisationMethod::None)
        .build(inputs);
}

// The PDF's text as pdftotext prints it, whitespace collapsed; empty without poppler.
QString pdfText(const QTemporaryDir &dir, const RenderedReport &report, const QString &name)
{
    const QString path = dir.filePath(name);
    QFile f(path);
    if (!f.open(QIODevice::WriteOnly) || f.write(report.pdf) != report.pdf.size())
        return {};
    f.close();
    const QString pdftotext = QStandardPaths::findExecutable(QStringLiteral("pdftotext"));
    if (pdftotext.isEmpty())
        return {};
    QProcess p;
    p.start(pdftotext, {path, QStringLiteral("-")});
    if (!p.waitForFinished(60000))
        return {};
    return QString::fromUtf8(p.readAllStandardOutput()).simplified();
}

} // namespace

class TestFatigueReport : public QObject {
    Q_OBJECT
private slots:
    void testSlopeTablePrintsEachRunsSlope()
    {
        const TrialResult r = fatigueResult(3);
        const ReportTable t = FatigueText::slopeTable(r);
        QCOMPARE(t.rows.size(), 12);
        QCOMPARE(t.headers.size(), 7); // every run has 8 lifts: no remark column
        const ScenarioResult *uu = findScenario(r.subjects[0], TrialScenario::UnloadedUnassisted);
        const sare::emg::LinearFit &fit = *uu->fatigue->mdf.perLift;
        // S1's unloaded unassisted MDF falls 4 Hz a lift, to within a fraction of the 4 Hz bin.
        QVERIFY2(std::abs(fit.slope + 4.0) < 0.5, qPrintable(QString::number(fit.slope)));
        const QStringList &row = t.rows[0];
        QCOMPARE(row[0], QStringLiteral("S1"));
        QCOMPARE(row[1], ReportText::scenarioTitle(uu->scenario));
        QCOMPARE(row[2], QStringLiteral("8"));
        QCOMPARE(row[3], FatigueText::slope(fit.slope));
        QCOMPARE(
            row[4],
            QStringLiteral("%1 to %2").arg(FatigueText::slope(*fit.ciLow), FatigueText::slope(*fit.ciHigh)));
        QCOMPARE(row[5], FatigueText::slope(uu->fatigue->mnf.perLift->slope));
        QVERIFY(row[6].endsWith(QStringLiteral(" %")) && row[6].startsWith(QLatin1Char('-')));
    }

    void testComparisonTablePrintsThePairedTest()
    {
        const TrialResult r = fatigueResult(3);
        const ReportTable t = FatigueText::comparisonTable(r);
        QCOMPARE(t.rows.size(), 4);
        const SlopeComparison &c = r.group->fatigueLoaded->mdf;
        QVERIFY(c.test);
        QCOMPARE(t.rows[0][0], QStringLiteral("Loaded"));
        QCOMPARE(t.rows[0][1], QStringLiteral("MDF"));
        QCOMPARE(t.rows[0][2], QStringLiteral("3"));
        QCOMPARE(t.rows[0][3],
                 QStringLiteral("%1 ± %2").arg(FatigueText::slope(c.assistedSummary->mean),
                                               QString::number(*c.assistedSummary->sd, 'f', 2)));
        QCOMPARE(t.rows[0][5], FatigueText::slope(c.test->meanDifference));
        QCOMPARE(t.rows[0][6], QStringLiteral("t(2) = %1").arg(c.test->t, 0, 'f', 2));
        QCOMPARE(t.rows[0][7], ReportText::pValue(c.test->pTwoSided));
        // Assisted falls more slowly (-1.5 x {1, 1.2, 1.4} against -1.5 x {4, 3.7, 3.4} Hz/lift).
        QVERIFY(c.test->meanDifference > 3.0);
        QCOMPARE(t.rows[2][0], QStringLiteral("Unloaded"));

        // One subject: the means, no test, and the note says why.
        const ReportTable one = FatigueText::comparisonTable(fatigueResult(1));
        QCOMPARE(one.rows.size(), 4);
        QCOMPARE(one.rows[0][6], ReportText::dash());
        QVERIFY(one.note.contains(QStringLiteral("1 subject with both slopes; a paired test needs 2")));
    }

    void testFigureCurvesAreTheMeanMdfPerLift()
    {
        const TrialResult r = fatigueResult(3);
        const std::vector<FatigueCurve> curves = FatigueText::mdfCurves(r);
        QCOMPARE(int(curves.size()), 4);
        for (const FatigueCurve &c : curves) {
            QCOMPARE(c.subjects, 3);
            QCOMPARE(int(c.lift.size()), 8);
            QCOMPARE(c.n.front(), 3);
            QVERIFY(std::isfinite(c.sd.front()));
            double sum = 0.0;
            for (const SubjectResult &s : r.subjects)
                sum += *findScenario(s, c.scenario)->lifts[4].mdfHz;
            QVERIFY(std::abs(c.mean[4] - sum / 3.0) < 1e-9);
        }
        // One subject: no SD.
        for (const FatigueCurve &c : FatigueText::mdfCurves(fatigueResult(1)))
            QVERIFY(std::isnan(c.sd.front()) && c.subjects == 1);
    }

    void testThePdfCarriesTheSection()
    {
        QTemporaryDir dir;
        const TrialResult r = fatigueResult(3);
        const RenderedReport report = renderEfficiencyReport(r, {});
        QVERIFY(report.pages >= 3);
        // To look at the pages (pdftoppm): SARE_LOOK_DIR gets the PDFs of 1, 3 and 10 subjects.
        if (const QString look = qEnvironmentVariable("SARE_LOOK_DIR"); !look.isEmpty())
            for (int n : {1, 3, 10}) {
                QFile f(look + QStringLiteral("/fatigue-report-%1.pdf").arg(n));
                const QByteArray pdf = n == 3 ? report.pdf : renderEfficiencyReport(fatigueResult(n), {}).pdf;
                QVERIFY(f.open(QIODevice::WriteOnly) && f.write(pdf) == pdf.size());
            }
        const QString text = pdfText(dir, report, QStringLiteral("fatigue.pdf"));
        if (text.isEmpty())
            QSKIP("pdftotext (poppler-utils) is not installed: the PDF's text is not checked");
        for (const QString &s :
             {QStringLiteral("Figure 4. Median frequency (MDF) of the EMG per lift"),
              QStringLiteral("MDF slope per subject and scenario"),
              QStringLiteral(
                  "MDF and MNF slopes (Hz per lift), assisted against unassisted, across subjects"),
              QStringLiteral("Lift number"), QStringLiteral("Spectral fatigue"),
              QStringLiteral("t(2) = %1").arg(r.group->fatigueLoaded->mdf.test->t, 0, 'f', 2)})
            QVERIFY2(text.contains(s), qPrintable(s));

        // Made before the spectral stage: read back from a results.json without it, no section.
        TrialResult old = trialResultFromJson(toJson(r));
        old.spectral.reset();
        for (SubjectResult &s : old.subjects)
            for (ScenarioResult &sc : s.scenarios) {
                sc.fatigue.reset();
                for (LiftResult &l : sc.lifts)
                    l.mdfHz.reset(), l.mnfHz.reset();
            }
        old.group->fatigueLoaded.reset();
        old.group->fatigueUnloaded.reset();
        const QString oldText = pdfText(dir, renderEfficiencyReport(old, {}), QStringLiteral("old.pdf"));
        QVERIFY(!oldText.contains(QStringLiteral("Figure 4")));
        QVERIFY(!oldText.contains(QStringLiteral("Spectral fatigue")));
        QVERIFY(oldText.contains(QStringLiteral("Analysis settings")));
        QVERIFY(FatigueText::slopeTable(old).rows.isEmpty());
        QVERIFY(FatigueText::slopeTable(old).note.contains(QStringLiteral("without the spectral stage")));
    }
};

QTEST_MAIN(TestFatigueReport)
#include "tst_fatiguereport.moc"
