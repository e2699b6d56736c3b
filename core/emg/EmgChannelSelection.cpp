#include "core/emg/EmgChannelSelection.h"

#include "core/emg/EmgPipeline.h"

#include <QRegularExpression>
#include <algorithm>
#include <stdexcept>

namespace sare::emg {

namespace {

// Why the pipeline cannot run on this channel; nullopt when it can.
std::optional<QString> unfitReason(const EmgChannelCandidate &c, const EmgPipelineSettings &settings)
{
    std::size_t minimum = 0;
    try {
        minimum = EmgPipeline(settings, c.sampleRateHz).minimumSamples();
    } catch (const std::invalid_argument &e) {
        return QStringLiteral("sampled at %1 Hz: %2").arg(c.sampleRateHz).arg(QString::fromUtf8(e.what()));
    }
    if (c.samples < minimum)
        return QStringLiteral("%1 samples; the filters need at least %2").arg(c.samples).arg(minimum);
    if (c.gapSamples > 0)
        return QStringLiteral("%1 empty or NaN samples; the filters need a gap-free signal")
            .arg(c.gapSamples);
    return std::nullopt;
}

} // namespace

bool isEmgLabel(const QString &label)
{
    static const QRegularExpression emg(QStringLiteral("(^|[^a-z])s?emg([^a-z]|$)"),
                                        QRegularExpression::CaseInsensitiveOption);
    return emg.match(label).hasMatch();
}

EmgChannelSelection selectEmgChannels(const std::vector<EmgChannelCandidate> &channels,
                                      const EmgPipelineSettings &settings,
                                      const std::optional<std::vector<std::size_t>> &requested,
                                      std::optional<std::size_t> strainIndex)
{
    std::vector<std::size_t> candidates;
    if (requested) {
        for (const std::size_t i : *requested) { // a channel named twice is analysed once
            if (std::find(candidates.begin(), candidates.end(), i) == candidates.end())
                candidates.push_back(i);
        }
    } else {
        for (std::size_t i = 0; i < channels.size(); ++i) {
            if (i != strainIndex)
                candidates.push_back(i);
        }
    }
    EmgChannelSelection out;
    const bool byLabel = !requested && std::any_of(candidates.begin(), candidates.end(), [&](std::size_t i) {
        return isEmgLabel(channels[i].name);
    });
    for (const std::size_t i : candidates) {
        const EmgChannelCandidate &c = channels.at(i);
        std::optional<QString> reason;
        if (byLabel && !isEmgLabel(c.name))
            reason = QStringLiteral("not EMG: its label does not name EMG (select it by name to analyse it)");
        else
            reason = unfitReason(c, settings);
        if (reason)
            out.skipped.push_back({i, c.name, *reason});
        else
            out.selected.push_back(i);
    }
    return out;
}

} // namespace sare::emg
