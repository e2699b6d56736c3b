// sare emg channels FILE: what an importer reads from a recording.
// sare bench import: importer throughput on generated LabChart text and CSV.

#include "app/cli/CommandLine.h"
#include "app/cli/Commands.h"
#include "app/cli/Output.h"
#include "core/storage/ImportBenchmark.h"
#include "core/storage/ImportError.h"
#include "core/storage/RecordingReader.h"

#include <QJsonArray>
#include <QJsonObject>
#include <QTemporaryDir>
#include <cmath>

namespace sare::cli {

namespace {

const char *const kChannelsUsage =
    R"(usage: sare emg channels FILE [--format auto|csv|labchart|edf] [--fs HZ] [--json]

Reads FILE (LabChart text export, EDF/EDF+ or CSV; format detected from the
content unless --format says) and prints its format, start time and, per
channel, name, unit, fs_hz, samples, duration_s, min and max, then the number
of events (comments, annotations).
  --fs HZ     sample rate of a CSV without a time/time_s column)";

const char *const kBenchUsage = R"(usage: sare bench import [--megabytes N] [--json]

Writes a LabChart-style text export and a CSV of about N megabytes (default
200) into a temporary directory, reads each back and prints megabytes, seconds
and mb_per_s per format (wall clock), and cpu_seconds, mb_per_cpu_s (CPU time of
the reading thread, the one-core figure on a busy machine). Build in Release.)";

QJsonValue numberOrNull(double v)
{
    return std::isfinite(v) ? QJsonValue(v) : QJsonValue(QJsonValue::Null);
}

QString startText(const storage::Recording &rec)
{
    return rec.start.isValid() ? rec.start.toString(QStringLiteral("yyyy-MM-ddTHH:mm:ss.zzz")) : QString();
}

QJsonObject channelsJson(const storage::Recording &rec)
{
    QJsonArray channels;
    for (const storage::Channel &c : rec.channels) {
        const storage::SampleExtremes e = storage::sampleExtremes(c);
        channels.append(QJsonObject{{QStringLiteral("name"), c.name},
                                    {QStringLiteral("unit"), c.unit},
                                    {QStringLiteral("fs_hz"), c.sampleRateHz},
                                    {QStringLiteral("samples"), qint64(c.samples.size())},
                                    {QStringLiteral("duration_s"), c.durationS()},
                                    {QStringLiteral("start_offset_s"), c.startOffsetS},
                                    {QStringLiteral("min"), numberOrNull(e.min)},
                                    {QStringLiteral("max"), numberOrNull(e.max)},
                                    {QStringLiteral("gap_samples"), qint64(c.gapSamples)}});
    }
    return QJsonObject{
        {QStringLiteral("file"), rec.sourcePath},
        {QStringLiteral("format"), rec.format},
        {QStringLiteral("start"), rec.start.isValid() ? QJsonValue(startText(rec)) : QJsonValue()},
        {QStringLiteral("channels"), channels},
        {QStringLiteral("events"), qint64(rec.events.size())},
        {QStringLiteral("blocks"), qint64(rec.blocks.size())}};
}

QString channelsText(const storage::Recording &rec)
{
    QString out = QStringLiteral("file: %1\nformat: %2\nstart: %3\nchannels: %4\n")
                      .arg(rec.sourcePath, rec.format,
                           rec.start.isValid() ? startText(rec) : QStringLiteral("(not stated)"))
                      .arg(rec.channels.size());
    out += QStringLiteral("  %1 %2 %3 %4 %5 %6 %7\n")
               .arg(QStringLiteral("name"), -20)
               .arg(QStringLiteral("unit"), -8)
               .arg(QStringLiteral("fs_hz"), 10)
               .arg(QStringLiteral("samples"), 10)
               .arg(QStringLiteral("duration_s"), 11)
               .arg(QStringLiteral("min"), 12)
               .arg(QStringLiteral("max"), 12);
    for (const storage::Channel &c : rec.channels) {
        const storage::SampleExtremes e = storage::sampleExtremes(c);
        out += QStringLiteral("  %1 %2 %3 %4 %5 %6 %7\n")
                   .arg(c.name, -20)
                   .arg(c.unit.isEmpty() ? QStringLiteral("-") : c.unit, -8)
                   .arg(c.sampleRateHz, 10, 'g', 8)
                   .arg(qint64(c.samples.size()), 10)
                   .arg(c.durationS(), 11, 'f', 3)
                   .arg(e.min, 12, 'g', 7)
                   .arg(e.max, 12, 'g', 7);
    }
    out += QStringLiteral("events: %1\n").arg(rec.events.size());
    if (rec.blocks.size() > 1)
        out += QStringLiteral("blocks: %1\n").arg(rec.blocks.size());
    return out;
}

} // namespace

