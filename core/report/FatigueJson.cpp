#include "core/report/FatigueJson.h"

#include "core/report/SampleSummaryJson.h"

#include "core/report/JsonFields.h"

#include <QJsonArray>
#include <QJsonValue>

#include <cmath>
#include <limits>

namespace sare::report {

namespace {

QJsonValue optional(const std::optional<double> &v)
{
    return v && std::isfinite(*v) ? QJsonValue(*v) : QJsonValue();
}

QJsonValue optionalText(const std::string &s)
{
    return s.empty() ? QJsonValue() : QJsonValue(QString::fromStdString(s));
}

QJsonValue optionalText(const QString &s)
{
    return s.isEmpty() ? QJsonValue() : QJsonValue(s);
}

// JSON has no NaN or infinity: such a t or p (identical or all-zero differences) is null.
QJsonValue finite(double v)
{
    return std::isfinite(v) ? QJsonValue(v) : QJsonValue();
}

QJsonValue fitJson(const std::optional<emg::LinearFit> &f)
{
    if (!f)
        return QJsonValue();
    return QJsonObject{{"n", qint64(f->n)},
                       {"slope", f->slope},
                       {"intercept", f->intercept},
                       {"ci_low", optional(f->ciLow)},
                       {"ci_high", optional(f->ciHigh)}};
}

QJsonObject indexTrendJson(const emg::IndexTrend &t)
{
    return {{"per_lift", fitJson(t.perLift)},
            {"per_second", fitJson(t.perSecond)},
            {"quarter_change_pct", optional(t.quarterChangePct)}};
}

QJsonValue slopeComparisonJson(const SlopeComparison &c)
{
    QJsonArray subjects, assisted, unassisted;
    for (std::size_t i = 0; i < c.subjects.size(); ++i) {
        subjects.append(c.subjects[i]);
        assisted.append(c.assisted[i]);
        unassisted.append(c.unassisted[i]);
    }
    QJsonValue test;
    if (c.test)
        test = QJsonObject{{"n", qint64(c.test->n)},
                           {"mean_difference", c.test->meanDifference},
                           {"sd_difference", c.test->sdDifference},
                           {"t", finite(c.test->t)},
                           {"df", c.test->degreesOfFreedom},
                           {"p_two_sided", finite(c.test->pTwoSided)}};
    return QJsonObject{{"n", int(c.subjects.size())},
                       {"subjects", subjects},
                       {"assisted", assisted},
                       {"unassisted", unassisted},
                       {"assisted_summary", sampleSummaryJson(c.assistedSummary)},
                       {"unassisted_summary", sampleSummaryJson(c.unassistedSummary)},
                       {"t_test", test},
                       {"t_test_unavailable", optionalText(c.testUnavailable)},
                       {"missing", QJsonArray::fromStringList(c.missing)}};
}

QJsonValue comparisonJson(const std::optional<FatigueComparison> &c)
{
    if (!c)
        return QJsonValue();
    return QJsonObject{{"unit", "Hz per lift"},
                       {"mdf_per_lift", slopeComparisonJson(c->mdf)},
                       {"mnf_per_lift", slopeComparisonJson(c->mnf)}};
}

std::optional<emg::LinearFit> readFit(const JsonFields &parent, const QString &field)
{
    if (parent.isNull(field))
        return std::nullopt;
    const JsonFields f = parent.object(field);
    emg::LinearFit fit;
    fit.n = std::size_t(f.count("n"));
    fit.slope = f.number("slope");
    fit.intercept = f.number("intercept");
    fit.ciLow = f.optionalNumber("ci_low");
    fit.ciHigh = f.optionalNumber("ci_high");
    return fit;
}

emg::IndexTrend readIndexTrend(const JsonFields &f)
{
    emg::IndexTrend t;
    t.perLift = readFit(f, "per_lift");
    t.perSecond = readFit(f, "per_second");
    t.quarterChangePct = f.optionalNumber("quarter_change_pct");
    return t;
}

std::vector<double> readNumbers(const JsonFields &f, const QString &field)
{
    std::vector<double> out;
    for (const QJsonValue &v : f.array(field, -1)) {
        if (!v.isDouble())
            f.fail(field, "holds a value that is not a number");
        out.push_back(v.toDouble());
    }
    return out;
}

QStringList readTexts(const JsonFields &f, const QString &field)
{
    QStringList out;
    for (const QJsonValue &v : f.array(field, -1)) {
        if (!v.isString())
            f.fail(field, "holds a value that is not a string");
        out << v.toString();
    }
    return out;
}

SlopeComparison readSlopeComparison(const JsonFields &f, double level)
{
    SlopeComparison c;
    for (const QString &s : readTexts(f, "subjects"))
        c.subjects.push_back(s);
    c.assisted = readNumbers(f, "assisted");
    c.unassisted = readNumbers(f, "unassisted");
    if (c.assisted.size() != c.subjects.size() || c.unassisted.size() != c.subjects.size() ||
        f.count("n") != int(c.subjects.size()))
        f.fail("subjects", "does not match assisted, unassisted and n in length");
    c.assistedSummary = readSampleSummary(f, "assisted_summary", level);
    c.unassistedSummary = readSampleSummary(f, "unassisted_summary", level);
    if (!f.isNull("t_test")) {
        const JsonFields t = f.object("t_test");
        const double nan = std::numeric_limits<double>::quiet_NaN();
        emg::PairedTTest tt;
        tt.n = std::size_t(t.count("n"));
        tt.meanDifference = t.number("mean_difference");
        tt.sdDifference = t.number("sd_difference");
        tt.t = t.optionalNumber("t").value_or(nan);
        tt.degreesOfFreedom = t.number("df");
        tt.pTwoSided = t.optionalNumber("p_two_sided").value_or(nan);
        c.test = tt;
    }
    c.testUnavailable = QString::fromStdString(f.optionalText("t_test_unavailable"));
    c.missing = readTexts(f, "missing");
    return c;
}

std::optional<FatigueComparison> readComparison(const JsonFields &parent, const QString &field, double level)
{
    if (parent.isNull(field))
        return std::nullopt;
    const JsonFields f = parent.object(field);
    return FatigueComparison{readSlopeComparison(f.object("mdf_per_lift"), level),
                             readSlopeComparison(f.object("mnf_per_lift"), level)};
}

} // namespace

void insertSpectralSettings(QJsonObject &root, const TrialResult &result)
{
    if (result.spectral)
        root.insert("spectral", result.spectral->toJson());
}

void insertLiftSpectral(QJsonObject &lift, const LiftResult &l, bool resultHasSpectral)
{
    if (!resultHasSpectral)
        return;
    lift.insert("mdf_hz", optional(l.mdfHz));
    lift.insert("mnf_hz", optional(l.mnfHz));
    lift.insert("spectral_problem", l.mdfHz ? QJsonValue() : optionalText(l.spectralUnavailable));
}

void insertScenarioFatigue(QJsonObject &scenario, const ScenarioResult &r)
{
    if (!r.fatigue)
        return;
    const emg::FatigueTrend &t = *r.fatigue;
    scenario.insert("fatigue", QJsonObject{{"lifts", qint64(t.lifts)},
                                           {"mdf", indexTrendJson(t.mdf)},
                                           {"mnf", indexTrendJson(t.mnf)},
                                           {"slope_unavailable", optionalText(t.slopeAbsence())},
                                           {"ci_unavailable", optionalText(t.ciAbsence())},
                                           {"quarter_unavailable", optionalText(t.quarterAbsence())}});
}

void insertGroupFatigue(QJsonObject &group, const GroupResult &g)
{
    if (!g.fatigueLoaded && !g.fatigueUnloaded)
        return;
    group.insert("fatigue", QJsonObject{{"loaded", comparisonJson(g.fatigueLoaded)},
                                        {"unloaded", comparisonJson(g.fatigueUnloaded)}});
}

void readSpectralSettings(const QJsonObject &root, TrialResult &result)
{
    if (!root.contains("spectral"))
        return;
    const JsonFields f = JsonFields(root, QString()).object("spectral");
    emg::SpectralFatigueSettings s;
    s.windowS = f.number("window_s");
    s.overlapFraction = f.number("overlap_fraction");
    s.bandLowHz = f.number("band_low_hz");
    s.bandHighHz = f.number("band_high_hz");
    s.minimumWindows = std::size_t(f.count("minimum_windows"));
    try {
        s.validate();
    } catch (const std::invalid_argument &e) {
        throw std::invalid_argument(std::string("trial result: spectral: ") + e.what());
    }
    result.spectral = s;
}

void readLiftSpectral(const QJsonObject &lift, const QString &where, LiftResult &l)
{
    if (!lift.contains("mdf_hz"))
        return;
    const JsonFields f(lift, where);
    l.mdfHz = f.optionalNumber("mdf_hz");
    l.mnfHz = f.optionalNumber("mnf_hz");
    if (l.mdfHz.has_value() != l.mnfHz.has_value())
        f.fail("mdf_hz", "is given without mnf_hz or the other way round");
    l.spectralUnavailable = QString::fromStdString(f.optionalText("spectral_problem"));
}

void readScenarioFatigue(const QJsonObject &scenario, const QString &where, double confidenceLevel,
                         ScenarioResult &r)
{
    if (!scenario.contains("fatigue"))
        return;
    const JsonFields f = JsonFields(scenario, where).object("fatigue");
    emg::FatigueTrend t;
    t.lifts = std::size_t(f.count("lifts"));
    t.confidenceLevel = confidenceLevel;
    t.mdf = readIndexTrend(f.object("mdf"));
    t.mnf = readIndexTrend(f.object("mnf"));
    r.fatigue = t;
}

void readGroupFatigue(const QJsonObject &group, const QString &where, double confidenceLevel, GroupResult &g)
{
    if (!group.contains("fatigue"))
        return;
    const JsonFields f = JsonFields(group, where).object("fatigue");
    g.fatigueLoaded = readComparison(f, "loaded", confidenceLevel);
    g.fatigueUnloaded = readComparison(f, "unloaded", confidenceLevel);
}

} // namespace sare::report
