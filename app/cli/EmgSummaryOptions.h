#pragma once
// `sare emg summary`'s options other than the inputs and the output form:
// how a recording is read, which channels, the pipeline and the lift
// segmentation; shared by the single-file and the batch runs.

#include "app/cli/CommandLine.h"

#include "core/emg/EmgPipelineSettings.h"
#include "core/emg/LiftSegmenter.h"
#include "core/storage/ImportOptions.h"

#include <QString>
#include <QStringList>

namespace sare::cli {

struct EmgSummaryOptions {
    storage::ImportOptions import;
    emg::EmgPipelineSettings pipeline;
    emg::OnsetSettings onset;
    emg::StrainSegmentationSettings strain;
    QString strainChannelName; // empty: each channel's own envelope bursts
    QStringList channelNames;  // empty: the channels labelled EMG, else all but the strain one
};

// The value options these read, for CommandLine.
QStringList emgSummaryValueOptions();
// Throws UsageError naming the option.
EmgSummaryOptions parseEmgSummaryOptions(const CommandLine &cl);

} // namespace sare::cli
