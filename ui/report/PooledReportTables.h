#pragma once
// A pooled study report's own tables (docs/reports.md, "Pooled reports"), as text from the
// PooledTrialResult (core/report), for the PDF and the Reports screen alike: the per-subject E
// table with the site as its first column, the per-site breakdown (each site's n and its E
// measures' mean ± SD with the 95 % CI, then every site pooled), and the title block's rows
// naming the study, its sites and sessions, and the sessions left out.

#include "core/report/PooledTrialResult.h"
#include "ui/report/ReportTables.h"

#include <QCoreApplication>
#include <QStringList>

namespace sare::report {

// What a pooled report says of where its numbers came from, beside the result.
struct PooledReportSource {
    QString study;
    QStringList sitesAsked;      // empty: every site
    QStringList skippedSessions; // one line each (study::skippedSessionText)
};

class PooledReportText {
    Q_DECLARE_TR_FUNCTIONS(PooledReportText)
public:
    static ReportTable subjectTable(const PooledTrialResult &pooled);
    static ReportTable siteTable(const PooledTrialResult &pooled);
    static QList<QStringList> titleRows(const PooledTrialResult &pooled, const PooledReportSource &source);
    // "6.7 ± 4.0 %" over "(CI 1.2 to 12.1 %)"; a dash without the measure.
    static QString measureCell(const emg::MeasureResult &m);
};

} // namespace sare::report
