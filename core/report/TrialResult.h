#pragma once
// The result of a trial (DESIGN §9): per lift, per scenario run and per
// subject the peak EMG and iEMG from the EMG engine of `sare emg summary`
// (core/emg/EmgLiftAnalysis), the assist efficiency E (paper eq. 9) for peak
// and iEMG, loaded and unloaded, and across subjects mean +- SD, the 95 % CI
// (Student's t) and paired t-tests of assisted against unassisted amplitudes
// where n >= 2, with every excluded lift or subject and why. The one model
// that the JSON and CSV writers (and later the PDF and the GUI tables) print,
// so their numbers cannot disagree; plain values, so it can be stored as it is.

#include "core/emg/AmplitudeNormalisation.h"
#include "core/emg/Efficiency.h"
#include "core/emg/EmgPipelineSettings.h"
#include "core/emg/FatigueTrend.h"
#include "core/emg/GroupEfficiency.h"
#include "core/emg/LiftPhaseEfficiency.h"
#include "core/emg/SampleStatistics.h"
#include "core/emg/SpectralFatigue.h"
#include "core/report/FatigueComparison.h"
#include "core/trial/TrialScenario.h"

#include <QString>
#include <QStringList>

#include <optional>
#include <vector>

namespace sare::report {

struct LiftResult {
    int index = 0;       // the runner's lift number within its run
    double startS = 0.0; // recording time
    double endS = 0.0;
    // Normalised amplitudes of this lift; absent when the lift lies outside the EMG.
    std::optional<double> peak;
    std::optional<double> iemg;
    bool included = true;
    QString exclusion; // why not included
    // From the run's suit channels (docs/reports.md, "Per-lift analyses"); empty / absent without them.
    QStringList flags; // LiftQuality::flags(): reported, never a reason to exclude
    std::optional<double> msamForceAtPeakN;
    // Spectral fatigue indices of the lift's band-passed EMG, in Hz (never normalised; docs/reports.md,
    // "Fatigue"); absent with the reason in spectralUnavailable (empty without the spectral stage).
    std::optional<double> mdfHz;
    std::optional<double> mnfHz;
    QString spectralUnavailable;
};

struct ScenarioResult {
    trial::TrialScenario scenario = trial::TrialScenario::UnloadedUnassisted;
    int attempt = 1;
    QString recording;
    QString channel; // EMG channel name
    std::vector<LiftResult> lifts;
    int includedLifts = 0;
    // Across the included lifts (normalised): the scenario's amplitude is the mean.
    std::optional<emg::SampleSummary> peak;
    std::optional<emg::SampleSummary> iemg;
    std::vector<double> cycleMean; // envelope over the normalised lift cycle (Fig. 7a); empty without lifts
    std::vector<double> cycleSd;   // empty with fewer than 2 lifts
    QString error;                 // the analysis failed on this run (then no amplitudes)
    // Phases, strain bins, flags over the included lifts (normalised as peak and iEMG);
    // absent when the run's recording has no suit channels.
    std::optional<emg::ScenarioLiftDetail> detail;
    // MDF and MNF over the included lifts that have them, by lift number and by time; absent
    // without the spectral stage (an older result) or when the analysis failed.
    std::optional<emg::FatigueTrend> fatigue;
};

struct SubjectResult {
    QString subject;
    int subjectNumber = 0;
    double normalisationReference = 1.0; // the subject's MVC amplitude, 1 without normalisation
    std::vector<ScenarioResult> scenarios;
    // Eq. 9 per load condition, when both its assisted and unassisted runs have lifts.
    std::optional<emg::EfficiencyPair> loaded;
    std::optional<emg::EfficiencyPair> unloaded;
    bool inGroup = false; // both conditions present: counted in the group statistics
    // Eq. 9 per lift phase and strain bin, when both runs of the condition have a detail.
    std::optional<emg::PhaseEfficiency> phaseLoaded;
    std::optional<emg::PhaseEfficiency> phaseUnloaded;
};

struct Exclusion {
    QString subject;
    std::optional<trial::TrialScenario> scenario;
    int lift = 0; // 0: the whole scenario run or subject
    QString reason;
};

struct GroupResult {
    std::vector<QString> subjects; // those in the group statistics
    emg::MeasureResult peakLoaded;
    emg::MeasureResult peakUnloaded;
    emg::MeasureResult iemgLoaded;
    emg::MeasureResult iemgUnloaded;
    // Over the group's subjects that have them; absent when none has.
    std::optional<emg::GroupPhaseEfficiency> phaseLoaded;
    std::optional<emg::GroupPhaseEfficiency> phaseUnloaded;
    // MDF and MNF slopes, assisted against unassisted (FatigueComparison.h); absent when no
    // subject in the group has a fatigue trend (a result made without the spectral stage).
    std::optional<FatigueComparison> fatigueLoaded;
    std::optional<FatigueComparison> fatigueUnloaded;
};

// The studio database's audit trail head when the result was made (docs/architecture.md, "Audit
// trail"), so `sare db verify --against results.json` can tell a trail truncated below it.
struct AuditHeadMark {
    QString databaseId;
    qint64 seq = 0;
    QString mac; // hex
};

struct TrialResult {
    QString protocol;
    emg::NormalisationMethod normalisation = emg::NormalisationMethod::None;
    emg::EmgPipelineSettings pipeline;
    // The spectral fatigue stage's settings; absent when the result was made without it.
    std::optional<emg::SpectralFatigueSettings> spectral;
    double confidenceLevel = 0.95;
    std::vector<SubjectResult> subjects;
    std::optional<GroupResult> group; // absent when no subject has both conditions
    std::vector<Exclusion> exclusions;
    std::optional<AuditHeadMark> auditHead; // none: made without a studio database

    const SubjectResult *subject(const QString &code) const;
};

const ScenarioResult *findScenario(const SubjectResult &subject, trial::TrialScenario scenario);

} // namespace sare::report
