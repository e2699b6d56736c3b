#pragma once
// `sare emg summary`'s spectral fatigue output (docs/reports.md, "Spectral
// fatigue indices"; issue 24): MDF and MNF per channel and per lift as JSON
// fields and text, the reasons when they are absent (naming the channel and
// the lift, never a 0), and the trend over the lifts (--fatigue).

#include "core/emg/EmgLiftAnalysis.h"

#include <QJsonObject>
#include <QJsonValue>
#include <QString>
#include <QStringList>

namespace sare::cli {

// "channel LES-left", "lift 3 of channel LES-left": the subjects of SpectralProblem::describe().
QString spectralChannelSubject(const QString &channel);
QString spectralLiftSubject(std::size_t liftIndex, const QString &channel);

// mdf_hz, mnf_hz and spectral_problem (null when the indices are there);
// nothing when the spectral stage was off.
void insertSpectralJson(QJsonObject &object, const std::optional<emg::SpectralOutcome> &outcome,
                        const QString &subject);
// The "fatigue" object of a channel; null without lifts.
QJsonValue fatigueJson(const std::optional<emg::FatigueTrend> &trend);

// " MDF 87.1 Hz  MNF 95.3 Hz" (or "MDF -  MNF -"); empty when the stage was off.
QString spectralChannelText(const std::optional<emg::SpectralOutcome> &outcome);
// One number for a lift table's cell: MDF or MNF in Hz, "-" when absent.
QString spectralCell(const std::optional<emg::SpectralOutcome> &outcome, bool median);
// The --fatigue paragraph of a channel.
QString fatigueText(const emg::ChannelLiftAnalysis &analysis);
// Why a channel or its lifts have no indices, one sentence each. A lift
// whose reason is the channel's own (its rate, its band) is not repeated.
QStringList spectralProblems(const QString &channel, const emg::ChannelLiftAnalysis &analysis);

} // namespace sare::cli
