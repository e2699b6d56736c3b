#pragma once
// Builds a TrialResult from each subject's scenario runs: the EMG channel of
// the run's recording and the lifts the runner counted (core/trial), measured
// with core/emg/EmgLiftAnalysis (FastEmgPipeline, the engine of `sare emg
// summary`), normalised by the subject's one reference, compared by eq. 9 and
// summarised across subjects by core/emg/GroupEfficiency.

#include "core/emg/LiftWindow.h"
#include "core/emg/SuitTraces.h"
#include "core/report/TrialResult.h"
#include "core/trial/TrialRecord.h"

#include <span>

namespace sare::report {

struct LiftInput {
    int index = 0;
    emg::LiftWindow window; // recording time
    bool valid = true;
    QString invalidReason;
};

struct ScenarioRunInput {
    trial::TrialScenario scenario = trial::TrialScenario::UnloadedUnassisted;
    int attempt = 1;
    QString recording;
    QString channel;
    std::vector<double> emg; // raw EMG of the run's recording
    double emgRateHz = 0.0;
    double emgStartS = 0.0; // recording time of the first EMG sample (an alignment offset)
    std::vector<LiftInput> lifts;
    // The run recording's suit channels (RecordedSuitTraces.h): with them each lift gets its
    // phases, strain bins, MSAM force at the EMG peak and quality flags (docs/reports.md).
    std::optional<emg::SuitTraces> suit;
};

struct SubjectInput {
    QString subject;
    int subjectNumber = 0;
    std::optional<double> mvcReference; // needed when the protocol normalises by MVC
    std::vector<ScenarioRunInput> runs; // one per scenario (the runs that count)
};

// Every lift the runner counted in a run, valid or not, in the run's recording time.
std::vector<LiftInput> liftInputsOf(const trial::ScenarioRun &run);

class TrialResultBuilder {
public:
    TrialResultBuilder(const QString &protocol, emg::NormalisationMethod normalisation,
                       const emg::EmgPipelineSettings &pipeline = {}, double confidenceLevel = 0.95);

    // Never throws for bad data: a run or subject that cannot be analysed is
    // reported in the result's exclusions. Throws std::invalid_argument for a
    // duplicate subject code or a subject listing a scenario twice.
    TrialResult build(std::span<const SubjectInput> subjects) const;

private:
    SubjectResult buildSubject(const SubjectInput &input, std::vector<Exclusion> &exclusions) const;
    ScenarioResult buildScenario(const SubjectInput &subject, const ScenarioRunInput &run,
                                 const emg::SubjectNormalisation &norm,
                                 std::vector<Exclusion> &exclusions) const;

    QString m_protocol;
    emg::NormalisationMethod m_normalisation;
    emg::EmgPipelineSettings m_pipeline;
    double m_confidenceLevel;
    // MDF/MNF per lift and their trend (docs/reports.md, "Fatigue"): always on, default settings.
    emg::SpectralFatigueSettings m_spectral;
};

} // namespace sare::report
