#pragma once
// `sare emg summary`'s output for one recording: the JSON object of --json
// and the text table, each channel's JSON object also being a batch's JSON
// line (app/cli/EmgSummaryRows.h).

#include "app/cli/EmgFileSummary.h"

#include <QJsonObject>
#include <QString>

namespace sare::cli {

// One channel's object: name, unit, fs_hz, samples, peak, iemg, lifts[], statistics...
QJsonObject channelJson(const storage::Channel &channel, const emg::ChannelLiftAnalysis &analysis);
// The whole --json object of one file.
QJsonObject fileSummaryJson(const QString &input, const EmgFileSummary &summary,
                            const EmgFileSummariser &summariser);
// The text form of one file.
QString fileSummaryText(const QString &input, const EmgFileSummary &summary,
                        const EmgFileSummariser &summariser);

} // namespace sare::cli
