#pragma once
// `sare emg summary`'s output for one recording: the JSON object of --json
// and the text table, each channel's JSON object also being a batch's JSON
// line (app/cli/EmgSummaryRows.h).

#include "app/cli/EmgFileSummary.h"

#include <QJsonObject>
#include <QString>
#include <QStringList>

namespace sare::cli {

// One channel's object: name, unit, fs_hz, samples, peak, iemg, mdf_hz, mnf_hz,
// lifts[], statistics...; `fatigue` adds the trend of MDF and MNF (--fatigue).
QJsonObject channelJson(const storage::Channel &channel, const emg::ChannelLiftAnalysis &analysis,
                        bool fatigue);
// The whole --json object of one file.
QJsonObject fileSummaryJson(const QString &input, const EmgFileSummary &summary,
                            const EmgFileSummariser &summariser, bool fatigue);
// The text form of one file.
QString fileSummaryText(const QString &input, const EmgFileSummary &summary,
                        const EmgFileSummariser &summariser, bool fatigue);
// Why channels or lifts of the file have no MDF/MNF, one sentence each (for stderr).
QStringList fileSpectralProblems(const EmgFileSummary &summary);

} // namespace sare::cli
