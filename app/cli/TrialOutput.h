#pragma once
// What `sare trial run` and `sare trial resume` both print and write: the
// efficiency table beside the paper's, the result files, the progress on stderr.

#include "core/report/ReportProvenance.h"
#include "core/report/TrialResult.h"
#include "core/trial/TrialRecord.h"

#include <QByteArray>
#include <QString>

namespace sare::cli {

// E per subject, the group's mean ± SD and the paper's N=3 row, one line each.
QString trialResultTable(const report::TrialResult &result);

// Through SafeOutputFile: complete or not there.
void writeTrialFile(const QString &path, const QByteArray &bytes, bool force);

// DIR/report.pdf through ui/report's renderer, as `sare report` prints it (needs
// the QGuiApplication main() makes for `sare trial`); `source` is named on its
// page. Returns the path written, or an empty string when this sare was built
// without the report (SARE_BUILD_GUI=OFF).
QString writeTrialReport(const report::TrialResult &result, const QString &dir, const QString &source,
                         bool force, const report::ReportProvenance &provenance = {});

// The title block's provenance of trials run without a studio database: their subjects, the
// operator, when the batch started and each repeated run with its reason.
report::ReportProvenance provenanceOfRecords(const std::vector<trial::TrialRecord> &records,
                                             const QString &operatorName, const QDateTime &started);

// A bar redrawn in place on a terminal; plain lines, one per scenario run, otherwise.
class TrialProgress {
public:
    explicit TrialProgress(int totalRuns);
    void operator()(const QString &line);

private:
    int m_totalRuns = 0;
    int m_runsDone = 0;
    bool m_terminal = false;
};

} // namespace sare::cli
