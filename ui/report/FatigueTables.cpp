#include "ui/report/FatigueTables.h"

#include <cmath>
#include <limits>
#include <map>

namespace sare::report {

namespace {

QString meanSd(const std::optional<emg::SampleSummary> &s)
{
    if (!s)
        return ReportText::dash();
    if (!s->sd)
        return FatigueText::slope(s->mean);
    return QStringLiteral("%1 ± %2").arg(FatigueText::slope(s->mean), QString::number(*s->sd, 'f', 2));
}

QString ciText(const emg::LinearFit &fit)
{
    if (!fit.ciLow || !fit.ciHigh)
        return ReportText::dash();
    return FatigueText::tr("%1 to %2").arg(FatigueText::slope(*fit.ciLow), FatigueText::slope(*fit.ciHigh));
}

} // namespace

bool FatigueText::hasFatigue(const TrialResult &result)
{
    return result.spectral.has_value();
}

QString FatigueText::slope(double hzPerLift)
{
    return QString::number(hzPerLift, 'f', 2);
}

std::vector<FatigueCurve> FatigueText::mdfCurves(const TrialResult &result)
{
    std::vector<FatigueCurve> out;
    for (trial::TrialScenario scenario : trial::kAllScenarios) {
        if (trial::isSham(scenario))
            continue;
        std::map<int, std::vector<double>> byLift;
        int subjects = 0;
        for (const SubjectResult &s : result.subjects) {
            const ScenarioResult *r = findScenario(s, scenario);
            if (!r)
                continue;
            bool any = false;
            for (const LiftResult &l : r->lifts)
                if (l.included && l.mdfHz) {
                    byLift[l.index].push_back(*l.mdfHz);
                    any = true;
                }
            subjects += any;
        }
        if (byLift.empty())
            continue;
        FatigueCurve c;
        c.scenario = scenario;
        c.subjects = subjects;
        for (const auto &[lift, values] : byLift) {
            const emg::SampleSummary s = emg::summarise(values, result.confidenceLevel);
            c.lift.push_back(lift);
            c.mean.push_back(s.mean);
            c.sd.push_back(s.sd.value_or(std::numeric_limits<double>::quiet_NaN()));
            c.n.push_back(int(s.n));
        }
        out.push_back(std::move(c));
    }
    return out;
}

ReportTable FatigueText::slopeTable(const TrialResult &result)
{
    ReportTable t;
    t.title = tr("MDF slope per subject and scenario (Hz per lift)");
    t.headers = {tr("Subject"),
                 tr("Scenario"),
                 tr("Lifts (n)"),
                 tr("MDF slope"),
                 tr("%1 % CI").arg(result.confidenceLevel * 100.0, 0, 'g', 3),
                 tr("MNF slope"),
                 tr("MDF change by quarter"),
                 tr("Remark")};
    t.numericColumns = {2, 3, 4, 5, 6};
    if (!hasFatigue(result)) {
        t.note = tr("This result was made without the spectral stage: it carries no MDF or MNF (analyse the "
                    "session again to add them).");
        return t;
    }
    bool anyRemark = false;
    for (const SubjectResult &s : result.subjects)
        for (const ScenarioResult &r : s.scenarios) {
            QStringList row{s.subject, ReportText::scenarioTitle(r.scenario)};
            QString remark;
            if (!r.fatigue) {
                row << ReportText::dash() << ReportText::dash() << ReportText::dash() << ReportText::dash()
                    << ReportText::dash();
                remark = r.error.isEmpty() ? tr("no spectral indices") : r.error;
            } else {
                const emg::FatigueTrend &f = *r.fatigue;
                row << QString::number(f.lifts);
                row << (f.mdf.perLift ? slope(f.mdf.perLift->slope) : ReportText::dash());
                row << (f.mdf.perLift ? ciText(*f.mdf.perLift) : ReportText::dash());
                row << (f.mnf.perLift ? slope(f.mnf.perLift->slope) : ReportText::dash());
                row << (f.mdf.quarterChangePct ? tr("%1 %").arg(*f.mdf.quarterChangePct, 0, 'f', 1)
                                               : ReportText::dash());
                remark = QString::fromStdString(!f.mdf.perLift ? f.slopeAbsence() : f.ciAbsence());
            }
            anyRemark = anyRemark || !remark.isEmpty();
            row << remark;
            t.rows.append(row);
        }
    if (!anyRemark) {
        t.headers.removeLast();
        for (QStringList &row : t.rows)
            row.removeLast();
    }
    t.note = tr(
        "Least-squares slope of the median frequency (MDF) and mean frequency (MNF) of each included "
        "lift's band-passed EMG on the lift's number; CI from Student's t with n − 2 degrees of "
        "freedom. A falling MDF (negative slope) is the spectral sign of a tiring muscle. Change by quarter: "
        "mean MDF of the last quarter of the lifts against the first.");
    return t;
}

ReportTable FatigueText::comparisonTable(const TrialResult &result)
{
    ReportTable t;
    t.title = tr("MDF and MNF slopes (Hz per lift), assisted against unassisted, across subjects");
    t.headers = {tr("Condition"),
                 tr("Index"),
                 tr("n"),
                 tr("Assisted, mean ± SD"),
                 tr("Unassisted, mean ± SD"),
                 tr("Difference"),
                 tr("Paired t"),
                 tr("p (2-sided)")};
    t.numericColumns = {2, 3, 4, 5, 6, 7};
    QStringList remarks;
    const auto add = [&](const QString &condition, const std::optional<FatigueComparison> &c) {
        if (!c)
            return;
        for (const auto &[name, s] : {std::pair{tr("MDF"), &c->mdf}, std::pair{tr("MNF"), &c->mnf}}) {
            QString tText = ReportText::dash(), pText = ReportText::dash(), diff = ReportText::dash();
            if (s->test) {
                diff = slope(s->test->meanDifference);
                tText = std::isfinite(s->test->t) ? QStringLiteral("t(%1) = %2")
                                                        .arg(s->test->degreesOfFreedom)
                                                        .arg(s->test->t, 0, 'f', 2)
                                                  : tr("not defined");
                pText = ReportText::pValue(s->test->pTwoSided);
            }
            t.rows.append({condition, name, QString::number(s->subjects.size()), meanSd(s->assistedSummary),
                           meanSd(s->unassistedSummary), diff, tText, pText});
            if (!s->testUnavailable.isEmpty())
                remarks << tr("%1 %2: %3").arg(condition, name, s->testUnavailable);
            for (const QString &m : s->missing)
                remarks << tr("%1 %2 without %3").arg(condition, name, m);
        }
    };
    if (result.group) {
        add(tr("Loaded"), result.group->fatigueLoaded);
        add(tr("Unloaded"), result.group->fatigueUnloaded);
    }
    t.note =
        tr("Per subject in the group, the MDF (MNF) slope over the included lifts of the assisted and the "
           "unassisted run; difference = assisted − unassisted (positive: MDF falls more slowly with the "
           "suit); paired t-test across the subjects with both slopes. Hz per lift is the primary unit: "
           "lifts follow the cue, so a lift is the unit of work whatever the pacing.");
    if (t.rows.isEmpty())
        t.note += QLatin1Char(' ') + (hasFatigue(result)
                                          ? tr("No subject in the group has a fatigue trend: no comparison.")
                                          : tr("This result carries no MDF or MNF."));
    if (!remarks.isEmpty())
        t.note += QLatin1Char(' ') + remarks.join(QStringLiteral("; ")) + QLatin1Char('.');
    return t;
}

} // namespace sare::report
