#pragma once
// One recording through `sare emg summary`'s analysis: read it, choose the
// EMG channels, cut the lifts (from a strain channel or each envelope) and
// measure them. The single-file output and every row of a batch come from it.

#include "app/cli/EmgSummaryOptions.h"

#include "core/emg/EmgChannelSelection.h"
#include "core/emg/EmgLiftAnalysis.h"
#include "core/emg/LiftDetail.h"
#include "core/emg/SuitTraces.h"
#include "core/storage/Recording.h"

#include <QString>
#include <cstddef>
#include <stdexcept>
#include <vector>

namespace sare::cli {

struct EmgFileSummary {
    // The EMG channels' samples hold their rectified signal after the analysis.
    storage::Recording recording;
    emg::SuitTraces traces;
    QString phaseStrain;   // as phaseStrainChannel() chose it
    QString strainChannel; // the --strain-channel's name in the file; empty without one
    emg::EmgChannelSelection selection;
    std::vector<emg::ChannelLiftAnalysis> results; // one per selection.selected, in its order

    const storage::Channel &channel(std::size_t k) const { return recording.channels[selection.selected[k]]; }
};

// A recording that cannot be summarised; the message names the file and why.
class EmgSummaryFailure : public std::runtime_error {
public:
    explicit EmgSummaryFailure(const QString &message) : std::runtime_error(message.toStdString()) {}
    QString message() const { return QString::fromStdString(what()); }
};

class EmgFileSummariser {
public:
    // Throws std::invalid_argument for segmentation settings that cannot work.
    explicit EmgFileSummariser(const EmgSummaryOptions &options);

    // `threads` (>= 1): how many threads may analyse this file's channels at once.
    // Throws EmgSummaryFailure.
    EmgFileSummary summarise(const QString &path, std::size_t threads = 1) const;

    const EmgSummaryOptions &options() const { return m_options; }
    const emg::LiftDetailAnalysis &liftDetail() const { return m_detail; }

private:
    EmgFileSummary analyse(const QString &path, std::size_t threads) const;

    EmgSummaryOptions m_options;
    emg::EmgLiftAnalysis m_analysis;
    emg::LiftDetailAnalysis m_detail;
};

} // namespace sare::cli
