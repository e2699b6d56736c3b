#include "core/report/TrialResultCsv.h"

#include "core/report/ShamEfficiency.h"

#include <QStringList>

#include <cmath>

namespace sare::report {

namespace {

QString number(double v)
{
    return std::isfinite(v) ? QString::number(v, 'g', 17) : QString();
}

QString number(const std::optional<double> &v)
{
    return v ? number(*v) : QString();
}

// RFC 4180: quote a field holding a comma, quote or line break.
QString field(const QString &text)
{
    if (!text.contains(QLatin1Char(',')) && !text.contains(QLatin1Char('"')) &&
        !text.contains(QLatin1Char('\n')) && !text.contains(QLatin1Char('\r')))
        return text;
    QString quoted = text;
    quoted.replace(QLatin1String("\""), QLatin1String("\"\""));
    return QLatin1Char('"') + quoted + QLatin1Char('"');
}

struct Row {
    Row(const QString &level_, const QString &subject_, const QString &scenario_, const QString &attempt_,
        const QString &lift_, const QString &measure_ = {})
        : level(level_), subject(subject_), scenario(scenario_), attempt(attempt_), lift(lift_),
          measure(measure_)
    {
    }
    QString level, subject, scenario, attempt, lift, measure;
    QString value, n, sd, ciLow, ciHigh, t, df, p, included, note;
    QString site; // a level "site" row's site; other rows look theirs up by subject
    // With `sites`, the site first and the subject's own code (a pooled result's CSV).
    QString text(const CsvSites *sites) const
    {
        QString code = subject;
        QString siteName = site;
        if (sites && siteName.isEmpty()) {
            const auto it = sites->subjects.constFind(subject);
            if (it != sites->subjects.constEnd()) {
                siteName = it->first;
                code = it->second;
            }
        }
        const QStringList f{level, code,  scenario, attempt, lift, measure, value,    n,
                            sd,    ciLow, ciHigh,   t,       df,   p,       included, note};
        QStringList out;
        if (sites)
            out << field(siteName);
        for (const QString &s : f)
            out << field(s);
        return out.join(QLatin1Char(',')) + QLatin1Char('\n');
    }
};

void summary(Row &r, const emg::SampleSummary &s)
{
    r.value = number(s.mean);
    r.n = QString::number(s.n);
    r.sd = number(s.sd);
    r.ciLow = number(s.ciLow);
    r.ciHigh = number(s.ciHigh);
}

// E_sham (ShamEfficiency.h) as rows of measure sham_efficiency.*: per subject, then across them.
QString shamRows(const ShamEfficiency &sham, const CsvSites *sites)
{
    const std::pair<const char *, std::optional<double> ShamSubject::*> perSubject[] = {
        {"peak_loaded", &ShamSubject::peakLoaded},
        {"peak_unloaded", &ShamSubject::peakUnloaded},
        {"iemg_loaded", &ShamSubject::iemgLoaded},
        {"iemg_unloaded", &ShamSubject::iemgUnloaded}};
    QString out;
    for (const ShamSubject &s : sham.subjects)
        for (const auto &[measure, field] : perSubject) {
            Row r(QStringLiteral("subject"), s.subject, {}, {}, {},
                  QStringLiteral("sham_efficiency.") + QLatin1String(measure));
            r.value = number(s.*field);
            out += r.text(sites);
        }
    const std::pair<const char *, const std::optional<emg::SampleSummary> *> across[] = {
        {"peak_loaded", &sham.peakLoaded},
        {"peak_unloaded", &sham.peakUnloaded},
        {"iemg_loaded", &sham.iemgLoaded},
        {"iemg_unloaded", &sham.iemgUnloaded}};
    for (const auto &[measure, m] : across) {
        Row r(QStringLiteral("group"), {}, {}, {}, {},
              QStringLiteral("sham_efficiency.") + QLatin1String(measure));
        if (*m)
            summary(r, **m);
        out += r.text(sites);
    }
    return out;
}

// The four E measures of a group: mean, n, SD, CI and the paired t-test.
QString groupRows(const GroupResult &g, const QString &level, const QString &site, const CsvSites *sites)
{
    QString out;
    const auto group = [&](const QString &measure, const emg::MeasureResult &m) {
        Row r(level, {}, {}, {}, {}, QStringLiteral("efficiency.") + measure);
        r.site = site;
        summary(r, m.efficiency);
        if (m.tTest) {
            r.t = number(m.tTest->t);
            r.df = number(m.tTest->degreesOfFreedom);
            r.p = number(m.tTest->pTwoSided);
        }
        out += r.text(sites);
    };
    group(QStringLiteral("peak_loaded"), g.peakLoaded);
    group(QStringLiteral("peak_unloaded"), g.peakUnloaded);
    group(QStringLiteral("iemg_loaded"), g.iemgLoaded);
    group(QStringLiteral("iemg_unloaded"), g.iemgUnloaded);
    return out;
}

// A run's MDF and MNF trend (docs/reports.md, "Fatigue"): slopes with n and CI, quarter change.
QString fatigueRows(const SubjectResult &s, const ScenarioResult &sc, const CsvSites *sites)
{
    QString out;
    const emg::FatigueTrend &t = *sc.fatigue;
    const QString name = trial::scenarioName(sc.scenario);
    const QString attempt = QString::number(sc.attempt);
    for (const auto &[index, trend] : {std::pair{"mdf", &t.mdf}, std::pair{"mnf", &t.mnf}}) {
        const QString prefix = QStringLiteral("fatigue.") + QLatin1String(index);
        for (const auto &[unit, fit] :
             {std::pair{"_hz_per_lift", &trend->perLift}, std::pair{"_hz_per_s", &trend->perSecond}}) {
            Row r(QStringLiteral("scenario"), s.subject, name, attempt, {}, prefix + QLatin1String(unit));
            if (*fit) {
                r.value = number((*fit)->slope);
                r.n = QString::number((*fit)->n);
                r.ciLow = number((*fit)->ciLow);
                r.ciHigh = number((*fit)->ciHigh);
            }
            r.note = QString::fromStdString(*fit ? t.ciAbsence() : t.slopeAbsence());
            out += r.text(sites);
        }
        Row q(QStringLiteral("scenario"), s.subject, name, attempt, {},
              prefix + QStringLiteral("_quarter_change_pct"));
        q.value = number(trend->quarterChangePct);
        q.n = QString::number(t.lifts);
        q.note = QString::fromStdString(t.quarterAbsence());
        out += q.text(sites);
    }
    return out;
}

// The group's MDF and MNF slopes per load condition: each condition's mean, then the paired test.
QString groupFatigueRows(const GroupResult &g, const QString &level, const QString &site,
                         const CsvSites *sites)
{
    QString out;
    for (const auto &[condition, comparison] :
         {std::pair{"loaded", &g.fatigueLoaded}, std::pair{"unloaded", &g.fatigueUnloaded}}) {
        if (!*comparison)
            continue;
        for (const auto &[index, c] :
             {std::pair{"mdf", &(*comparison)->mdf}, std::pair{"mnf", &(*comparison)->mnf}}) {
            const QString measure = QStringLiteral("fatigue.%1_hz_per_lift_%2.").arg(index, condition);
            for (const auto &[arm, summary_] : {std::pair{"assisted", &c->assistedSummary},
                                                std::pair{"unassisted", &c->unassistedSummary}}) {
                Row r(level, {}, {}, {}, {}, measure + QLatin1String(arm));
                r.site = site;
                if (*summary_)
                    summary(r, **summary_);
                r.note = c->missing.join(QStringLiteral("; "));
                out += r.text(sites);
            }
            Row d(level, {}, {}, {}, {}, measure + QStringLiteral("difference"));
            d.site = site;
            if (c->test) {
                d.value = number(c->test->meanDifference);
                d.n = QString::number(c->test->n);
                d.sd = number(c->test->sdDifference);
                d.t = number(c->test->t);
                d.df = number(c->test->degreesOfFreedom);
                d.p = number(c->test->pTwoSided);
            }
            d.note = c->testUnavailable;
            out += d.text(sites);
        }
    }
    return out;
}

QByteArray writeCsv(const TrialResult &result, const CsvSites *sites)
{
    QString out =
        QString::fromLatin1(sites ? "site," : "") +
        QStringLiteral(
            "level,subject,scenario,attempt,lift,measure,value,n,sd,ci_low,ci_high,t,df,p,included,note\n");
    for (const SubjectResult &s : result.subjects) {
        for (const ScenarioResult &sc : s.scenarios) {
            const QString name = trial::scenarioName(sc.scenario);
            const QString attempt = QString::number(sc.attempt);
            for (const LiftResult &l : sc.lifts)
                for (const bool peak : {true, false}) {
                    Row r(QStringLiteral("lift"), s.subject, name, attempt, QString::number(l.index),
                          peak ? QStringLiteral("peak") : QStringLiteral("iemg"));
                    r.value = number(peak ? l.peak : l.iemg);
                    r.included = l.included ? QStringLiteral("1") : QStringLiteral("0");
                    r.note = l.exclusion;
                    out += r.text(sites);
                }
            if (result.spectral)
                for (const LiftResult &l : sc.lifts)
                    for (const bool mdf : {true, false}) {
                        Row r(QStringLiteral("lift"), s.subject, name, attempt, QString::number(l.index),
                              mdf ? QStringLiteral("mdf_hz") : QStringLiteral("mnf_hz"));
                        r.value = number(mdf ? l.mdfHz : l.mnfHz);
                        r.included = l.included ? QStringLiteral("1") : QStringLiteral("0");
                        r.note = l.mdfHz ? l.exclusion : l.spectralUnavailable;
                        out += r.text(sites);
                    }
            for (const bool peak : {true, false}) {
                Row r(QStringLiteral("scenario"), s.subject, name, attempt, {},
                      peak ? QStringLiteral("peak") : QStringLiteral("iemg"));
                const auto &m = peak ? sc.peak : sc.iemg;
                if (m)
                    summary(r, *m);
                r.note = sc.error;
                out += r.text(sites);
            }
            if (sc.fatigue)
                out += fatigueRows(s, sc, sites);
        }
        const auto efficiency = [&](const QString &measure, const std::optional<emg::EfficiencyPair> &pair,
                                    bool peak) {
            Row r(QStringLiteral("subject"), s.subject, {}, {}, {}, QStringLiteral("efficiency.") + measure);
            if (pair)
                r.value = number(peak ? pair->peak : pair->iemg);
            out += r.text(sites);
        };
        efficiency(QStringLiteral("peak_loaded"), s.loaded, true);
        efficiency(QStringLiteral("peak_unloaded"), s.unloaded, true);
        efficiency(QStringLiteral("iemg_loaded"), s.loaded, false);
        efficiency(QStringLiteral("iemg_unloaded"), s.unloaded, false);
    }
    if (result.group) {
        out += groupRows(*result.group, QStringLiteral("group"), {}, sites);
        out += groupFatigueRows(*result.group, QStringLiteral("group"), {}, sites);
    }
    if (sites)
        for (const auto &[site, group] : sites->groups)
            if (group) {
                out += groupRows(*group, QStringLiteral("site"), site, sites);
                out += groupFatigueRows(*group, QStringLiteral("site"), site, sites);
            }
    if (hasShamRuns(result))
        out += shamRows(shamEfficiencyOf(result), sites);
    for (const Exclusion &e : result.exclusions) {
        Row r(QStringLiteral("exclusion"), e.subject,
              e.scenario ? trial::scenarioName(*e.scenario) : QString(), {},
              e.lift ? QString::number(e.lift) : QString());
        r.note = e.reason;
        out += r.text(sites);
    }
    return out.toUtf8();
}

} // namespace

QByteArray toCsv(const TrialResult &result)
{
    return writeCsv(result, nullptr);
}

QByteArray toCsv(const TrialResult &result, const CsvSites &sites)
{
    return writeCsv(result, &sites);
}

} // namespace sare::report
