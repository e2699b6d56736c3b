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
QByteArray emgSummaryJsonLines(const QString &file, const EmgFileSummary &summary);

} // namespace sare::cli
