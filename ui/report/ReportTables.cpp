#include "ui/report/ReportTables.h"

#include <algorithm>
#include <cmath>

namespace sare::report {

const emg::MeasureResult &groupMeasure(const GroupResult &group, EfficiencyMeasure measure)
{
    switch (measure) {
    case EfficiencyMeasure::PeakLoaded: return group.peakLoaded;
    case EfficiencyMeasure::PeakUnloaded: return group.peakUnloaded;
    case EfficiencyMeasure::IemgLoaded: return group.iemgLoaded;
    case EfficiencyMeasure::IemgUnloaded: break;
    }
    return group.iemgUnloaded;
}

std::optional<double> subjectMeasure(const SubjectResult &subject, EfficiencyMeasure measure)
{
    switch (measure) {
    case EfficiencyMeasure::PeakLoaded:
        return subject.loaded ? std::optional(subject.loaded->peak) : std::nullopt;
    case EfficiencyMeasure::PeakUnloaded:
        return subject.unloaded ? std::optional(subject.unloaded->peak) : std::nullopt;
    case EfficiencyMeasure::IemgLoaded:
        return subject.loaded ? std::optional(subject.loaded->iemg) : std::nullopt;
    case EfficiencyMeasure::IemgUnloaded: break;
    }
    return subject.unloaded ? std::optional(subject.unloaded->iemg) : std::nullopt;
}

PaperEfficiency paperMeasure(EfficiencyMeasure measure)
{
    switch (measure) {
    case EfficiencyMeasure::PeakLoaded: return PaperReference::peakLoaded;
    case EfficiencyMeasure::PeakUnloaded: return PaperReference::peakUnloaded;
    case EfficiencyMeasure::IemgLoaded: return PaperReference::iemgLoaded;
    case EfficiencyMeasure::IemgUnloaded: break;
    }
    return PaperReference::iemgUnloaded;
}

QString ReportText::percent(double fraction)
{
    return QStringLiteral("%1 %").arg(fraction * 100.0, 0, 'f', 1);
}

QString ReportText::percentMeanSd(const emg::SampleSummary &s)
{
    if (!s.sd)
        return percent(s.mean);
    return QStringLiteral("%1 ± %2 %").arg(s.mean * 100.0, 0, 'f', 1).arg(*s.sd * 100.0, 0, 'f', 1);
}

QString ReportText::percentCi(const emg::SampleSummary &s)
{
    if (!s.ciLow || !s.ciHigh)
        return dash();
    return tr("%1 to %2 %").arg(*s.ciLow * 100.0, 0, 'f', 1).arg(*s.ciHigh * 100.0, 0, 'f', 1);
}

QString ReportText::pValue(double p)
{
    if (!std::isfinite(p))
        return dash();
    if (p < 0.001)
        return QStringLiteral("< 0.001");
    return QString::number(p, 'f', 3);
}

namespace {
// Decimals that give a value three significant digits (at least none, at most 9).
int decimalsFor(double v)
{
    if (v == 0.0 || !std::isfinite(v))
        return 3;
    return std::clamp(2 - int(std::floor(std::log10(std::fabs(v)))), 0, 9);
}
} // namespace

QString ReportText::amplitude(double v)
{
    return QString::number(v, 'f', decimalsFor(v));
}

QString ReportText::amplitudeMeanSd(const std::optional<emg::SampleSummary> &s)
{
    if (!s)
        return dash();
    if (!s->sd)
        return amplitude(s->mean);
    // The SD to the mean's decimals, so the two read as one measurement.
    const int decimals = decimalsFor(s->mean);
    return QStringLiteral("%1 ± %2").arg(s->mean, 0, 'f', decimals).arg(*s->sd, 0, 'f', decimals);
}

QString ReportText::measureName(EfficiencyMeasure measure)
{
    return measure == EfficiencyMeasure::PeakLoaded || measure == EfficiencyMeasure::PeakUnloaded
               ? tr("Peak EMG")
               : tr("iEMG");
}

QString ReportText::conditionName(EfficiencyMeasure measure)
{
    return measure == EfficiencyMeasure::PeakLoaded || measure == EfficiencyMeasure::IemgLoaded
               ? tr("loaded")
               : tr("unloaded");
}

QString ReportText::scenarioTitle(trial::TrialScenario scenario)
{
    switch (scenario) {
    case trial::TrialScenario::UnloadedUnassisted: return tr("Unloaded, unassisted");
    case trial::TrialScenario::LoadedUnassisted: return tr("Loaded, unassisted");
    case trial::TrialScenario::UnloadedAssisted: return tr("Unloaded, assisted");
    case trial::TrialScenario::UnloadedSham: return tr("Unloaded, sham");
    case trial::TrialScenario::LoadedSham: return tr("Loaded, sham");
    case trial::TrialScenario::LoadedAssisted: break;
    }
    return tr("Loaded, assisted");
}

QString ReportText::normalisationName(emg::NormalisationMethod method)
{
    return method == emg::NormalisationMethod::Mvc ? tr("by each subject's MVC reference")
                                                   : tr("none (amplitudes in the signal's unit)");
}

ReportTable ReportText::groupTable(const TrialResult &result)
{
    ReportTable t;
    t.title = tr("Assist efficiency E across subjects (eq. 9)");
    t.headers = {tr("Measure"), tr("Condition"), tr("n"),           tr("E mean ± SD"),
                 tr("95 % CI"), tr("Paired t"),  tr("p (2-sided)"), tr("Paper, n = 3")};
    t.numericColumns = {2, 3, 4, 5, 6, 7};
    t.note =
        tr("E = 1 − assisted / unassisted amplitude per subject; SD with n − 1; CI from Student's t; paired "
           "t-test of the assisted against the unassisted amplitudes. The paper's values are printed for "
           "reference only.");
    if (result.confidenceLevel != 0.95)
        t.headers[4] = tr("%1 % CI").arg(result.confidenceLevel * 100.0, 0, 'g', 3);
    for (EfficiencyMeasure m : kEfficiencyMeasures) {
        const QString paperText = paperMeanSd(m);
        if (!result.group) {
            t.rows.append({measureName(m), conditionName(m), QStringLiteral("0"), dash(), dash(), dash(),
                           dash(), paperText});
            continue;
        }
        const emg::MeasureResult &g = groupMeasure(*result.group, m);
        QString tText = dash();
        QString pText = dash();
        if (g.tTest) {
            tText =
                std::isfinite(g.tTest->t)
                    ? QStringLiteral("t(%1) = %2").arg(g.tTest->degreesOfFreedom).arg(g.tTest->t, 0, 'f', 2)
                    : tr("not defined");
            pText = pValue(g.tTest->pTwoSided);
        }
        t.rows.append({measureName(m), conditionName(m), QString::number(g.efficiency.n),
                       percentMeanSd(g.efficiency), percentCi(g.efficiency), tText, pText, paperText});
    }
    if (!result.group)
        t.note += QLatin1Char(' ') + tr("No subject has both conditions: there are no group statistics.");
    return t;
}

ReportTable ReportText::subjectTable(const TrialResult &result)
{
    ReportTable t;
    t.title = tr("Assist efficiency E per subject");
    t.headers = {tr("Subject"),      tr("Peak EMG, loaded"), tr("Peak EMG, unloaded"),
                 tr("iEMG, loaded"), tr("iEMG, unloaded"),   tr("In group")};
    t.numericColumns = {1, 2, 3, 4};
    for (const SubjectResult &s : result.subjects) {
        QStringList row{s.subject};
        for (EfficiencyMeasure m : kEfficiencyMeasures) {
            const std::optional<double> e = subjectMeasure(s, m);
            row.append(e ? percent(*e) : dash());
        }
        row.append(s.inGroup ? tr("yes") : tr("no"));
        t.rows.append(row);
    }
    t.note =
        tr("A subject counts in the group when both load conditions have assisted and unassisted lifts.");
    return t;
}

ReportTable ReportText::scenarioTable(const TrialResult &result)
{
    ReportTable t;
    t.title = tr("Amplitudes per subject and scenario");
    t.headers = {tr("Subject"),    tr("Scenario"),       tr("Run"),
                 tr("Lifts used"), tr("Peak mean ± SD"), tr("iEMG mean ± SD")};
    t.numericColumns = {2, 3, 4, 5};
    bool failed = false;
    for (const SubjectResult &s : result.subjects)
        for (const ScenarioResult &r : s.scenarios)
            failed = failed || !r.error.isEmpty();
    if (failed)
        t.headers.append(tr("Analysis error"));
    for (const SubjectResult &s : result.subjects)
        for (const ScenarioResult &r : s.scenarios) {
            QStringList row{s.subject,
                            scenarioTitle(r.scenario),
                            QString::number(r.attempt),
                            QStringLiteral("%1 / %2").arg(r.includedLifts).arg(r.lifts.size()),
                            amplitudeMeanSd(r.peak),
                            amplitudeMeanSd(r.iemg)};
            if (failed)
                row.append(r.error);
            t.rows.append(row);
        }
    t.note =
        result.normalisation == emg::NormalisationMethod::Mvc
            ? tr("Amplitudes as fractions of each subject's MVC reference; mean ± SD over the included "
                 "lifts.")
            : tr("Amplitudes in the EMG channel's unit (peak of the envelope; iEMG in unit × s); mean ± SD "
                 "over the included lifts.");
    return t;
}

ReportTable ReportText::exclusionTable(const TrialResult &result)
{
    ReportTable t;
    t.title = tr("Excluded lifts, runs and subjects");
    t.headers = {tr("Subject"), tr("Scenario"), tr("Lift"), tr("Reason")};
    t.numericColumns = {2};
    for (const Exclusion &e : result.exclusions)
        t.rows.append({e.subject, e.scenario ? scenarioTitle(*e.scenario) : tr("all"),
                       e.lift == 0 ? tr("all") : QString::number(e.lift), e.reason});
    if (result.exclusions.empty())
        t.note = tr("Nothing was excluded: every lift of every subject is in the results.");
    return t;
}

ReportTable ReportText::settingsTable(const TrialResult &result)
{
    const emg::EmgPipelineSettings &p = result.pipeline;
    ReportTable t;
    t.title = tr("Analysis settings");
    t.headers = {tr("Setting"), tr("Value")};
    t.rows = {
        {tr("Band-pass"), tr("Butterworth %1–%2 Hz, order %3, zero-phase")
                              .arg(p.bandPassLowHz)
                              .arg(p.bandPassHighHz)
                              .arg(p.bandPassOrder)},
        {tr("Notch"), p.notchEnabled ? tr("%1 Hz, Q %2").arg(p.notchHz).arg(p.notchQ) : tr("off")},
        {tr("Rectification"), tr("full-wave")},
        {tr("Envelope"), tr("low-pass Butterworth %1 Hz, order %2, zero-phase")
                             .arg(p.envelopeLowPassHz)
                             .arg(p.envelopeOrder)},
        {tr("Moving RMS"),
         p.movingRmsWindowMs > 0.0 ? tr("centred %1 ms window").arg(p.movingRmsWindowMs) : tr("off")},
        {tr("Peak / iEMG"), tr("maximum of the envelope / trapezoidal integral of the rectified signal")},
        {tr("Normalisation"), normalisationName(result.normalisation)},
        {tr("Statistics"), tr("mean ± SD (n − 1), %1 % CI (Student's t), paired t-test, two-sided")
                               .arg(result.confidenceLevel * 100.0, 0, 'g', 3)},
    };
    if (result.spectral) // docs/reports.md, "Fatigue"
        t.rows.append({tr("Spectral fatigue"), result.spectral->describe()});
    t.note = p.describe();
    return t;
}

} // namespace sare::report
