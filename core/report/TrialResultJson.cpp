#include "core/report/TrialResultJson.h"

#include "core/report/SampleSummaryJson.h"

#include "core/report/FatigueJson.h"
#include "core/report/LiftDetailJson.h"
#include "core/report/SampleSizeEstimate.h"
#include "core/report/ShamEfficiency.h"

#include <QJsonArray>
#include <QJsonValue>

#include <cmath>

namespace sare::report {

namespace {

QJsonValue optional(const std::optional<double> &v)
{
    return v ? QJsonValue(*v) : QJsonValue();
}

// JSON has no NaN or infinity: such a t or p (identical or all-zero differences) is null.
QJsonValue finite(double v)
{
    return std::isfinite(v) ? QJsonValue(v) : QJsonValue();
}

// Derived from the measure's E (docs/reports.md, "Sample size"): the reader recomputes it.
QJsonObject sampleSizeJson(const SampleSizeEstimate &e)
{
    const auto optionalInt = [](const std::optional<int> &v) { return v ? QJsonValue(*v) : QJsonValue(); };
    return {{"test", "paired t, two-sided"},
            {"alpha", e.settings.alpha},
            {"target_power", e.settings.targetPower},
            {"cap", e.settings.cap},
            {"observed_n", qint64(e.observedN)},
            {"observed_mean", e.observedMean},
            {"observed_sd", optional(e.observedSd)},
            {"effect_size_d", optional(e.effectSize)},
            {"outcome", sampleSizeOutcomeName(e.outcome)},
            {"subjects", optionalInt(e.subjects)},
            {"achieved_power", optional(e.achievedPower)},
            {"text", sampleSizeText(e)}};
}

QJsonObject measureJson(const emg::MeasureResult &m)
{
    QJsonObject o = sampleSummaryJson(m.efficiency);
    if (m.tTest)
        o.insert("t_test", QJsonObject{{"n", qint64(m.tTest->n)},
                                       {"mean_difference", m.tTest->meanDifference},
                                       {"sd_difference", m.tTest->sdDifference},
                                       {"t", finite(m.tTest->t)},
                                       {"df", m.tTest->degreesOfFreedom},
                                       {"p_two_sided", finite(m.tTest->pTwoSided)}});
    else
        o.insert("t_test", QJsonValue());
    o.insert("sample_size", sampleSizeJson(estimateSampleSize(m.efficiency)));
    return o;
}

QJsonObject efficiencyJson(const SubjectResult &s)
{
    const auto part = [](const std::optional<emg::EfficiencyPair> &p, bool peak) {
        return p ? QJsonValue(peak ? p->peak : p->iemg) : QJsonValue();
    };
    return {{"peak_loaded", part(s.loaded, true)},
            {"peak_unloaded", part(s.unloaded, true)},
            {"iemg_loaded", part(s.loaded, false)},
            {"iemg_unloaded", part(s.unloaded, false)}};
}

QJsonObject scenarioJson(const ScenarioResult &r, bool resultHasSpectral)
{
    QJsonArray lifts;
    for (const LiftResult &l : r.lifts) {
        QJsonObject lift{
            {"index", l.index},         {"start_s", l.startS},
            {"end_s", l.endS},          {"duration_s", l.endS - l.startS},
            {"peak", optional(l.peak)}, {"iemg", optional(l.iemg)},
            {"included", l.included},   {"exclusion", l.included ? QJsonValue() : QJsonValue(l.exclusion)}};
        insertLiftDetail(lift, l, r.detail.has_value());
        insertLiftSpectral(lift, l, resultHasSpectral);
        lifts.append(lift);
    }
    QJsonArray mean, sd;
    for (double v : r.cycleMean)
        mean.append(v);
    for (double v : r.cycleSd)
        sd.append(v);
    QJsonObject o{{"scenario", trial::scenarioName(r.scenario)},
                  {"attempt", r.attempt},
                  {"recording", r.recording},
                  {"channel", r.channel},
                  {"lifts_included", r.includedLifts},
                  {"lifts_excluded", int(r.lifts.size()) - r.includedLifts},
                  {"peak", sampleSummaryJson(r.peak)},
                  {"iemg", sampleSummaryJson(r.iemg)},
                  {"cycle_envelope_mean", mean},
                  {"cycle_envelope_sd", sd},
                  {"error", r.error.isEmpty() ? QJsonValue() : QJsonValue(r.error)},
                  {"lifts", lifts}};
    insertScenarioDetail(o, r);
    insertScenarioFatigue(o, r);
    return o;
}

} // namespace

QJsonObject groupJson(const GroupResult &group)
{
    QJsonArray codes;
    for (const QString &c : group.subjects)
        codes.append(c);
    QJsonObject g{{"n", int(group.subjects.size())},
                  {"subjects", codes},
                  {"efficiency", QJsonObject{{"peak_loaded", measureJson(group.peakLoaded)},
                                             {"peak_unloaded", measureJson(group.peakUnloaded)},
                                             {"iemg_loaded", measureJson(group.iemgLoaded)},
                                             {"iemg_unloaded", measureJson(group.iemgUnloaded)}}}};
    insertGroupPhaseEfficiency(g, group);
    insertGroupFatigue(g, group);
    return g;
}

QJsonObject toJson(const TrialResult &result)
{
    QJsonArray subjects;
    for (const SubjectResult &s : result.subjects) {
        QJsonArray scenarios;
        for (const ScenarioResult &r : s.scenarios)
            scenarios.append(scenarioJson(r, result.spectral.has_value()));
        QJsonObject subject{{"subject", s.subject},
                            {"subject_number", s.subjectNumber},
                            {"normalisation_reference", s.normalisationReference},
                            {"in_group", s.inGroup},
                            {"efficiency", efficiencyJson(s)},
                            {"scenarios", scenarios}};
        insertSubjectPhaseEfficiency(subject, s);
        subjects.append(subject);
    }
    const QJsonValue group = result.group ? QJsonValue(groupJson(*result.group)) : QJsonValue();
    QJsonArray exclusions;
    for (const Exclusion &e : result.exclusions)
        exclusions.append(QJsonObject{
            {"subject", e.subject},
            {"scenario", e.scenario ? QJsonValue(trial::scenarioName(*e.scenario)) : QJsonValue()},
            {"lift", e.lift == 0 ? QJsonValue() : QJsonValue(e.lift)},
            {"reason", e.reason}});
    QJsonObject out{{"format", "sare-trial-result"},
                    {"version", kTrialResultJsonVersion},
                    {"protocol", result.protocol},
                    {"normalisation", emg::normalisationMethodName(result.normalisation)},
                    {"confidence_level", result.confidenceLevel},
                    {"pipeline", result.pipeline.toJson()},
                    {"methods", result.spectral ? result.pipeline.describe() + QLatin1Char(' ') +
                                                      result.spectral->describe()
                                                : result.pipeline.describe()},
                    {"subjects", subjects},
                    {"group", group},
                    {"exclusions", exclusions}};
    insertSpectralSettings(out, result);
    // Only with sham runs: a trial of the paper's four scenarios prints as before.
    if (hasShamRuns(result))
        out.insert("sham", shamEfficiencyJson(shamEfficiencyOf(result)));
    // Only with a database, so a results.json made without one reads back to the same bytes.
    if (result.auditHead)
        out.insert("audit_head", QJsonObject{{"database_id", result.auditHead->databaseId},
                                             {"seq", result.auditHead->seq},
                                             {"mac", result.auditHead->mac}});
    return out;
}

} // namespace sare::report
