#include "core/report/TrialResultBuilder.h"

#include "core/emg/EmgLiftAnalysis.h"
#include "core/report/TrialGroupStatistics.h"

#include <QSet>

#include <map>

namespace sare::report {

namespace {

using trial::TrialScenario;

QString seconds(double s)
{
    return QString::number(s, 'f', 3);
}

// Unnormalised mean peak and iEMG of a run's included lifts.
struct RawAmplitude {
    bool present = false;
    emg::TrialAmplitude amplitude;
};

std::optional<emg::AssistComparison> comparisonOf(const std::map<TrialScenario, RawAmplitude> &raw,
                                                  const emg::SubjectNormalisation &norm,
                                                  TrialScenario assisted, TrialScenario unassisted)
{
    const auto a = raw.find(assisted);
    const auto u = raw.find(unassisted);
    if (a == raw.end() || u == raw.end() || !a->second.present || !u->second.present)
        return std::nullopt;
    return norm.compare(a->second.amplitude, u->second.amplitude);
}

// The run's phase and bin amplitudes on the scale of its peak and iEMG.
emg::ScenarioLiftDetail normalisedDetail(emg::ScenarioLiftDetail d, const emg::SubjectNormalisation &norm)
{
    if (d.phaseMean)
        for (emg::PhaseAmplitude &p : *d.phaseMean)
            p = {norm.apply(p.peak), norm.apply(p.iemg)};
    if (d.strainBins)
        for (emg::StrainBinMeasure &b : *d.strainBins)
            b.iemg = norm.apply(b.iemg);
    return d;
}

std::optional<emg::PhaseEfficiency> phaseEfficiencyOf(const SubjectResult &s, TrialScenario assisted,
                                                      TrialScenario unassisted)
{
    const ScenarioResult *a = findScenario(s, assisted);
    const ScenarioResult *u = findScenario(s, unassisted);
    if (!a || !u || !a->detail || !u->detail)
        return std::nullopt;
    return emg::phaseEfficiency(*a->detail, *u->detail);
}

// A lift's MDF and MNF, or the analysis' reason why not ("lift 3: 0.18 s, shorter than ...").
void recordSpectral(LiftResult &lr, const std::optional<emg::SpectralOutcome> &spectral)
{
    if (spectral && spectral->ok()) {
        lr.mdfHz = spectral->indices->mdfHz;
        lr.mnfHz = spectral->indices->mnfHz;
    } else if (spectral && spectral->problem) {
        lr.spectralUnavailable =
            QString::fromStdString(spectral->problem->describe("lift " + std::to_string(lr.index)));
    }
}

// The run's trend over its included lifts only (docs/reports.md, "Fatigue"): the analysis' own
// trend covers every measured window, excluded lifts too. Lifts by the runner's number.
emg::FatigueTrend fatigueTrendOfIncluded(const std::vector<LiftResult> &lifts, double level)
{
    std::vector<emg::FatiguePoint> points;
    for (const LiftResult &l : lifts)
        if (l.included && l.mdfHz && l.mnfHz)
            points.push_back({double(l.index), 0.5 * (l.startS + l.endS), *l.mdfHz, *l.mnfHz});
    return emg::fatigueTrendOf(std::move(points), level);
}

} // namespace

std::vector<LiftInput> liftInputsOf(const trial::ScenarioRun &run)
{
    std::vector<LiftInput> out;
    for (const trial::CountedLift &l : run.lifts)
        out.push_back({l.index,
                       {l.startS - run.recordingStartS, l.endS - run.recordingStartS},
                       l.valid,
                       l.invalidReason});
    return out;
}

const SubjectResult *TrialResult::subject(const QString &code) const
{
    for (const SubjectResult &s : subjects)
        if (s.subject == code)
            return &s;
    return nullptr;
}

const ScenarioResult *findScenario(const SubjectResult &subject, trial::TrialScenario scenario)
{
    for (const ScenarioResult &s : subject.scenarios)
        if (s.scenario == scenario)
            return &s;
    return nullptr;
}

TrialResultBuilder::TrialResultBuilder(const QString &protocol, emg::NormalisationMethod normalisation,
                                       const emg::EmgPipelineSettings &pipeline, double confidenceLevel)
    : m_protocol(protocol), m_normalisation(normalisation), m_pipeline(pipeline),
      m_confidenceLevel(confidenceLevel)
{
    emg::studentTCritical(confidenceLevel, 1.0); // validates the level
}

ScenarioResult TrialResultBuilder::buildScenario(const SubjectInput &subject, const ScenarioRunInput &run,
                                                 const emg::SubjectNormalisation &norm,
                                                 std::vector<Exclusion> &exclusions) const
{
    ScenarioResult r;
    r.scenario = run.scenario;
    r.attempt = run.attempt;
    r.recording = run.recording;
    r.channel = run.channel;
    const auto exclude = [&](int lift, const QString &reason) {
        exclusions.push_back({subject.subject, run.scenario, lift, reason});
    };

    const double emgEndS =
        run.emgRateHz > 0.0 ? run.emgStartS + double(run.emg.size()) / run.emgRateHz : run.emgStartS;
    std::vector<emg::LiftWindow> windows; // the lifts inside the EMG, measured
    std::vector<std::size_t> measuredLift;
    for (const LiftInput &l : run.lifts) {
        LiftResult lr;
        lr.index = l.index;
        lr.startS = l.window.startS;
        lr.endS = l.window.endS;
        lr.included = l.valid;
        if (!l.valid)
            lr.exclusion = QStringLiteral("marked invalid: %1").arg(l.invalidReason);
        if (l.window.startS < run.emgStartS || l.window.endS > emgEndS) {
            lr.included = false;
            lr.exclusion = QStringLiteral("outside the EMG recording (%1 s to %2 s)")
                               .arg(seconds(run.emgStartS), seconds(emgEndS));
        } else {
            windows.push_back(l.window);
            measuredLift.push_back(r.lifts.size());
        }
        if (!lr.included)
            exclude(l.index, lr.exclusion);
        r.lifts.push_back(lr);
    }

    std::vector<double> peaks, iemgs;
    std::vector<std::vector<double>> cycles;
    if (!windows.empty()) {
        try {
            emg::EmgLiftAnalysis analysis(m_pipeline, emg::LiftSegmenter{}, m_confidenceLevel);
            analysis.setStages(emg::EmgStages::liftsOnly());
            analysis.setSpectralFatigue(m_spectral);
            const emg::LiftDetailAnalysis detail;
            if (run.suit)
                analysis.setLiftDetail(&detail, &*run.suit);
            const emg::ChannelLiftAnalysis a =
                analysis.analyse(run.emg, run.emgRateHz, run.emgStartS, windows);
            std::vector<const emg::LiftDetail *> details; // of the included lifts
            for (const emg::MeasuredLift &m : a.lifts) {
                LiftResult &lr = r.lifts[measuredLift[m.index - 1]];
                lr.peak = norm.apply(m.metrics.peak);
                lr.iemg = norm.apply(m.metrics.iemg);
                recordSpectral(lr, m.spectral);
                if (m.detail) {
                    for (const std::string &f : m.detail->quality.flags())
                        lr.flags << QString::fromStdString(f);
                    // Without the suit (an unassisted run) no MSAM acts, whatever the actuator does.
                    lr.msamForceAtPeakN =
                        trial::armsSuit(run.scenario) ? m.detail->msamForceAtPeak.forceN : std::optional(0.0);
                }
                if (!lr.included)
                    continue;
                if (m.detail)
                    details.push_back(&*m.detail);
                peaks.push_back(*lr.peak);
                iemgs.push_back(*lr.iemg);
                cycles.push_back(norm.apply(m.metrics.cycleEnvelope));
            }
            if (!details.empty()) {
                r.detail = normalisedDetail(emg::summariseLiftDetails(details, a.iemgCv), norm);
                if (!trial::armsSuit(run.scenario)) // no MSAM worn
                    r.detail->msamForceAtPeakMeanN = 0.0;
            }
        } catch (const std::invalid_argument &e) {
            r.error = QStringLiteral("EMG analysis failed: %1").arg(QString::fromStdString(e.what()));
            for (LiftResult &lr : r.lifts) {
                lr.peak.reset();
                lr.iemg.reset();
                lr.mdfHz.reset();
                lr.mnfHz.reset();
                lr.spectralUnavailable = r.error;
            }
            exclude(0, r.error);
            return r;
        }
    }
    for (LiftResult &lr : r.lifts) {
        if (lr.included && !lr.peak) { // inside the EMG's span but not one sample long
            lr.included = false;
            lr.exclusion = QStringLiteral("no EMG sample in the lift (%1 s to %2 s)")
                               .arg(seconds(lr.startS), seconds(lr.endS));
            exclude(lr.index, lr.exclusion);
        }
        if (!lr.mdfHz && lr.spectralUnavailable.isEmpty())
            lr.spectralUnavailable =
                QStringLiteral("lift %1: not measured (%2)").arg(lr.index).arg(lr.exclusion);
    }
    r.fatigue = fatigueTrendOfIncluded(r.lifts, m_confidenceLevel);
    r.includedLifts = int(peaks.size());
    if (peaks.empty()) {
        exclude(0, QStringLiteral("no included lifts"));
        return r;
    }
    r.peak = emg::summarise(peaks, m_confidenceLevel);
    r.iemg = emg::summarise(iemgs, m_confidenceLevel);
    r.cycleMean.assign(emg::kCyclePoints, 0.0);
    for (std::size_t p = 0; p < emg::kCyclePoints; ++p) {
        std::vector<double> column;
        for (const auto &c : cycles)
            column.push_back(c[p]);
        const emg::SampleSummary s = emg::summarise(column, m_confidenceLevel);
        r.cycleMean[p] = s.mean;
        if (s.sd)
            r.cycleSd.push_back(*s.sd);
    }
    return r;
}

TrialResult TrialResultBuilder::build(std::span<const SubjectInput> subjects) const
{
    TrialResult result;
    result.protocol = m_protocol;
    result.normalisation = m_normalisation;
    result.pipeline = m_pipeline;
    result.spectral = m_spectral;
    result.confidenceLevel = m_confidenceLevel;

    QSet<QString> codes;
    for (const SubjectInput &input : subjects) {
        if (codes.contains(input.subject))
            throw std::invalid_argument("trial result: subject " + input.subject.toStdString() +
                                        " is listed twice");
        codes.insert(input.subject);

        SubjectResult s;
        s.subject = input.subject;
        s.subjectNumber = input.subjectNumber;
        const auto excludeSubject = [&](const QString &reason) {
            result.exclusions.push_back({input.subject, std::nullopt, 0, reason});
        };
        std::optional<emg::SubjectNormalisation> norm;
        if (m_normalisation == emg::NormalisationMethod::None)
            norm = emg::SubjectNormalisation::none();
        else if (!input.mvcReference)
            excludeSubject(QStringLiteral("no MVC reference for MVC normalisation"));
        else
            try {
                norm = emg::SubjectNormalisation::mvc(*input.mvcReference);
            } catch (const std::invalid_argument &e) {
                excludeSubject(QStringLiteral("MVC reference: %1").arg(QString::fromStdString(e.what())));
            }

        std::map<TrialScenario, RawAmplitude> raw;
        const emg::SubjectNormalisation scale = norm.value_or(emg::SubjectNormalisation::none());
        s.normalisationReference = scale.reference();
        for (const ScenarioRunInput &run : input.runs) {
            if (raw.count(run.scenario))
                throw std::invalid_argument("trial result: subject " + input.subject.toStdString() +
                                            " has two " + trial::scenarioName(run.scenario).toStdString() +
                                            " runs");
            s.scenarios.push_back(buildScenario(input, run, scale, result.exclusions));
            const ScenarioResult &sr = s.scenarios.back();
            RawAmplitude &a = raw[run.scenario];
            if (sr.peak) {
                a.present = true;
                a.amplitude = {sr.peak->mean * scale.reference(), sr.iemg->mean * scale.reference()};
            }
        }
        if (!norm) {
            result.subjects.push_back(s);
            continue;
        }
        const auto loaded =
            comparisonOf(raw, *norm, TrialScenario::LoadedAssisted, TrialScenario::LoadedUnassisted);
        const auto unloaded =
            comparisonOf(raw, *norm, TrialScenario::UnloadedAssisted, TrialScenario::UnloadedUnassisted);
        const auto condition = [&](const std::optional<emg::AssistComparison> &c,
                                   const QString &name) -> std::optional<emg::EfficiencyPair> {
            if (!c) {
                excludeSubject(
                    QStringLiteral("no %1 efficiency: an assisted or unassisted %1 run has no lifts")
                        .arg(name));
                return std::nullopt;
            }
            try {
                return emg::efficiencyOf(*c, name.toStdString());
            } catch (const std::invalid_argument &e) {
                excludeSubject(
                    QStringLiteral("no %1 efficiency: %2").arg(name, QString::fromStdString(e.what())));
                return std::nullopt;
            }
        };
        s.loaded = condition(loaded, QStringLiteral("loaded"));
        s.unloaded = condition(unloaded, QStringLiteral("unloaded"));
        s.inGroup = s.loaded && s.unloaded;
        s.phaseLoaded = phaseEfficiencyOf(s, TrialScenario::LoadedAssisted, TrialScenario::LoadedUnassisted);
        s.phaseUnloaded =
            phaseEfficiencyOf(s, TrialScenario::UnloadedAssisted, TrialScenario::UnloadedUnassisted);
        if (!s.inGroup)
            excludeSubject(QStringLiteral("not in the group statistics: needs both load conditions"));
        result.subjects.push_back(s);
    }

    // The one group step, shared with pooled study reports (TrialGroupStatistics.h).
    result.group = groupResultOf(result.subjects, m_normalisation, m_confidenceLevel);
    return result;
}

} // namespace sare::report
