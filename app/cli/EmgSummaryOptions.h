#pragma once
// `sare emg summary`'s options other than the inputs and the output form:
// how a recording is read, which channels, the pipeline, the lift
// segmentation and the spectral fatigue indices; shared by the single-file
// and the batch runs.

#include "app/cli/CommandLine.h"

#include "core/emg/EmgPipelineSettings.h"
#include "core/emg/LiftSegmenter.h"
#include "core/emg/SpectralFatigue.h"
#include "core/storage/ImportOptions.h"

#include <QString>
#include <QStringList>

#include <optional>

namespace sare::cli {

struct EmgSummaryOptions {
    storage::ImportOptions import;
    emg::EmgPipelineSettings pipeline;
    emg::OnsetSettings onset;
    emg::StrainSegmentationSettings strain;
    QString strainChannelName; // empty: each channel's own envelope bursts
    QStringList channelNames;  // empty: the channels labelled EMG, else all but the strain one
    // MDF and MNF per channel and lift (issue 24); nullopt with --no-spectral.
    // The band defaults to the band-pass's: outside it the filter left no EMG.
    std::optional<emg::SpectralFatigueSettings> spectral;
};

// The value options and the flags these read, for CommandLine.
QStringList emgSummaryValueOptions();
QStringList emgSummaryFlags();
// Throws UsageError naming the option.
EmgSummaryOptions parseEmgSummaryOptions(const CommandLine &cl);

} // namespace sare::cli
