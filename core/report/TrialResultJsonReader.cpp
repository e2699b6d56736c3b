// trialResultFromJson: the strict reader of what TrialResultJson.cpp writes.
#include "core/report/TrialResultJson.h"

#include "core/report/FatigueJson.h"
#include "core/report/LiftDetailJson.h"

#include <QJsonArray>

#include <cmath>
#include <limits>
#include <stdexcept>

namespace sare::report {

namespace {

class Reader {
public:
    Reader(const QJsonObject &o, const QString &path) : m_o(o), m_path(path) {}

    [[noreturn]] void fail(const QString &field, const char *what) const
    {
        throw std::invalid_argument(
            QStringLiteral("trial result: %1 %2").arg(at(field), QLatin1String(what)).toStdString());
    }
    QString at(const QString &field) const { return m_path.isEmpty() ? field : m_path + '.' + field; }

    QJsonValue value(const QString &field) const
    {
        if (!m_o.contains(field))
            fail(field, "is missing");
        return m_o.value(field);
    }
    double number(const QString &field) const
    {
        const QJsonValue v = value(field);
        if (!v.isDouble())
            fail(field, "is not a number");
        return v.toDouble();
    }
    std::optional<double> optionalNumber(const QString &field) const
    {
        const QJsonValue v = value(field);
        if (v.isNull())
            return std::nullopt;
        return number(field);
    }
    double numberOrNaN(const QString &field) const // null stands for NaN / infinity
    {
        return optionalNumber(field).value_or(std::numeric_limits<double>::quiet_NaN());
    }
    int integer(const QString &field) const
    {
        const double x = number(field);
        if (x != std::floor(x) || std::fabs(x) > 1e9)
            fail(field, "is not a whole number");
        return int(x);
    }
    QString text(const QString &field) const
    {
        const QJsonValue v = value(field);
        if (!v.isString())
            fail(field, "is not a string");
        return v.toString();
    }
    QString optionalText(const QString &field) const
    {
        return value(field).isNull() ? QString() : text(field);
    }
    bool boolean(const QString &field) const
    {
        const QJsonValue v = value(field);
        if (!v.isBool())
            fail(field, "is not true or false");
        return v.toBool();
    }
    QJsonArray array(const QString &field) const
    {
        const QJsonValue v = value(field);
        if (!v.isArray())
            fail(field, "is not a list");
        return v.toArray();
    }
    Reader object(const QString &field) const
    {
        const QJsonValue v = value(field);
        if (!v.isObject())
            fail(field, "is not an object");
        return Reader(v.toObject(), at(field));
    }
    Reader element(const QJsonArray &a, const QString &field, qsizetype i) const
    {
        const QString where = at(field) + QStringLiteral("[%1]").arg(i);
        if (!a.at(i).isObject())
            throw std::invalid_argument(
                QStringLiteral("trial result: %1 is not an object").arg(where).toStdString());
        return Reader(a.at(i).toObject(), where);
    }
    bool isNull(const QString &field) const { return value(field).isNull(); }
    const QJsonObject &raw() const { return m_o; }
    const QString &path() const { return m_path; }
    std::vector<double> numbers(const QString &field) const
    {
        std::vector<double> out;
        for (const QJsonValue &v : array(field)) {
            if (!v.isDouble())
                fail(field, "holds a value that is not a number");
            out.push_back(v.toDouble());
        }
        return out;
    }
    trial::TrialScenario scenario(const QString &field) const
    {
        const auto s = trial::parseScenarioName(text(field));
        if (!s)
            fail(field, "is not a scenario name");
        return *s;
    }

private:
    QJsonObject m_o;
    QString m_path;
};

emg::SampleSummary summary(const Reader &r, double level)
{
    emg::SampleSummary s;
    s.n = std::size_t(r.integer(QStringLiteral("n")));
    s.mean = r.number(QStringLiteral("mean"));
    s.sd = r.optionalNumber(QStringLiteral("sd"));
    s.confidenceLevel = level;
    s.ciLow = r.optionalNumber(QStringLiteral("ci_low"));
    s.ciHigh = r.optionalNumber(QStringLiteral("ci_high"));
    if (s.ciLow && s.ciHigh)
        s.ciHalfWidth = (*s.ciHigh - *s.ciLow) / 2.0;
    return s;
}

std::optional<emg::SampleSummary> optionalSummary(const Reader &r, const QString &field, double level)
{
    if (r.isNull(field))
        return std::nullopt;
    return summary(r.object(field), level);
}

emg::MeasureResult measure(const Reader &r, double level)
{
    emg::MeasureResult m;
    m.efficiency = summary(r, level);
    if (!r.isNull(QStringLiteral("t_test"))) {
        const Reader t = r.object(QStringLiteral("t_test"));
        emg::PairedTTest tt;
        tt.n = std::size_t(t.integer(QStringLiteral("n")));
        tt.meanDifference = t.number(QStringLiteral("mean_difference"));
        tt.sdDifference = t.number(QStringLiteral("sd_difference"));
        tt.t = t.numberOrNaN(QStringLiteral("t"));
        tt.degreesOfFreedom = t.number(QStringLiteral("df"));
        tt.pTwoSided = t.numberOrNaN(QStringLiteral("p_two_sided"));
        m.tTest = tt;
    }
    return m;
}

ScenarioResult scenario(const Reader &r, double level)
{
    ScenarioResult s;
    s.scenario = r.scenario(QStringLiteral("scenario"));
    s.attempt = r.integer(QStringLiteral("attempt"));
    s.recording = r.text(QStringLiteral("recording"));
    s.channel = r.text(QStringLiteral("channel"));
    s.includedLifts = r.integer(QStringLiteral("lifts_included"));
    s.peak = optionalSummary(r, QStringLiteral("peak"), level);
    s.iemg = optionalSummary(r, QStringLiteral("iemg"), level);
    s.cycleMean = r.numbers(QStringLiteral("cycle_envelope_mean"));
    s.cycleSd = r.numbers(QStringLiteral("cycle_envelope_sd"));
    s.error = r.optionalText(QStringLiteral("error"));
    const QJsonArray lifts = r.array(QStringLiteral("lifts"));
    for (qsizetype i = 0; i < lifts.size(); ++i) {
        const Reader l = r.element(lifts, QStringLiteral("lifts"), i);
        LiftResult lr;
        lr.index = l.integer(QStringLiteral("index"));
        lr.startS = l.number(QStringLiteral("start_s"));
        lr.endS = l.number(QStringLiteral("end_s"));
        lr.peak = l.optionalNumber(QStringLiteral("peak"));
        lr.iemg = l.optionalNumber(QStringLiteral("iemg"));
        lr.included = l.boolean(QStringLiteral("included"));
        lr.exclusion = l.optionalText(QStringLiteral("exclusion"));
        readLiftDetail(l.raw(), l.path(), lr);
        readLiftSpectral(l.raw(), l.path(), lr);
        s.lifts.push_back(lr);
    }
    readScenarioDetail(r.raw(), r.path(), s);
    readScenarioFatigue(r.raw(), r.path(), level, s);
    return s;
}

std::optional<emg::EfficiencyPair> pair(const Reader &e, const QString &condition)
{
    const auto peak = e.optionalNumber(QStringLiteral("peak_") + condition);
    const auto iemg = e.optionalNumber(QStringLiteral("iemg_") + condition);
    if (!peak && !iemg)
        return std::nullopt;
    if (!peak || !iemg)
        e.fail(condition, "efficiency has one measure without the other");
    return emg::EfficiencyPair{*peak, *iemg};
}

emg::EmgPipelineSettings pipeline(const Reader &r)
{
    emg::EmgPipelineSettings p;
    p.bandPassLowHz = r.number(QStringLiteral("bandpass_low_hz"));
    p.bandPassHighHz = r.number(QStringLiteral("bandpass_high_hz"));
    p.bandPassOrder = r.integer(QStringLiteral("bandpass_order"));
    p.envelopeLowPassHz = r.number(QStringLiteral("envelope_lowpass_hz"));
    p.envelopeOrder = r.integer(QStringLiteral("envelope_order"));
    p.notchEnabled = r.boolean(QStringLiteral("notch_enabled"));
    p.notchHz = r.number(QStringLiteral("notch_hz"));
    p.notchQ = r.number(QStringLiteral("notch_q"));
    p.movingRmsWindowMs = r.number(QStringLiteral("moving_rms_window_ms"));
    return p;
}

} // namespace

TrialResult trialResultFromJson(const QJsonObject &json)
{
    const Reader root(json, {});
    if (root.text(QStringLiteral("format")) != QLatin1String("sare-trial-result"))
        root.fail(QStringLiteral("format"), "is not sare-trial-result");
    if (root.integer(QStringLiteral("version")) != kTrialResultJsonVersion)
        root.fail(QStringLiteral("version"), "is not a version this program reads");
    TrialResult r;
    r.protocol = root.text(QStringLiteral("protocol"));
    const QString norm = root.text(QStringLiteral("normalisation"));
    if (norm == emg::normalisationMethodName(emg::NormalisationMethod::Mvc))
        r.normalisation = emg::NormalisationMethod::Mvc;
    else if (norm != emg::normalisationMethodName(emg::NormalisationMethod::None))
        root.fail(QStringLiteral("normalisation"), "is not none or mvc");
    r.confidenceLevel = root.number(QStringLiteral("confidence_level"));
    r.pipeline = pipeline(root.object(QStringLiteral("pipeline")));
    readSpectralSettings(json, r); // absent in a result made before the spectral stage

    const QJsonArray subjects = root.array(QStringLiteral("subjects"));
    for (qsizetype i = 0; i < subjects.size(); ++i) {
        const Reader s = root.element(subjects, QStringLiteral("subjects"), i);
        SubjectResult sr;
        sr.subject = s.text(QStringLiteral("subject"));
        sr.subjectNumber = s.integer(QStringLiteral("subject_number"));
        sr.normalisationReference = s.number(QStringLiteral("normalisation_reference"));
        sr.inGroup = s.boolean(QStringLiteral("in_group"));
        const Reader e = s.object(QStringLiteral("efficiency"));
        sr.loaded = pair(e, QStringLiteral("loaded"));
        sr.unloaded = pair(e, QStringLiteral("unloaded"));
        const QJsonArray scenarios = s.array(QStringLiteral("scenarios"));
        for (qsizetype k = 0; k < scenarios.size(); ++k)
            sr.scenarios.push_back(
                scenario(s.element(scenarios, QStringLiteral("scenarios"), k), r.confidenceLevel));
        readSubjectPhaseEfficiency(s.raw(), s.path(), sr);
        r.subjects.push_back(sr);
    }
    if (!root.isNull(QStringLiteral("group"))) {
        const Reader g = root.object(QStringLiteral("group"));
        GroupResult gr;
        for (const QJsonValue &v : g.array(QStringLiteral("subjects")))
            gr.subjects.push_back(v.toString());
        const Reader e = g.object(QStringLiteral("efficiency"));
        gr.peakLoaded = measure(e.object(QStringLiteral("peak_loaded")), r.confidenceLevel);
        gr.peakUnloaded = measure(e.object(QStringLiteral("peak_unloaded")), r.confidenceLevel);
        gr.iemgLoaded = measure(e.object(QStringLiteral("iemg_loaded")), r.confidenceLevel);
        gr.iemgUnloaded = measure(e.object(QStringLiteral("iemg_unloaded")), r.confidenceLevel);
        readGroupPhaseEfficiency(g.raw(), g.path(), r.confidenceLevel, gr);
        readGroupFatigue(g.raw(), g.path(), r.confidenceLevel, gr);
        r.group = gr;
    }
    const QJsonArray exclusions = root.array(QStringLiteral("exclusions"));
    for (qsizetype i = 0; i < exclusions.size(); ++i) {
        const Reader x = root.element(exclusions, QStringLiteral("exclusions"), i);
        Exclusion ex;
        ex.subject = x.text(QStringLiteral("subject"));
        if (!x.isNull(QStringLiteral("scenario")))
            ex.scenario = x.scenario(QStringLiteral("scenario"));
        ex.lift = x.isNull(QStringLiteral("lift")) ? 0 : x.integer(QStringLiteral("lift"));
        ex.reason = x.text(QStringLiteral("reason"));
        r.exclusions.push_back(ex);
    }
    // Only in a result made with a studio database (schema 8 on).
    if (json.contains(QStringLiteral("audit_head")) && !root.isNull(QStringLiteral("audit_head"))) {
        const Reader h = root.object(QStringLiteral("audit_head"));
        AuditHeadMark mark;
        mark.databaseId = h.text(QStringLiteral("database_id"));
        mark.seq = h.integer(QStringLiteral("seq"));
        mark.mac = h.text(QStringLiteral("mac"));
        if (mark.seq < 0)
            h.fail(QStringLiteral("seq"), "is negative");
        r.auditHead = mark;
    }
    return r;
}

} // namespace sare::report
