#include "app/cli/EmgSpectralOutput.h"

#include <QJsonObject>

namespace sare::cli {

namespace {

constexpr double kSecondsPerMinute = 60.0;

QJsonValue optionalNumber(const std::optional<double> &v, double scale = 1.0)
{
    return v ? QJsonValue(*v * scale) : QJsonValue();
}

QJsonValue absence(const std::string &words)
{
    return words.empty() ? QJsonValue() : QJsonValue(QString::fromStdString(words));
}

// The regression on lift number (scale 1: Hz per lift) or on time (scale 60: Hz per minute).
QJsonValue fitJson(const std::optional<emg::LinearFit> &fit, double scale)
{
    if (!fit)
        return QJsonValue();
    return QJsonObject{{QStringLiteral("n"), qint64(fit->n)},
                       {QStringLiteral("slope"), fit->slope * scale},
                       {QStringLiteral("ci95_low"), optionalNumber(fit->ciLow, scale)},
                       {QStringLiteral("ci95_high"), optionalNumber(fit->ciHigh, scale)},
                       {QStringLiteral("intercept_hz"), fit->intercept}};
}

QJsonObject indexTrendJson(const emg::IndexTrend &t)
{
    return QJsonObject{{QStringLiteral("per_lift"), fitJson(t.perLift, 1.0)},
                       {QStringLiteral("per_minute"), fitJson(t.perSecond, kSecondsPerMinute)},
                       {QStringLiteral("quarter_change_pct"), optionalNumber(t.quarterChangePct)}};
}

QString shortNumber(double v)
{
    return QString::number(v, 'g', 4);
}

// "-1.23 Hz/lift [-1.5, -0.96]", or without the interval when it is absent.
QString fitText(const std::optional<emg::LinearFit> &fit, double scale, const QString &unit)
{
    QString text = QStringLiteral("%1 %2").arg(shortNumber(fit->slope * scale), unit);
    if (fit->ciLow && fit->ciHigh)
        text += QStringLiteral(" [%1, %2]")
                    .arg(shortNumber(*fit->ciLow * scale), shortNumber(*fit->ciHigh * scale));
    return text;
}

QString indexTrendText(const QString &name, const emg::IndexTrend &t, const emg::FatigueTrend &trend)
{
    if (!t.perLift || !t.perSecond)
        return QStringLiteral("    %1  no slope: %2\n")
            .arg(name, QString::fromStdString(trend.slopeAbsence()));
    QString text = QStringLiteral("    %1  %2, %3; ")
                       .arg(name, fitText(t.perLift, 1.0, QStringLiteral("Hz/lift")),
                            fitText(t.perSecond, kSecondsPerMinute, QStringLiteral("Hz/min")));
    text +=
        t.quarterChangePct
            ? QStringLiteral("first to last quarter %1 %\n").arg(shortNumber(*t.quarterChangePct))
            : QStringLiteral("no quarter change: %1\n").arg(QString::fromStdString(trend.quarterAbsence()));
    return text;
}

// Problems that every part of a channel shares with the whole channel.
bool channelWide(emg::SpectralProblem::Kind kind)
{
    return kind == emg::SpectralProblem::Kind::SampleRateTooLow ||
           kind == emg::SpectralProblem::Kind::NoBinInBand;
}

} // namespace

QString spectralChannelSubject(const QString &channel)
{
    return QStringLiteral("channel %1").arg(channel);
}

QString spectralLiftSubject(std::size_t liftIndex, const QString &channel)
{
    return QStringLiteral("lift %1 of channel %2").arg(liftIndex).arg(channel);
}

void insertSpectralJson(QJsonObject &object, const std::optional<emg::SpectralOutcome> &outcome,
                        const QString &subject)
{
    if (!outcome)
        return;
    if (outcome->indices) {
        object[QStringLiteral("mdf_hz")] = outcome->indices->mdfHz;
        object[QStringLiteral("mnf_hz")] = outcome->indices->mnfHz;
        object[QStringLiteral("spectral_problem")] = QJsonValue();
    } else {
        object[QStringLiteral("mdf_hz")] = QJsonValue();
        object[QStringLiteral("mnf_hz")] = QJsonValue();
        object[QStringLiteral("spectral_problem")] =
            QString::fromStdString(outcome->problem->describe(subject.toStdString()));
    }
}

QJsonValue fatigueJson(const std::optional<emg::FatigueTrend> &trend)
{
    if (!trend)
        return QJsonValue();
    return QJsonObject{{QStringLiteral("lifts"), qint64(trend->lifts)},
                       {QStringLiteral("confidence_level"), trend->confidenceLevel},
                       {QStringLiteral("mdf"), indexTrendJson(trend->mdf)},
                       {QStringLiteral("mnf"), indexTrendJson(trend->mnf)},
                       {QStringLiteral("slope_absence"), absence(trend->slopeAbsence())},
                       {QStringLiteral("ci_absence"), absence(trend->ciAbsence())},
                       {QStringLiteral("quarter_absence"), absence(trend->quarterAbsence())}};
}

QString spectralChannelText(const std::optional<emg::SpectralOutcome> &outcome)
{
    if (!outcome)
        return {};
    return QStringLiteral("  MDF %1 Hz  MNF %2 Hz")
        .arg(spectralCell(outcome, true), spectralCell(outcome, false));
}

QString spectralCell(const std::optional<emg::SpectralOutcome> &outcome, bool median)
{
    if (!outcome || !outcome->indices)
        return QStringLiteral("-");
    return QString::number(median ? outcome->indices->mdfHz : outcome->indices->mnfHz, 'f', 2);
}

QString fatigueText(const emg::ChannelLiftAnalysis &a)
{
    if (!a.spectral)
        return {};
    if (!a.fatigue)
        return QStringLiteral("  fatigue trend: no lifts\n");
    const emg::FatigueTrend &t = *a.fatigue;
    QString text =
        QStringLiteral("  fatigue trend over %1 lift%2 with MDF/MNF (least squares on lift number and "
                       "time, slope [%3 % CI]):\n")
            .arg(t.lifts)
            .arg(t.lifts == 1 ? "" : "s")
            .arg(shortNumber(100.0 * t.confidenceLevel));
    text += indexTrendText(QStringLiteral("MDF"), t.mdf, t);
    text += indexTrendText(QStringLiteral("MNF"), t.mnf, t);
    const std::string ci = t.ciAbsence();
    if (t.mdf.perLift && !ci.empty())
        text += QStringLiteral("    no confidence interval: %1\n").arg(QString::fromStdString(ci));
    return text;
}

QStringList spectralProblems(const QString &channel, const emg::ChannelLiftAnalysis &a)
{
    QStringList out;
    if (!a.spectral)
        return out;
    std::optional<emg::SpectralProblem::Kind> shared;
    if (a.spectral->problem) {
        out << QString::fromStdString(
            a.spectral->problem->describe(spectralChannelSubject(channel).toStdString()));
        if (channelWide(a.spectral->problem->kind))
            shared = a.spectral->problem->kind;
    }
    std::size_t repeated = 0;
    for (const emg::MeasuredLift &lift : a.lifts) {
        if (!lift.spectral || !lift.spectral->problem)
            continue;
        if (shared && lift.spectral->problem->kind == *shared) {
            ++repeated;
            continue;
        }
        out << QString::fromStdString(
            lift.spectral->problem->describe(spectralLiftSubject(lift.index, channel).toStdString()));
    }
    if (repeated > 0)
        out.first() += QStringLiteral("; %1 of its lifts %2 no MDF/MNF for the same reason")
                           .arg(repeated)
                           .arg(repeated == 1 ? "has" : "have");
    return out;
}

} // namespace sare::cli
