// sare replay RECORDING [--params FILE.json] [--against FILE.json] [--json]: a recorded session
// through other controller parameters (docs/replay.md). Parsing and validation here; the
// replay is devices/replay, the printing ReplayOutput.cpp.

#include "app/cli/CommandLine.h"
#include "app/cli/Commands.h"
#include "app/cli/Output.h"
#include "app/cli/ReplayRun.h"

#include "core/control/ParameterSetJson.h"
#include "core/storage/LocalFile.h"
#include "devices/replay/LesForceEstimate.h"
#include "devices/replay/RecordedSessionFile.h"

#include <QDir>
#include <QFileInfo>
#include <QRegularExpression>
#include <memory>

#include <QFile>
#include <QJsonDocument>
#include <QJsonObject>

namespace sare::cli {

namespace {

const char *const kUsage = R"(usage: sare replay RECORDING [--params FILE.json] [--against FILE.json]
                          [--subject-model FILE|builtin --mass KG --height M [--load KG]
                           [--unassisted FILE.edf]...] [--json]

Replays a recorded session offline: the recorded SKS pressure, at its recorded
times, drives the assist controller with the given parameters; the operator's
recorded arm, disarm, acknowledge and E-stop are re-enacted at their times; the
simulator's actuator node follows the commands, so the stroke and the MSAM
force (eq. 2) are what those parameters would have done. Prints per lift (cut
from the recorded strain, the same lifts for every parameter set): activation
and release time, time assisting, lowest stroke, peak and mean MSAM force.

RECORDING                 an EDF+ the program recorded (its "SKS pressure" and
                          "Controller state" channels, its "param" annotations)
                          or a can-utils candump -L log of the suit's bus
--params FILE.json        parameters to replay with (default: those recorded
                          in the file; a frame log records none: defaults)
--against FILE.json       a second set, replayed beside the first, lift by lift,
                          with the difference
--subject-model FILE|builtin  the worker's physiology (the format of
                          resources/subjects/subject-model.json); with it each
                          lift gets its LES force by eq. 1 from the recorded
                          strain (the model's stoop gives the hip), with the
                          replayed MSAM force and without the suit
--mass KG, --height M     the worker (required with --subject-model)
--load KG                 load in the hands (default: 5 in a loaded scenario,
                          0 in an unloaded one, as the trial protocol)
--unassisted FILE.edf     the same worker's unassisted runs, repeatable; the
                          what-if E = 1 - assisted / unassisted (mean over
                          lifts of the peak and of the impulse of LES force).
                          Default: the EDF+ files beside RECORDING that a
                          trial named for the same subject and the unassisted
                          scenario of the same load (S01-loaded-unassisted-*.edf)
--json                    one JSON object (file, validation, sets[].lifts[],
                          difference[], unassisted)

A parameter file is a saved parameter set ({"format": "sare-parameter-set",
..., "values": {...}}) or a plain object of values ({"activation_pressure_kpa":
260}); keys it leaves out keep the recorded values. Every value is checked
against its limits, and the set against the cross-checks, before anything runs.

With the recorded parameters (no --params) the replay is checked against the
recording: every recorded change of controller state must recur within one
frame period (EDF+: one SKS sample; a frame log: one heartbeat), with no change
the recording lacks. Exit 0 when it does, 1 when it does not or on an error.)";

control::ParameterValues readParameterFile(const QString &path, const control::ParameterValues &base,
                                           const control::ControllerParameters &meta, QStringList *changed)
{
    const QString name = storage::printableFileName(path);
    QFile f;
    QString error;
    if (!storage::openRegularFile(f, path, &error))
        throw std::runtime_error(QStringLiteral("%1: cannot be read: %2").arg(name, error).toStdString());
    const QByteArray bytes = f.readAll();
    QJsonParseError parse{};
    const QJsonDocument doc = QJsonDocument::fromJson(bytes, &parse);
    if (!doc.isObject())
        throw std::runtime_error(QStringLiteral("%1: not a JSON object (%2 at byte %3)")
                                     .arg(name, parse.errorString())
                                     .arg(parse.offset)
                                     .toStdString());
    control::ParameterValues given;
    if (doc.object().contains(QLatin1String("format"))) {
        const std::optional<control::ParameterSet> set = control::parseParameterSetJson(bytes, meta, &error);
        if (!set)
            throw std::runtime_error(QStringLiteral("%1: %2").arg(name, error).toStdString());
        given = set->values;
    } else {
        const QJsonObject o = doc.object();
        for (auto it = o.begin(); it != o.end(); ++it) {
            if (!meta.find(it.key()))
                throw std::runtime_error(QStringLiteral("%1: \"%2\": no controller parameter has this name")
                                             .arg(name, it.key())
                                             .toStdString());
            if (!it.value().isDouble())
                throw std::runtime_error(QStringLiteral("%1: \"%2\": the value must be a number")
                                             .arg(name, it.key())
                                             .toStdString());
            given.insert(it.key(), it.value().toDouble());
        }
    }
    control::ParameterValues values = base;
    for (auto it = given.begin(); it != given.end(); ++it) {
        if (const std::optional<QString> why = meta.validateValue(it.key(), it.value()))
            throw std::runtime_error(QStringLiteral("%1: %2").arg(name, *why).toStdString());
        if (values.value(it.key()) != it.value())
            changed->append(it.key());
        values.insert(it.key(), it.value());
    }
    return values;
}

ReplaySet replayWith(const replay::RecordedSession &session, const QString &setName, const QString &source,
                     const control::ParameterValues &values, const QStringList &changed, bool recorded,
                     const control::ControllerParameters &meta, const replay::LesForceEstimate *les)
{
    control::SubjectContext subject;
    subject.baselinePressureKpa = session.baselinePressureKpa;
    const QStringList problems = meta.crossCheck(values, subject);
    if (!problems.isEmpty())
        throw std::runtime_error(
            QStringLiteral("%1: %2").arg(setName, problems.join(QStringLiteral("; "))).toStdString());
    ReplaySet set;
    set.name = setName;
    set.source = source;
    set.values = values;
    set.changedKeys = changed;
    replay::ReplayOptions options;
    options.applyRecordedChanges = recorded; // a what-if holds its own values throughout
    options.les = les;
    set.result = replay::replaySession(session, control::ControllerParameters::toSettings(values), options);
    return set;
}

struct SubjectOptions {
    QString modelPath; // empty: no LES force
    double massKg = 0.0, heightM = 0.0;
    std::optional<double> loadKg;
    QStringList unassisted;
};

// The trial's file names: SUBJECT-SCENARIO-ATTEMPT.edf (TrialService).
QStringList siblingUnassistedRuns(const replay::RecordedSession &session)
{
    const QFileInfo file(session.path);
    static const QRegularExpression name(
        QStringLiteral("^(.+)-((?:un)?loaded)-(?:assisted|sham)-[0-9]+\\.edf$"));
    const QRegularExpressionMatch m = name.match(file.fileName());
    if (!m.hasMatch())
        return {};
    QStringList out;
    const QString pattern = QStringLiteral("%1-%2-unassisted-*.edf").arg(m.captured(1), m.captured(2));
    for (const QFileInfo &f : file.dir().entryInfoList({pattern}, QDir::Files, QDir::Name))
        out << f.filePath();
    return out;
}

UnassistedBaseline unassistedBaseline(const QStringList &files, const replay::LesForceEstimate &les)
{
    UnassistedBaseline b;
    double peaks = 0.0, impulses = 0.0;
    for (const QString &path : files) {
        const replay::RecordedSession s = replay::readEdfSession(path);
        replay::ReplayOptions options;
        options.les = &les;
        options.msamWorn = false;
        const replay::ReplayResult r =
            replay::replaySession(s, control::ControllerParameters::toSettings(s.parameters), options);
        for (const replay::ReplayLift &l : r.lifts)
            if (l.les) {
                peaks += l.les->peakN;
                impulses += l.les->impulseNs;
                ++b.lifts;
            }
        b.files << storage::printableFileName(path);
    }
    if (b.lifts == 0)
        throw std::runtime_error(QStringLiteral("--unassisted: no lifts in %1")
                                     .arg(b.files.join(QStringLiteral(", ")))
                                     .toStdString());
    b.meanPeakN = peaks / b.lifts;
    b.meanImpulseNs = impulses / b.lifts;
    return b;
}

std::unique_ptr<replay::LesForceEstimate> lesEstimate(const SubjectOptions &o,
                                                      const replay::RecordedSession &s)
{
    if (o.modelPath.isEmpty())
        return nullptr;
    const sim::SubjectModel model = o.modelPath == QLatin1String("builtin")
                                        ? sim::SubjectModel::builtIn()
                                        : sim::SubjectModel::fromFile(o.modelPath);
    double load = 0.0;
    if (o.loadKg)
        load = *o.loadKg;
    else if (s.scenario.startsWith(QLatin1String("loaded")))
        load = 5.0;
    else if (!s.scenario.startsWith(QLatin1String("unloaded")))
        throw std::runtime_error(QStringLiteral("%1: the recording names no scenario: give --load KG")
                                     .arg(storage::printableFileName(s.path))
                                     .toStdString());
    return std::make_unique<replay::LesForceEstimate>(model, replay::WorkerBody{o.massKg, o.heightM, load},
                                                      s.sensorHeightMm, s.sensorLengthMm);
}

} // namespace

