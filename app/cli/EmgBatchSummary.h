#pragma once
// A batch `sare emg summary` (docs/reports.md, "Batch summary"): files on up
// to `jobs` threads, at most `jobs` recordings in memory at once; a file's
// channels use the threads other files leave idle. Rows go to stdout in input
// order as soon as a file and all before it are done; progress, skipped
// channels, missing MDF/MNF (CSV rows) and failures go to stderr as each file
// finishes. A failed file is
// reported and the others go on.

#include "app/cli/EmgFileSummary.h"

#include <QString>
#include <QStringList>

namespace sare::cli {

class EmgBatchSummary {
public:
    // `fatigue` (JSON lines only): each channel's trend of MDF and MNF.
    EmgBatchSummary(const EmgFileSummariser &summariser, int jobs, bool json, bool fatigue);

    // `earlierFailures`: inputs already reported as failed (e.g. an empty
    // directory). Returns ExitOk, or ExitFailure when any input failed.
    int run(const QStringList &files, int earlierFailures);

private:
    const EmgFileSummariser &m_summariser;
    int m_jobs;
    bool m_json;
    bool m_fatigue;
};

} // namespace sare::cli
