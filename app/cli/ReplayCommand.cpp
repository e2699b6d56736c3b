// sare replay RECORDING [--params FILE.json] [--against FILE.json] [--json]: a recorded session
// through other controller parameters (docs/replay.md). Parsing and validation here; the
// replay is devices/replay, the printing ReplayOutput.cpp.

#include "app/cli/CommandLine.h"
#include "app/cli/Commands.h"
#include "app/cli/Output.h"
#include "app/cli/ReplayRun.h"

#include "core/control/ParameterSetJson.h"
#include "core/storage/LocalFile.h"
#include "devices/replay/RecordedSessionFile.h"

#include <QFile>
#include <QJsonDocument>
#include <QJsonObject>

namespace sare::cli {

namespace {

const char *const kUsage = R"(usage: sare replay RECORDING [--params FILE.json] [--against FILE.json] [--json]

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
--json                    one JSON object (file, validation, sets[].lifts[],
                          difference[])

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
                     const control::ControllerParameters &meta)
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
    set.result = replay::replaySession(session, control::ControllerParameters::toSettings(values), options);
    return set;
}

} // namespace

int runReplay(const QStringList &args)
{
    QString path, paramsPath, againstPath;
    bool json = false;
    try {
        const CommandLine cl(args, {QStringLiteral("params"), QStringLiteral("against")},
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
        run.sets.push_back(replayWith(run.session,
                                      recorded ? recordedName : storage::printableFileName(paramsPath),
                                      recorded ? run.session.parametersSource : QStringLiteral("--params"),
                                      first, changed, recorded, meta));
        if (!againstPath.isEmpty())
            run.sets.push_back(replayWith(run.session, storage::printableFileName(againstPath),
                                          QStringLiteral("--against"), second, againstChanged, false, meta));
        if (recorded && !run.session.states.empty()) {
            const replay::ReplayResult &r = run.sets.front().result;
            run.check =
                run.session.statesExact
                    ? replay::compareTransitions(run.session.states, r.stateChanges, run.session.framePeriodS)
                    : replay::compareTransitions(run.session.states,
                                                 replay::asHeartbeatStates(r.stateChanges),
                                                 0.1 + run.session.framePeriodS);
        }
    } catch (const replay::ReplayInputError &e) {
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
