#include "app/cli/EfficiencyText.h"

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
    return text;
}

} // namespace sare::cli
