#include "core/report/SampleSummaryJson.h"

namespace sare::report {

namespace {
QJsonValue optional(const std::optional<double> &v)
{
    return v ? QJsonValue(*v) : QJsonValue();
}
} // namespace

QJsonObject sampleSummaryJson(const emg::SampleSummary &s)
{
    return {{"n", qint64(s.n)},
            {"mean", s.mean},
            {"sd", optional(s.sd)},
            {"ci_low", optional(s.ciLow)},
            {"ci_high", optional(s.ciHigh)}};
}

QJsonValue sampleSummaryJson(const std::optional<emg::SampleSummary> &s)
{
    return s ? QJsonValue(sampleSummaryJson(*s)) : QJsonValue();
}

std::optional<emg::SampleSummary> readSampleSummary(const QJsonValue &v, const QString &where, double level)
{
    if (v.isNull())
        return std::nullopt;
    if (!v.isObject())
        throw std::invalid_argument(
            QStringLiteral("trial result: %1 is not an object").arg(where).toStdString());
    const JsonFields f(v.toObject(), where);
    emg::SampleSummary s;
    s.n = std::size_t(f.count("n"));
    s.mean = f.number("mean");
    s.sd = f.optionalNumber("sd");
    s.confidenceLevel = level;
    s.ciLow = f.optionalNumber("ci_low");
    s.ciHigh = f.optionalNumber("ci_high");
    if (s.ciLow && s.ciHigh)
        s.ciHalfWidth = (*s.ciHigh - *s.ciLow) / 2.0;
    return s;
}

std::optional<emg::SampleSummary> readSampleSummary(const JsonFields &parent, const QString &field,
                                                    double level)
{
    return readSampleSummary(parent.value(field), parent.at(field), level);
}

} // namespace sare::report
