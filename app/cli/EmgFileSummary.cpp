#include "app/cli/EmgFileSummary.h"

#include "app/cli/EmgLiftDetailOutput.h"

#include "core/emg/ParallelChannelAnalysis.h"
#include "core/report/RecordedSuitTraces.h"
#include "core/storage/ImportError.h"
#include "core/storage/RecordingReader.h"

#include <QStringList>

#include <optional>

namespace sare::cli {

EmgFileSummariser::EmgFileSummariser(const EmgSummaryOptions &options)
    : m_options(options), m_analysis(options.pipeline, emg::LiftSegmenter(options.strain, options.onset))
{
    m_analysis.setSpectralFatigue(options.spectral);
}

EmgFileSummary EmgFileSummariser::summarise(const QString &path, std::size_t threads) const
{
    try {
        return analyse(path, threads);
    } catch (const EmgSummaryFailure &) {
        throw;
    } catch (const storage::ImportError &e) {
        throw EmgSummaryFailure(e.text());
    } catch (const std::exception &e) {
        throw EmgSummaryFailure(QString::fromUtf8(e.what()));
    }
}

EmgFileSummary EmgFileSummariser::analyse(const QString &path, std::size_t threads) const
{
    EmgFileSummary s;
    s.recording = storage::RecordingReader(m_options.import).read(path);
    storage::Recording &recording = s.recording;

    s.phaseStrain = phaseStrainChannel(m_options.strainChannelName, m_options.strain.polarity);
    s.traces = report::recordedSuitTraces(recording, s.phaseStrain);
    emg::EmgLiftAnalysis analysis = m_analysis;
    analysis.setLiftDetail(&m_detail, &s.traces);

    std::optional<std::vector<emg::LiftWindow>> sharedLifts;
    const storage::Channel *strainChannel = nullptr;
    if (!m_options.strainChannelName.isEmpty()) {
        strainChannel = &storage::RecordingReader::requireChannel(recording, m_options.strainChannelName);
        s.strainChannel = strainChannel->name;
        try {
            sharedLifts = analysis.segmenter().fromStrain(strainChannel->samples, strainChannel->sampleRateHz,
                                                          strainChannel->startOffsetS);
        } catch (const std::invalid_argument &e) {
            throw EmgSummaryFailure(QStringLiteral("%1: strain channel '%2': %3")
                                        .arg(path, strainChannel->name, QString::fromUtf8(e.what())));
        }
    }

    // Which channels run through the pipeline: the named ones, else those
    // labelled EMG (the suit's own recordings), else all but the strain;
    // the ones that cannot take the filters are listed with the reason.
    std::optional<std::vector<std::size_t>> requested;
    if (!m_options.channelNames.isEmpty()) {
        requested.emplace();
        for (const QString &name : m_options.channelNames)
            requested->push_back(std::size_t(&storage::RecordingReader::requireChannel(recording, name) -
                                             recording.channels.data()));
    }
    std::optional<std::size_t> strainIndex;
    if (strainChannel)
        strainIndex = std::size_t(strainChannel - recording.channels.data());
    std::vector<emg::EmgChannelCandidate> candidates;
    for (const storage::Channel &c : recording.channels)
        candidates.push_back({c.name, c.sampleRateHz, c.samples.size(), c.gapSamples});
    s.selection = emg::selectEmgChannels(candidates, m_options.pipeline, requested, strainIndex);
    if (s.selection.selected.empty()) {
        QStringList reasons;
        for (const emg::SkippedChannel &k : s.selection.skipped)
            reasons << QStringLiteral("'%1': %2").arg(k.name, k.reason);
        throw EmgSummaryFailure(QStringLiteral("%1: no channel can be summarised%2%3")
                                    .arg(path, reasons.isEmpty() ? QString() : QStringLiteral("; "),
                                         reasons.join(QStringLiteral("; "))));
    }

    // Not const: the analysis overwrites the EMG channels' samples with
    // their rectified signal instead of allocating three more copies.
    std::vector<emg::EmgChannelBuffer> inputs;
    for (std::size_t i : s.selection.selected) {
        storage::Channel &c = recording.channels[i];
        inputs.push_back({c.samples, c.sampleRateHz, c.startOffsetS});
    }
    try {
        s.results = emg::analyseInPlaceOnThreads(analysis, inputs, sharedLifts, threads);
    } catch (const emg::EmgChannelError &e) {
        const storage::Channel &c = recording.channels[s.selection.selected.at(e.channel())];
        throw EmgSummaryFailure(
            QStringLiteral("%1: channel '%2': %3").arg(path, c.name, QString::fromUtf8(e.what())));
    }
    return s;
}

} // namespace sare::cli
