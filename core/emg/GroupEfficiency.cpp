#include "core/emg/GroupEfficiency.h"

#include <functional>
#include <stdexcept>

namespace sare::emg {

namespace {

MeasureResult measure(std::span<const SubjectTrials> subjects, const std::vector<double> &efficiencies,
                      const std::function<double(const TrialAmplitude &)> &amplitude, bool loaded,
                      double confidenceLevel)
{
    MeasureResult r;
    r.efficiency = summarise(efficiencies, confidenceLevel);
    if (subjects.size() >= 2) {
        std::vector<double> assisted, unassisted;
        for (const SubjectTrials &s : subjects) {
            const AssistComparison &c = loaded ? s.loaded : s.unloaded;
            assisted.push_back(amplitude(c.assisted()));
            unassisted.push_back(amplitude(c.unassisted()));
        }
        r.tTest = pairedTTest(assisted, unassisted);
    }
    return r;
}

} // namespace

GroupEfficiency groupEfficiency(std::span<const SubjectTrials> subjects, double confidenceLevel)
{
    if (subjects.empty())
        throw std::invalid_argument("group efficiency: no subjects");
    GroupEfficiency g;
    std::vector<double> peakLoaded, peakUnloaded, iemgLoaded, iemgUnloaded;
    for (const SubjectTrials &s : subjects) {
        try {
            g.perSubject.push_back(subjectEfficiency(s.unloaded, s.loaded));
        } catch (const std::invalid_argument &e) {
            throw std::invalid_argument("subject " + s.subject.toStdString() + ": " + e.what());
        }
        peakLoaded.push_back(g.perSubject.back().loaded.peak);
        peakUnloaded.push_back(g.perSubject.back().unloaded.peak);
        iemgLoaded.push_back(g.perSubject.back().loaded.iemg);
        iemgUnloaded.push_back(g.perSubject.back().unloaded.iemg);
    }
    const auto peak = [](const TrialAmplitude &t) { return t.peak; };
    const auto iemg = [](const TrialAmplitude &t) { return t.iemg; };
    g.peakLoaded = measure(subjects, peakLoaded, peak, true, confidenceLevel);
    g.peakUnloaded = measure(subjects, peakUnloaded, peak, false, confidenceLevel);
    g.iemgLoaded = measure(subjects, iemgLoaded, iemg, true, confidenceLevel);
    g.iemgUnloaded = measure(subjects, iemgUnloaded, iemg, false, confidenceLevel);
    return g;
}

} // namespace sare::emg
