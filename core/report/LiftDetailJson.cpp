#include "core/report/LiftDetailJson.h"

#include "core/report/JsonFields.h"
#include "core/report/SampleSummaryJson.h"

#include <QJsonArray>
#include <QJsonValue>

#include <cmath>
#include <stdexcept>

namespace sare::report {

namespace {

using Fields = JsonFields;

QJsonValue optional(const std::optional<double> &v)
{
    return v && std::isfinite(*v) ? QJsonValue(*v) : QJsonValue();
}

QJsonValue optionalText(const std::string &s)
{
    return s.empty() ? QJsonValue() : QJsonValue(QString::fromStdString(s));
}

QJsonValue phaseEfficiencyJson(const std::optional<emg::PhaseEfficiency> &e)
{
    if (!e)
        return QJsonValue();
    QJsonObject o;
    for (emg::LiftPhase p : emg::kLiftPhases) {
        const auto &v = e->phases[std::size_t(p)];
        o.insert(emg::liftPhaseName(p),
                 v ? QJsonValue(QJsonObject{{"peak", v->peak}, {"iemg", v->iemg}}) : QJsonValue());
    }
    QJsonArray bins;
    for (const auto &b : e->strainBins)
        bins.append(optional(b));
    o.insert("strain_bins", bins);
    return o;
}

QJsonValue groupPhaseJson(const std::optional<emg::GroupPhaseEfficiency> &g)
{
    if (!g)
        return QJsonValue();
    QJsonObject o;
    for (emg::LiftPhase p : emg::kLiftPhases)
        o.insert(emg::liftPhaseName(p),
                 QJsonObject{{"peak", sampleSummaryJson(g->phasePeak[std::size_t(p)])},
                             {"iemg", sampleSummaryJson(g->phaseIemg[std::size_t(p)])}});
    QJsonArray bins;
    for (const auto &b : g->strainBins)
        bins.append(sampleSummaryJson(b));
    o.insert("strain_bins", bins);
    return o;
}

std::optional<emg::PhaseEfficiency> readPhaseEfficiency(const Fields &parent, const QString &field)
{
    if (parent.isNull(field))
        return std::nullopt;
    const Fields f = parent.object(field);
    emg::PhaseEfficiency e;
    for (emg::LiftPhase p : emg::kLiftPhases) {
        const QString name = QString::fromLatin1(emg::liftPhaseName(p));
        if (f.isNull(name))
            continue;
        const Fields pf = f.object(name);
        e.phases[std::size_t(p)] = emg::EfficiencyPair{pf.number("peak"), pf.number("iemg")};
    }
    const QJsonArray bins = f.array("strain_bins", qsizetype(emg::kStrainBins));
    for (qsizetype b = 0; b < bins.size(); ++b) {
        if (bins.at(b).isNull())
            continue;
        if (!bins.at(b).isDouble())
            f.fail(QStringLiteral("strain_bins[%1]").arg(b), "is not a number");
        e.strainBins[std::size_t(b)] = bins.at(b).toDouble();
    }
    return e;
}

std::optional<emg::GroupPhaseEfficiency> readGroupPhase(const Fields &parent, const QString &field,
                                                        double level)
{
    if (parent.isNull(field))
        return std::nullopt;
    const Fields f = parent.object(field);
    emg::GroupPhaseEfficiency g;
    for (emg::LiftPhase p : emg::kLiftPhases) {
        const Fields pf = f.object(QString::fromLatin1(emg::liftPhaseName(p)));
        g.phasePeak[std::size_t(p)] = readSampleSummary(pf.value("peak"), pf.where() + ".peak", level);
        g.phaseIemg[std::size_t(p)] = readSampleSummary(pf.value("iemg"), pf.where() + ".iemg", level);
    }
    const QJsonArray bins = f.array("strain_bins", qsizetype(emg::kStrainBins));
    for (qsizetype b = 0; b < bins.size(); ++b)
        g.strainBins[std::size_t(b)] =
            readSampleSummary(bins.at(b), f.where() + QStringLiteral(".strain_bins[%1]").arg(b), level);
    return g;
}

} // namespace

void insertLiftDetail(QJsonObject &lift, const LiftResult &l, bool runHasDetail)
{
    if (!runHasDetail)
        return;
    lift.insert("flags", QJsonArray::fromStringList(l.flags));
    lift.insert("msam_force_at_peak_n", optional(l.msamForceAtPeakN));
}

QJsonObject scenarioLiftDetailJson(const emg::ScenarioLiftDetail &d)
{
    QJsonValue phases;
    if (d.phaseMean) {
        QJsonObject o;
        for (emg::LiftPhase p : emg::kLiftPhases)
            o.insert(emg::liftPhaseName(p), QJsonObject{{"peak", (*d.phaseMean)[std::size_t(p)].peak},
                                                        {"iemg", (*d.phaseMean)[std::size_t(p)].iemg}});
        phases = o;
    }
    QJsonValue bins;
    if (d.strainBins) {
        QJsonArray a;
        for (std::size_t b = 0; b < emg::kStrainBins; ++b)
            a.append(QJsonObject{{"low_pct", emg::kStrainBinEdgesPct[b]},
                                 {"high_pct", emg::kStrainBinEdgesPct[b + 1]},
                                 {"time_s", (*d.strainBins)[b].timeS},
                                 {"iemg", (*d.strainBins)[b].iemg},
                                 {"iemg_per_s", optional((*d.strainBins)[b].iemgPerS())}});
        bins = a;
    }
    return QJsonObject{{"lifts", d.lifts},
                       {"lifts_with_phases", d.liftsWithPhases},
                       {"phases", phases},
                       {"phases_unavailable", optionalText(d.phasesUnavailable)},
                       {"strain_bins", bins},
                       {"strain_bins_unavailable", optionalText(d.strainBinsUnavailable)},
                       {"msam_force_at_peak_mean_n", optional(d.msamForceAtPeakMeanN)},
                       {"msam_force_lifts", d.msamForceLifts},
                       {"msam_force_unavailable", optionalText(d.msamForceUnavailable)},
                       {"flags", QJsonObject{{"saturated", d.flags.saturated},
                                             {"shallow", d.flags.shallow},
                                             {"deep", d.flags.deep},
                                             {"misaligned", d.flags.misaligned},
                                             {"iemg_outlier", d.flags.iemgOutlier},
                                             {"flagged_lifts", d.flags.flaggedLifts}}},
                       {"iemg_cv", optional(d.iemgCv)}};
}

void insertScenarioDetail(QJsonObject &scenario, const ScenarioResult &r)
{
    if (r.detail)
        scenario.insert("lift_detail", scenarioLiftDetailJson(*r.detail));
}

void insertSubjectPhaseEfficiency(QJsonObject &subject, const SubjectResult &s)
{
    if (!s.phaseLoaded && !s.phaseUnloaded)
        return;
    subject.insert("phase_efficiency", QJsonObject{{"loaded", phaseEfficiencyJson(s.phaseLoaded)},
                                                   {"unloaded", phaseEfficiencyJson(s.phaseUnloaded)}});
}

void insertGroupPhaseEfficiency(QJsonObject &group, const GroupResult &g)
{
    if (!g.phaseLoaded && !g.phaseUnloaded)
        return;
    group.insert("phase_efficiency", QJsonObject{{"loaded", groupPhaseJson(g.phaseLoaded)},
                                                 {"unloaded", groupPhaseJson(g.phaseUnloaded)}});
}

void readLiftDetail(const QJsonObject &lift, const QString &where, LiftResult &l)
{
    if (!lift.contains("flags"))
        return;
    const Fields f(lift, where);
    for (const QJsonValue &v : f.array("flags", -1)) {
        if (!v.isString())
            f.fail("flags", "holds a value that is not a string");
        l.flags << v.toString();
    }
    l.msamForceAtPeakN = f.optionalNumber("msam_force_at_peak_n");
}

void readScenarioDetail(const QJsonObject &scenario, const QString &where, ScenarioResult &r)
{
    if (!scenario.contains("lift_detail"))
        return;
    const Fields f = Fields(scenario, where).object("lift_detail");
    emg::ScenarioLiftDetail d;
    d.lifts = f.count("lifts");
    d.liftsWithPhases = f.count("lifts_with_phases");
    if (!f.isNull("phases")) {
        const Fields p = f.object("phases");
        std::array<emg::PhaseAmplitude, 3> a{};
        for (emg::LiftPhase ph : emg::kLiftPhases) {
            const Fields pf = p.object(QString::fromLatin1(emg::liftPhaseName(ph)));
            a[std::size_t(ph)] = {pf.number("peak"), pf.number("iemg")};
        }
        d.phaseMean = a;
    }
    d.phasesUnavailable = f.optionalText("phases_unavailable");
    if (!f.isNull("strain_bins")) {
        const QJsonArray bins = f.array("strain_bins", qsizetype(emg::kStrainBins));
        std::array<emg::StrainBinMeasure, emg::kStrainBins> b{};
        for (qsizetype i = 0; i < bins.size(); ++i) {
            if (!bins.at(i).isObject())
                f.fail(QStringLiteral("strain_bins[%1]").arg(i), "is not an object");
            const Fields bf(bins.at(i).toObject(), f.where() + QStringLiteral(".strain_bins[%1]").arg(i));
            b[std::size_t(i)] = {bf.number("time_s"), bf.number("iemg")};
        }
        d.strainBins = b;
    }
    d.strainBinsUnavailable = f.optionalText("strain_bins_unavailable");
    d.msamForceAtPeakMeanN = f.optionalNumber("msam_force_at_peak_mean_n");
    d.msamForceLifts = f.count("msam_force_lifts");
    d.msamForceUnavailable = f.optionalText("msam_force_unavailable");
    const Fields flags = f.object("flags");
    d.flags = {flags.count("saturated"),  flags.count("shallow"),      flags.count("deep"),
               flags.count("misaligned"), flags.count("iemg_outlier"), flags.count("flagged_lifts")};
    d.iemgCv = f.optionalNumber("iemg_cv");
    r.detail = d;
}

void readSubjectPhaseEfficiency(const QJsonObject &subject, const QString &where, SubjectResult &s)
{
    if (!subject.contains("phase_efficiency"))
        return;
    const Fields f = Fields(subject, where).object("phase_efficiency");
    s.phaseLoaded = readPhaseEfficiency(f, "loaded");
    s.phaseUnloaded = readPhaseEfficiency(f, "unloaded");
}

void readGroupPhaseEfficiency(const QJsonObject &group, const QString &where, double confidenceLevel,
                              GroupResult &g)
{
    if (!group.contains("phase_efficiency"))
        return;
    const Fields f = Fields(group, where).object("phase_efficiency");
    g.phaseLoaded = readGroupPhase(f, "loaded", confidenceLevel);
    g.phaseUnloaded = readGroupPhase(f, "unloaded", confidenceLevel);
}

} // namespace sare::report
