#include "app/cli/EfficiencyText.h"

#include "ui/report/FatigueTables.h"
#include "ui/report/ReportTables.h"

namespace sare::cli {

QString efficiencyText(const report::TrialResult &result)
{
    using report::ReportText;
    const report::ReportTable t = ReportText::groupTable(result);
    QString text;
    for (const QStringList &row : t.rows)
        text += QStringLiteral("%1 %2: %3 (n %4, 95 % CI %5, p %6); paper %7\n")
                    .arg(row[0], row[1], row[3], row[2], row[4], row[6], row[7]);
    for (const QString &line : ReportText::sampleSizeLines(result))
        text += line + QLatin1Char('\n');
    // The sham control, only when the trial ran it (docs/reports.md, "Sham control").
    const report::ReportTable sham = ReportText::shamTable(result);
    if (!sham.rows.isEmpty()) {
        text += sham.title + QLatin1Char('\n');
        for (const QStringList &row : sham.rows)
            text += QStringLiteral("  %1 %2: %3 (n %4, %5 %6, %7)\n")
                        .arg(row[0], row[1], row[3], row[2], sham.headers[4], row[4],
                             row[5] == ReportText::dash() ? QStringLiteral("no CI")
                                                          : QStringLiteral("CI ") + row[5]);
        text += sham.note + QLatin1Char('\n');
    }
    // The fatigue comparison, only when the result has spectral indices (docs/reports.md,
    // "Fatigue"): the same rows as the PDF's table, one line each.
    if (report::FatigueText::hasFatigue(result)) {
        const report::ReportTable fatigue = report::FatigueText::comparisonTable(result);
        text += fatigue.title + QLatin1Char('\n');
        for (const QStringList &row : fatigue.rows)
            text += QStringLiteral("  %1 %2: assisted %3, unassisted %4, difference %5 (n %6, %7, p %8)\n")
                        .arg(row[0], row[1], row[3], row[4], row[5], row[2], row[6], row[7]);
        if (fatigue.rows.isEmpty())
            text += fatigue.note + QLatin1Char('\n');
    }
    return text;
}

} // namespace sare::cli
