#include "app/cli/EmgSummaryRows.h"

#include "app/cli/EmgSummaryOutput.h"

#include <QJsonDocument>

#include <charconv>
#include <optional>

namespace sare::cli {

namespace {

// The shortest text that reads back as the same double: all its digits, none invented.
void appendNumber(QByteArray &out, double v)
{
    char buffer[32];
    const auto r = std::to_chars(buffer, buffer + sizeof buffer, v);
    out.append(buffer, qsizetype(r.ptr - buffer));
}

void appendOptional(QByteArray &out, const std::optional<double> &v)
{
    if (v)
        appendNumber(out, *v);
}

// RFC 4180: a field holding a comma, quote or line break is quoted, its quotes doubled.
void appendText(QByteArray &out, const QString &text)
{
    QByteArray utf8 = text.toUtf8();
    if (utf8.contains(',') || utf8.contains('"') || utf8.contains('\n') || utf8.contains('\r')) {
        utf8.replace("\"", "\"\"");
        utf8 = '"' + utf8 + '"';
    }
    out += utf8;
}

void appendStatistics(QByteArray &out, const std::optional<emg::SampleSummary> &s)
{
    out += ',';
    if (s)
        appendNumber(out, s->mean);
    out += ',';
    if (s)
        appendOptional(out, s->sd);
}

} // namespace

QByteArray emgSummaryCsvHeader()
{
    return "file,channel,fs_hz,samples,peak,iemg,lifts,unit,format,start_offset_s,peak_time_s,"
           "lift_peak_mean,lift_peak_sd,lift_iemg_mean,lift_iemg_sd,lift_duration_mean_s,lift_duration_sd_s,"
           "iemg_cv,mdf_hz,mnf_hz\n";
}

QByteArray emgSummaryCsvRows(const QString &file, const EmgFileSummary &summary)
{
    QByteArray out;
    for (std::size_t k = 0; k < summary.results.size(); ++k) {
        const storage::Channel &c = summary.channel(k);
        const emg::ChannelLiftAnalysis &a = summary.results[k];
        appendText(out, file);
        out += ',';
        appendText(out, c.name);
        out += ',';
        appendNumber(out, c.sampleRateHz);
        out += ',' + QByteArray::number(qulonglong(c.samples.size())) + ',';
        appendNumber(out, a.processed.peak.value);
        out += ',';
        appendNumber(out, a.processed.iemg);
        out += ',' + QByteArray::number(qulonglong(a.lifts.size())) + ',';
        appendText(out, c.unit);
        out += ',';
        appendText(out, summary.recording.format);
        out += ',';
        appendNumber(out, c.startOffsetS);
        out += ',';
        appendNumber(out, c.startOffsetS + a.processed.peak.timeS);
        appendStatistics(out, a.peakAcrossLifts);
        appendStatistics(out, a.iemgAcrossLifts);
        appendStatistics(out, a.durationAcrossLifts);
        out += ',';
        appendOptional(out, a.iemgCv);
        // Empty without the spectral stage or with a reason (stderr has the reason).
        const bool indices = a.spectral && a.spectral->indices;
        out += ',';
        if (indices)
            appendNumber(out, a.spectral->indices->mdfHz);
        out += ',';
        if (indices)
            appendNumber(out, a.spectral->indices->mnfHz);
        out += '\n';
    }
    return out;
}

QByteArray emgSummaryJsonLines(const QString &file, const EmgFileSummary &summary, bool fatigue)
{
    QByteArray out;
    for (std::size_t k = 0; k < summary.results.size(); ++k) {
        QJsonObject o = channelJson(summary.channel(k), summary.results[k], fatigue);
        o[QStringLiteral("file")] = file;
        out += QJsonDocument(o).toJson(QJsonDocument::Compact) + '\n';
    }
    return out;
}

} // namespace sare::cli