int runEmgChannels(const QStringList &args)
{
    const QString usage = QString::fromUtf8(kChannelsUsage);
    storage::ImportOptions options;
    QString path;
    bool json = false;
    try {
        const CommandLine cl(args, {QStringLiteral("format"), QStringLiteral("fs")},
                             {QStringLiteral("json"), QStringLiteral("help")});
        if (cl.flag(QStringLiteral("help"))) {
            printText(usage);
            return ExitOk;
        }
        if (cl.positional().size() != 1)
            throw UsageError(cl.positional().isEmpty()
                                 ? QStringLiteral("missing FILE")
                                 : QStringLiteral("expected one FILE, got %1").arg(cl.positional().size()));
        path = cl.positional().first();
        const QString formatName = cl.text(QStringLiteral("format"), QStringLiteral("auto"));
        const auto format = storage::importFormatFromName(formatName);
        if (!format)
            throw UsageError(
                QStringLiteral("--format: '%1' is not one of auto, csv, labchart, edf").arg(formatName));
        options.format = *format;
        options.fsHz = cl.number(QStringLiteral("fs"), 0.0, 1e-6, 1e9);
        json = cl.flag(QStringLiteral("json"));
    } catch (const UsageError &e) {
        return usageFailure(e.message(), usage);
    }
    try {
        const storage::Recording rec = storage::RecordingReader(options).read(path);
        if (json)
            printJson(channelsJson(rec));
        else
            printText(channelsText(rec));
        return ExitOk;
    } catch (const storage::ImportError &e) {
        return runtimeFailure(e.text());
    }
}

int runBenchImport(const QStringList &args)
{
    const QString usage = QString::fromUtf8(kBenchUsage);
    double megabytes = 200;
    bool json = false;
    try {
        const CommandLine cl(args, {QStringLiteral("megabytes")},
                             {QStringLiteral("json"), QStringLiteral("help")});
        if (cl.flag(QStringLiteral("help"))) {
            printText(usage);
            return ExitOk;
        }
        if (!cl.positional().isEmpty())
            throw UsageError(QStringLiteral("unexpected argument '%1'").arg(cl.positional().first()));
        megabytes = cl.number(QStringLiteral("megabytes"), 200.0, 0.01, 4000.0);
        json = cl.flag(QStringLiteral("json"));
    } catch (const UsageError &e) {
        return usageFailure(e.message(), usage);
    }
    const QTemporaryDir dir;
    if (!dir.isValid())
        return runtimeFailure(
            QStringLiteral("cannot create a temporary directory: %1").arg(dir.errorString()));
    std::vector<storage::ImportBenchmarkResult> results;
    try {
        results = storage::ImportBenchmark().run(dir.path(), megabytes);
    } catch (const std::exception &e) {
        return runtimeFailure(QString::fromUtf8(e.what()));
    }
    if (json) {
        QJsonArray formats;
        for (const auto &r : results)
            formats.append(QJsonObject{{QStringLiteral("format"), r.format},
                                       {QStringLiteral("megabytes"), r.megabytes},
                                       {QStringLiteral("seconds"), r.seconds},
                                       {QStringLiteral("mb_per_s"), r.mbPerS},
                                       {QStringLiteral("cpu_seconds"), r.cpuSeconds},
                                       {QStringLiteral("mb_per_cpu_s"), r.mbPerCpuS},
                                       {QStringLiteral("samples"), r.samples}});
        printJson(QJsonObject{{QStringLiteral("megabytes_requested"), megabytes},
                              {QStringLiteral("formats"), formats}});
        return ExitOk;
    }
    QString out;
    for (const auto &r : results)
        out += QStringLiteral("%1: %2 MB in %3 s = %4 MB/s (CPU %5 s = %6 MB/s; %7 samples)\n")
                   .arg(r.format, -8)
                   .arg(r.megabytes, 0, 'f', 1)
                   .arg(r.seconds, 0, 'f', 3)
                   .arg(r.mbPerS, 0, 'f', 1)
                   .arg(r.cpuSeconds, 0, 'f', 3)
                   .arg(r.mbPerCpuS, 0, 'f', 1)
                   .arg(r.samples);
    printText(out);
    return ExitOk;
}

} // namespace sare::cli
