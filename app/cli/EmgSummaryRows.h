#pragma once
// A batch `sare emg summary`'s stdout: one row per file and channel, as CSV
// (a header, then rows with every double in the shortest text that reads back
// as the same double) or as JSON lines (the single-file --json's channel
// object plus "file"). docs/reports.md, "Batch summary".

#include "app/cli/EmgFileSummary.h"

#include <QByteArray>
#include <QString>

namespace sare::cli {

QByteArray emgSummaryCsvHeader();
// One line per summarised channel of `summary`, each ending in '\n'.
QByteArray emgSummaryCsvRows(const QString &file, const EmgFileSummary &summary);
// `fatigue`: each line's channel object has the trend of MDF and MNF (--fatigue).
QByteArray emgSummaryJsonLines(const QString &file, const EmgFileSummary &summary, bool fatigue);

} // namespace sare::cli
