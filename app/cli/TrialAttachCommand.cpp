// sare trial attach-emg (docs/trials.md, "External EMG"): the lab amplifier's
// EMG file attached to a recorded scenario run, aligned by an offset or by an
// annotation both recordings carry; `sare report --db` then measures it.

#include "app/cli/CommandLine.h"
#include "app/cli/Commands.h"
#include "app/cli/Output.h"
#include "app/cli/TrialDbCommands.h"

#include "core/storage/DatabaseLocation.h"
#include "core/storage/RecordingReader.h"
#include "core/trialdb/ExternalEmg.h"

#include <QFileInfo>
#include <QJsonObject>
#include <QProcessEnvironment>

namespace sare::cli {

namespace {

const char *const kAttachUsage =
    R"(usage: sare trial attach-emg --db FILE --run ID --file PATH --channel NAME
                            (--offset S | --align-annotation LABEL) [--operator NAME] [--json]

Attaches an EMG file from the lab's amplifier (LabChart text, EDF/EDF+ or CSV)
to a recorded scenario run (its id: `sare trial list --db FILE`). The report
of the session then measures that channel over the run's counted lifts instead
of the suit's EMG channel. Times: suit recording time = file time + offset.

  --offset S              the offset in seconds
  --align-annotation L    the offset that puts the file's first annotation L on
                          the suit recording's first L (e.g. a trigger both marked)
  --channel NAME          the EMG channel of the file: name or 1-based index
  --operator NAME         who attached it (default: $USER)

The file is checked before anything is written: it must read, have the
channel, and cover at least one valid lift of the run once shifted. Its size
and SHA-256 are kept; a report refuses the file if it changes afterwards. A
newer attachment to the same run replaces the older one in reports.)";

std::optional<storage::StoredScenarioRun> findRun(const storage::TrialStore &store, qint64 runId)
{
    for (const storage::TrialSessionRecord &s : store.sessions())
        for (const storage::StoredTrial &t : store.trials(s.id))
            for (const storage::StoredScenarioRun &r : store.scenarioRuns(t.id))
                if (r.id == runId)
                    return r;
    return std::nullopt;
}

QString suitRecordingPath(const storage::TrialStore &store, const storage::StoredScenarioRun &run)
{
    if (const auto file = trialdb::suitRecordingOf(store, run))
        return file->path;
    throw std::runtime_error(run.recording.toStdString() + ": no recording in the database");
}

int attach(const QStringList &args)
{
    const CommandLine cl(args,
                         {QStringLiteral("db"), QStringLiteral("run"), QStringLiteral("file"),
                          QStringLiteral("channel"), QStringLiteral("offset"),
                          QStringLiteral("align-annotation"), QStringLiteral("operator")},
                         {QStringLiteral("json")});
    if (!cl.positional().isEmpty())
        throw UsageError(QStringLiteral("unexpected argument '%1'").arg(cl.positional().first()));
    if (cl.has(QStringLiteral("offset")) == cl.has(QStringLiteral("align-annotation")))
        throw UsageError(QStringLiteral("give one of --offset and --align-annotation"));
    const qint64 runId = cl.integer(QStringLiteral("run"), 0, 1, 1'000'000'000);
    trialdb::ExternalEmgChoice choice;
    choice.path = cl.requiredText(QStringLiteral("file"));
    choice.channel = cl.requiredText(QStringLiteral("channel"));
    const QString dbPath = cl.requiredText(QStringLiteral("db"));
    if (!storage::databaseExists(dbPath))
        throw std::runtime_error(QStringLiteral("%1: no such database").arg(dbPath).toStdString());
    QString error;
    auto db = storage::StudioDatabase::open(dbPath, &error);
    if (!db)
        throw std::runtime_error(error.toStdString());
    storage::TrialStore store(*db);
    const auto run = findRun(store, runId);
    if (!run)
        throw std::runtime_error(
            QStringLiteral("%1: no scenario run %2").arg(dbPath).arg(runId).toStdString());
    if (cl.has(QStringLiteral("offset"))) {
        choice.offsetS = cl.number(QStringLiteral("offset"), -86400.0, 86400.0);
    } else {
        const QString label = cl.requiredText(QStringLiteral("align-annotation")).trimmed();
        const storage::RecordingReader reader;
        const auto offset = trialdb::offsetFromAnnotation(reader.read(suitRecordingPath(store, *run)),
                                                          reader.read(choice.path), label, &error);
        if (!offset)
            throw std::runtime_error(error.toStdString());
        choice.offsetS = *offset;
        choice.alignment = QStringLiteral("annotation:") + label;
    }
    const QString who = cl.text(QStringLiteral("operator"),
                                QProcessEnvironment::systemEnvironment().value(QStringLiteral("USER")));
    const auto id = trialdb::attachExternalEmg(store, *run, choice, who, &error);
    if (!id)
        throw std::runtime_error(error.toStdString());
    const auto stored = store.emgAttachment(run->id);
    if (cl.flag(QStringLiteral("json"))) {
        printJson(QJsonObject{{"attachment", *id},
                              {"run", run->id},
                              {"recording", run->recording},
                              {"file", stored->second.path},
                              {"sha256", stored->second.sha256},
                              {"channel", stored->first.channel},
                              {"offset_s", stored->first.offsetS},
                              {"alignment", stored->first.alignment}});
    } else {
        printText(QStringLiteral("attached %1 (channel %2) to run %3 %4, offset %5 s (%6)")
                      .arg(stored->second.path, stored->first.channel)
                      .arg(run->id)
                      .arg(run->recording)
                      .arg(stored->first.offsetS, 0, 'f', 3)
                      .arg(stored->first.alignment));
    }
    return ExitOk;
}

} // namespace

int runTrialAttachEmg(const QStringList &args)
{
    const QString usage = QString::fromUtf8(kAttachUsage);
    if (args.contains(QStringLiteral("--help"))) {
        printText(usage);
        return ExitOk;
    }
    try {
        return attach(args);
    } catch (const UsageError &e) {
        return usageFailure(e.message(), usage);
    } catch (const std::exception &e) {
        return runtimeFailure(QString::fromUtf8(e.what()));
    }
}

} // namespace sare::cli