int runReplay(const QStringList &args)
{
    QString path, paramsPath, againstPath;
    SubjectOptions subject;
    bool json = false;
    try {
        const CommandLine cl(args,
                             {QStringLiteral("params"), QStringLiteral("against"),
                              QStringLiteral("subject-model"), QStringLiteral("mass"),
                              QStringLiteral("height"), QStringLiteral("load"), QStringLiteral("unassisted")},
                             {QStringLiteral("json"), QStringLiteral("help")});
        if (cl.flag(QStringLiteral("help"))) {
            printText(QString::fromLatin1(kUsage));
            return ExitOk;
        }
        if (cl.positional().size() != 1)
            throw UsageError(QStringLiteral("replay needs one RECORDING"));
        path = cl.positional().first();
        paramsPath = cl.text(QStringLiteral("params"));
        againstPath = cl.text(QStringLiteral("against"));
        json = cl.flag(QStringLiteral("json"));
        subject.modelPath = cl.text(QStringLiteral("subject-model"));
        if (!subject.modelPath.isEmpty()) {
            subject.massKg = cl.number(QStringLiteral("mass"), 20.0, 250.0);
            subject.heightM = cl.number(QStringLiteral("height"), 1.0, 2.5);
            if (cl.has(QStringLiteral("load")))
                subject.loadKg = cl.number(QStringLiteral("load"), 0.0, 0.0, 50.0);
            subject.unassisted = cl.values(QStringLiteral("unassisted"));
        } else {
            for (const char *option : {"mass", "height", "load", "unassisted"})
                if (cl.has(QLatin1String(option)))
                    throw UsageError(QStringLiteral("--%1 needs --subject-model").arg(QLatin1String(option)));
        }
    } catch (const UsageError &e) {
        return usageFailure(e.message(), QString::fromLatin1(kUsage));
    }
    ReplayRun run;
    try {
        run.session = replay::readRecordedSession(path);
        const control::ControllerParameters meta = control::ControllerParameters::loadBuiltIn();
        const QString recordedName = QStringLiteral("recorded");
        const bool recorded = paramsPath.isEmpty();
        QStringList changed;
        const control::ParameterValues first =
            recorded ? run.session.parameters
                     : readParameterFile(paramsPath, run.session.parameters, meta, &changed);
        QStringList againstChanged;
        const control::ParameterValues second =
            againstPath.isEmpty()
                ? control::ParameterValues{}
                : readParameterFile(againstPath, run.session.parameters, meta, &againstChanged);
        const std::unique_ptr<replay::LesForceEstimate> les = lesEstimate(subject, run.session);
        run.lesForce = les != nullptr;
        if (les) {
            const QStringList files =
                subject.unassisted.isEmpty() ? siblingUnassistedRuns(run.session) : subject.unassisted;
            if (!files.isEmpty())
                run.unassisted = unassistedBaseline(files, *les);
        }
        run.sets.push_back(replayWith(run.session,
                                      recorded ? recordedName : storage::printableFileName(paramsPath),
                                      recorded ? run.session.parametersSource : QStringLiteral("--params"),
                                      first, changed, recorded, meta, les.get()));
        if (!againstPath.isEmpty())
            run.sets.push_back(replayWith(run.session, storage::printableFileName(againstPath),
                                          QStringLiteral("--against"), second, againstChanged, false, meta,
                                          les.get()));
        if (recorded && !run.session.states.empty())
            run.check = replay::compareWithRecording(run.session, run.sets.front().result);
        if (recorded && !run.session.commands.empty())
            run.commands = replay::compareCommands(run.session.commands, run.sets.front().result.commands);
    } catch (const replay::ReplayInputError &e) {
        return runtimeFailure(e.message());
    } catch (const sim::SubjectModelError &e) {
        return runtimeFailure(e.message());
    } catch (const std::exception &e) {
        return runtimeFailure(QString::fromUtf8(e.what()));
    }
    if (json)
        printJson(replayJson(run));
    else
        printText(replayText(run));
    return run.check && !run.check->reproduced() ? ExitFailure : ExitOk;
}

} // namespace sare::cli
