#pragma once
// The assist efficiency report of a trial as a PDF (issue 11, DESIGN §9):
// QPdfWriter + QPainter, vector, fonts embedded, A4 or Letter. Title block,
// the group E table (eq. 9: mean +- SD, CI, paired t-test, n) with the
// paper's values for reference, the bar chart of E, the per-subject and
// scenario tables, the envelope over the lift cycle per scenario (or the
// per-lift amplitudes when the result has no envelopes), the fatigue section
// (MDF per lift, slopes, paired comparison), the exclusions and
// the analysis settings. Every number comes from the TrialResult through
// ReportText, as on the Reports screen. Needs a QGuiApplication (fonts).

#include "core/report/PooledTrialResult.h"
#include "core/report/ReportProvenance.h"
#include "core/report/TrialResult.h"
#include "ui/report/PooledReportTables.h"

#include <QByteArray>
#include <QDateTime>
#include <QPageSize>
#include <QString>

namespace sare::report {

struct ReportContext {
    QString softwareVersion; // "0.1.0 (commit abc1234)"
    QString source;          // where the result was read from (a path), may be empty
    QDateTime generated = QDateTime::currentDateTime();
    QPageSize::PageSizeId pageSize = QPageSize::A4;
    // The trials' date, operator, worker, parameter set and repeated runs (title block).
    ReportProvenance provenance;
    // A pooled study report (docs/reports.md, "Pooled reports"): the result rendered is
    // pooled->pooled; the title names the study and its sessions, the per-subject table gets the
    // site as a column and the per-site breakdown follows it. Not owned.
    const PooledTrialResult *pooled = nullptr;
    PooledReportSource pooledSource;
};

struct RenderedReport {
    QByteArray pdf;
    int pages = 0;
};

// Throws std::runtime_error when there is no QGuiApplication.
RenderedReport renderEfficiencyReport(const TrialResult &result, const ReportContext &context);

} // namespace sare::report
