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
            for (const bool peak : {true, false}) {
                Row r(QStringLiteral("scenario"), s.subject, name, attempt, {},
                      peak ? QStringLiteral("peak") : QStringLiteral("iemg"));
                const auto &m = peak ? sc.peak : sc.iemg;
                if (m)
                    summary(r, *m);
                r.note = sc.error;
                out += r.text(sites);
            }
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
    if (result.group)
        out += groupRows(*result.group, QStringLiteral("group"), {}, sites);
    if (sites)
        for (const auto &[site, group] : sites->groups)
            if (group)
                out += groupRows(*group, QStringLiteral("site"), site, sites);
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
