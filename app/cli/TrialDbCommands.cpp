// sare trial list (docs/trials.md): the studio database's trials with their
// state, who and what they ran with, their runs and files. A trial left
// 'running' by a process that is gone is shown as interrupted. resume:
// TrialResumeCommand.cpp.

#include "app/cli/TrialDbCommands.h"

#include "app/cli/CommandLine.h"
#include "app/cli/Commands.h"
#include "app/cli/Output.h"

#include <QFileInfo>
#include <QJsonArray>
#include <QJsonDocument>
#include <QSet>

#include <algorithm>

namespace sare::cli {

namespace {

using storage::StoredTrial;

// The state an operator should see: a dead process's 'running' trial is interrupted.
QString shownState(const StoredTrial &t)
{
    return ownerIsGone(t) ? QStringLiteral("interrupted") : storage::trialStateName(t.state);
}

QJsonValue externalEmgJson(const storage::TrialStore &store, qint64 runId)
{
    const auto attached = store.emgAttachment(runId);
    if (!attached)
        return QJsonValue();
    return QJsonObject{{"path", attached->second.path},
                       {"channel", attached->first.channel},
                       {"offset_s", attached->first.offsetS},
                       {"alignment", attached->first.alignment},
                       {"operator", attached->first.operatorName},
                       {"attached_utc", attached->first.attachedUtc.toString(Qt::ISODateWithMs)}};
}

// A recording's sensor setup under its database column names; null for what is not known.
QJsonObject sensorJson(const storage::StoredSensorSetup &s)
{
    const auto num = [](const std::optional<double> &v) { return v ? QJsonValue(*v) : QJsonValue(); };
    const auto text = [](const QString &v) { return v.isEmpty() ? QJsonValue() : QJsonValue(v); };
    return QJsonObject{{"sensor_height_mm", num(s.sensorHeightMm)},
                       {"sensor_length_mm", num(s.sensorLengthMm)},
                       {"geometry_source", text(s.geometrySource)},
                       {"strain_model", text(s.strainModel)},
                       {"strain_baseline_kpa", num(s.strainBaselineKpa)},
                       {"strain_sensitivity_kpa_per_pct", num(s.strainSensitivityKpaPerPct)}};
}

// The trial's own recordings (its baseline, each run's first file; later ones are the lab's
// attached EMG) grouped by what they were made with: one group unless a resumed trial
// continued with another geometry, or a trial from before schema v5 was resumed after it.
QJsonArray sensorSetupsJson(const QList<storage::StoredFile> &files,
                            const QList<storage::StoredScenarioRun> &runs)
{
    std::vector<std::pair<storage::StoredSensorSetup, QStringList>> groups;
    QSet<qint64> runsSeen;
    for (const storage::StoredFile &f : files) {
        QString recording = QFileInfo(f.path).completeBaseName();
        if (f.scenarioRunId) {
            if (runsSeen.contains(*f.scenarioRunId))
                continue;
            runsSeen.insert(*f.scenarioRunId);
            for (const storage::StoredScenarioRun &r : runs)
                if (r.id == *f.scenarioRunId)
                    recording = r.recording;
        }
        const auto same =
            std::find_if(groups.begin(), groups.end(), [&f](const auto &g) { return g.first == f.sensor; });
        if (same == groups.end())
            groups.emplace_back(f.sensor, QStringList{recording});
        else
            same->second << recording;
    }
    QJsonArray out;
    for (const auto &[setup, recordings] : groups) {
        QJsonObject o = sensorJson(setup);
        o.insert(QStringLiteral("recordings"), QJsonArray::fromStringList(recordings));
        out.append(o);
    }
    return out;
}

// "h 90.0 mm, L 300.0 mm (simulated subject model); strain linear, 300 kPa, 4.50 kPa/%".
QString sensorText(const QJsonObject &s)
{
    const auto num = [&s](const char *key, int decimals) {
        return s[key].isDouble() ? QString::number(s[key].toDouble(), 'f', decimals) : QStringLiteral("?");
    };
    const QStringList keys = sensorJson({}).keys();
    if (std::all_of(keys.begin(), keys.end(), [&s](const QString &k) { return s[k].isNull(); }))
        return QStringLiteral("sensor setup not recorded");
    return QStringLiteral("sensor h %1 mm, L %2 mm (%3); strain %4, %5 kPa, %6 kPa/%")
        .arg(num("sensor_height_mm", 1), num("sensor_length_mm", 1),
             s["geometry_source"].isString() ? s["geometry_source"].toString() : QStringLiteral("source ?"),
             s["strain_model"].isString() ? s["strain_model"].toString() : QStringLiteral("?"),
             num("strain_baseline_kpa", 0), num("strain_sensitivity_kpa_per_pct", 2));
}

// The worker, parameter set, audit trail head and operator a trial ran with (schema v6); null
// where not known (an anonymous subject, a row from before v6).
QJsonObject withProvenance(QJsonObject j, const storage::StudioDatabase &db, const StoredTrial &t)
{
    const auto worker = t.workerId ? db.worker(*t.workerId) : std::nullopt;
    const auto set = t.parameterSetId ? db.parameterSet(*t.parameterSetId) : std::nullopt;
    j.insert("worker", worker ? QJsonValue(worker->code) : QJsonValue());
    j.insert("parameter_set", t.parameterSetId ? QJsonValue(double(*t.parameterSetId)) : QJsonValue());
    j.insert("parameter_set_name", set ? QJsonValue(set->name) : QJsonValue());
    j.insert("audit_seq", t.auditSeq ? QJsonValue(double(*t.auditSeq)) : QJsonValue());
    j.insert("operator", t.operatorName.isEmpty() ? QJsonValue() : QJsonValue(t.operatorName));
    return j;
}

QJsonObject trialJson(const storage::TrialStore &store, const StoredTrial &t)
{
    const QList<storage::StoredFile> files = store.files(t.id);
    const QList<storage::StoredScenarioRun> storedRuns = store.scenarioRuns(t.id);
    const auto fileJson = [](const storage::StoredFile &f) {
        return QJsonObject{{"path", f.path},
                           {"kind", storage::trialFileKindName(f.kind)},
                           {"size", f.sizeBytes ? QJsonValue(double(*f.sizeBytes)) : QJsonValue()},
                           {"sha256", f.sha256.isEmpty() ? QJsonValue() : QJsonValue(f.sha256)},
                           {"sensor", f.sensor.isKnown() ? QJsonValue(sensorJson(f.sensor)) : QJsonValue()}};
    };
    QJsonArray runs, trialFiles;
    for (const storage::StoredScenarioRun &r : storedRuns) {
        QJsonArray runFiles;
        for (const storage::StoredFile &f : files)
            if (f.scenarioRunId == r.id)
                runFiles.append(fileJson(f));
        runs.append(QJsonObject{{"id", r.id},
                                {"position", r.position},
                                {"scenario", r.scenario},
                                {"attempt", r.attempt},
                                {"recording", r.recording},
                                {"state", r.state == storage::ScenarioRunState::Running && ownerIsGone(t)
                                              ? QStringLiteral("interrupted")
                                              : storage::scenarioRunStateName(r.state)},
                                {"valid_lifts", r.validLifts},
                                {"files", runFiles},
                                {"external_emg", externalEmgJson(store, r.id)}});
    }
    for (const storage::StoredFile &f : files)
        if (!f.scenarioRunId)
            trialFiles.append(fileJson(f));
    QJsonArray done;
    for (const storage::StoredScenarioRun &r : countingRuns(store, t))
        done.append(r.scenario);
    return QJsonObject{{"id", t.id},
                       {"subject", t.subject},
                       {"subject_number", t.subjectNumber},
                       {"state", shownState(t)},
                       {"order", QJsonArray::fromStringList(t.order)},
                       {"scenarios_done", done},
                       {"runs", runs},
                       {"files", trialFiles},
                       {"sensor_setups", sensorSetupsJson(files, storedRuns)},
                       {"note", t.note}};
}

QString trialText(const QJsonObject &t)
{
    QStringList done;
    for (const QJsonValue &v : t["scenarios_done"].toArray())
        done << v.toString();
    QString text =
        QStringLiteral("  trial %1  %2  %3  %4/%5 scenarios done%6\n")
            .arg(t["id"].toInt())
            .arg(t["subject"].toString(), t["state"].toString())
            .arg(done.size())
            .arg(t["order"].toArray().size())
            .arg(done.isEmpty() ? QString() : QStringLiteral(": ") + done.join(QStringLiteral(", ")));
    // Who and what it ran with (v6); nothing for rows from before it.
    QStringList with;
    if (t["worker"].isString())
        with << QStringLiteral("worker %1").arg(t["worker"].toString());
    if (t["parameter_set"].isDouble())
        with << QStringLiteral("parameter set %1 \"%2\"")
                    .arg(t["parameter_set"].toInteger())
                    .arg(t["parameter_set_name"].toString());
    if (t["audit_seq"].isDouble())
        with << QStringLiteral("audit seq %1").arg(t["audit_seq"].toInteger());
    if (t["operator"].isString())
        with << QStringLiteral("operator %1").arg(t["operator"].toString());
    if (!with.isEmpty())
        text += QStringLiteral("    %1%2\n")
                    .arg(t["worker"].isString() ? QString() : QStringLiteral("anonymous subject, "),
                         with.join(QStringLiteral(", ")));
    const QJsonArray setups = t["sensor_setups"].toArray();
    for (const QJsonValue &sv : setups) {
        QStringList recordings;
        for (const QJsonValue &r : sv["recordings"].toArray())
            recordings << r.toString();
        text += QStringLiteral("    %1%2\n")
                    .arg(sensorText(sv.toObject()),
                         setups.size() > 1 ? QStringLiteral(" for ") + recordings.join(QStringLiteral(", "))
                                           : QString());
    }
    for (const QJsonValue &rv : t["runs"].toArray()) {
        const QJsonObject r = rv.toObject();
        const QJsonArray files = r["files"].toArray();
        text += QStringLiteral("    run %1  %2  %3  %4 valid lifts  %5\n")
                    .arg(r["id"].toInt())
                    .arg(r["recording"].toString(), -28)
                    .arg(r["state"].toString(), -11)
                    .arg(r["valid_lifts"].toInt())
                    .arg(files.isEmpty() ? QString() : files[0].toObject()["path"].toString());
        const QJsonObject emg = r["external_emg"].toObject();
        if (!emg.isEmpty())
            text += QStringLiteral("      EMG from %1, channel %2, offset %3 s (%4)\n")
                        .arg(emg["path"].toString(), emg["channel"].toString())
                        .arg(emg["offset_s"].toDouble(), 0, 'f', 3)
                        .arg(emg["alignment"].toString());
    }
    return text;
}

int listTrials(const QStringList &args)
{
    const CommandLine cl(args, {QStringLiteral("db")}, {QStringLiteral("json")});
    if (!cl.positional().isEmpty())
        throw UsageError(QStringLiteral("unexpected argument '%1'").arg(cl.positional().first()));
    // Only reads, so it neither migrates nor marks the file (docs/trials.md).
    const auto db = openTrialDatabaseReadOnly(cl);
    const storage::TrialStore store(*db);
    QJsonArray sessions;
    QString text;
    for (const storage::TrialSessionRecord &s : store.sessions()) {
        QJsonArray trials, results;
        text += QStringLiteral("session %1  %2  %3  %4 subjects %5  %6\n")
                    .arg(s.id)
                    .arg(s.startedUtc.toString(Qt::ISODate), s.protocolName, s.kind, s.subjects, s.outDir);
        for (const StoredTrial &t : store.trials(s.id)) {
            const QJsonObject j = withProvenance(trialJson(store, t), *db, t);
            trials.append(j);
            text += trialText(j);
        }
        for (const storage::StoredResult &r : store.results(s.id)) {
            const auto num = [](const std::optional<double> &v) { return v ? QJsonValue(*v) : QJsonValue(); };
            results.append(QJsonObject{{"id", r.id},
                                       {"computed_utc", r.computedUtc.toString(Qt::ISODateWithMs)},
                                       {"subjects", r.subjects},
                                       {"peak_loaded", num(r.peakLoaded)},
                                       {"peak_unloaded", num(r.peakUnloaded)},
                                       {"iemg_loaded", num(r.iemgLoaded)},
                                       {"iemg_unloaded", num(r.iemgUnloaded)}});
        }
        text += results.size() == 1 ? QStringLiteral("  1 result\n")
                                    : QStringLiteral("  %1 results\n").arg(results.size());
        sessions.append(QJsonObject{{"id", s.id},
                                    {"started_utc", s.startedUtc.toString(Qt::ISODateWithMs)},
                                    {"protocol", s.protocolName},
                                    {"kind", s.kind},
                                    {"subjects", s.subjects},
                                    {"out_dir", s.outDir},
                                    {"trials", trials},
                                    {"results", results}});
    }
    if (cl.flag(QStringLiteral("json")))
        printJson(QJsonObject{{"database", db->path()}, {"sessions", sessions}});
    else
        printText(text.isEmpty() ? QStringLiteral("no trials in %1").arg(db->path()) : text.chopped(1));
    return ExitOk;
}

} // namespace

namespace {

std::unique_ptr<storage::StudioDatabase> openExistingDatabase(const CommandLine &cl, bool readOnly)
{
    const QString path = cl.requiredText(QStringLiteral("db"));
    if (!storage::databaseExists(path))
        throw std::runtime_error(QStringLiteral("%1: no such database").arg(path).toStdString());
    QString error;
    auto db = readOnly ? storage::StudioDatabase::openReadOnly(path, &error)
                       : storage::StudioDatabase::open(path, &error);
    if (!db)
        throw std::runtime_error(error.toStdString());
    return db;
}

} // namespace

std::unique_ptr<storage::StudioDatabase> openTrialDatabase(const CommandLine &cl)
{
    return openExistingDatabase(cl, false);
}

std::unique_ptr<storage::StudioDatabase> openTrialDatabaseReadOnly(const CommandLine &cl)
{
    return openExistingDatabase(cl, true);
}

int guardedTrialCommand(int (*command)(const QStringList &), const QStringList &args)
{
    quietVirtualCan();
    const QString usage =
        QStringLiteral("usage: sare trial list --db FILE [--json]\n"
                       "       sare trial resume --db FILE --trial ID --out DIR [--realtime] [--json]");
    if (args.contains(QStringLiteral("--help"))) {
        printText(usage);
        return ExitOk;
    }
    try {
        return command(args);
    } catch (const UsageError &e) {
        return usageFailure(e.message(), usage);
    } catch (const trial::ProtocolError &e) {
        return runtimeFailure(e.message());
    } catch (const std::exception &e) {
        return runtimeFailure(QString::fromUtf8(e.what()));
    }
}

int runTrialList(const QStringList &args)
{
    return guardedTrialCommand(&listTrials, args);
}

} // namespace sare::cli
