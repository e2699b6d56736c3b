// sare trial run (DESIGN §10): a protocol for N virtual subjects, headless,
// through the trial service on the simulated suit (SimulatedTrial), then the
// trial result (core/report) as results.json and results.csv beside one EDF+
// per subject and scenario run; with --db registered as it happens, by the
// service's TrialDatabaseLink as on the Trials screen. list and resume:
// TrialDbCommands.cpp.

#include "app/cli/CommandLine.h"
#include "app/cli/Commands.h"
#include "app/cli/Output.h"
#include "app/cli/SimulatedTrial.h"
#include "app/cli/StopSignals.h"
#include "app/cli/TrialDbCommands.h"
#include "app/cli/TrialOutput.h"
#include "app/cli/TrialWorker.h"
#include "core/trialdb/SessionProvenance.h"
#include "core/trialdb/TrialDatabaseLink.h"

#include "core/report/TrialResultCsv.h"
#include "core/report/TrialResultJson.h"
#include "core/storage/LocalFile.h"
#include "core/trial/TrialProtocol.h"
#include "devices/sim/SubjectModel.h"
#include "resources/ResourcePaths.h"

#include <QDir>
#include <QElapsedTimer>
#include <QFile>
#include <QFileInfo>
#include <QJsonArray>
#include <QJsonDocument>
#include <QRegularExpression>

#include <cmath>
#include <cstdio>
#include <memory>
#include <optional>

namespace sare::cli {

namespace {

const char *const kTrialUsage =
    R"(usage: sare trial run --simulate --subjects N|A-B --out DIR [OPTIONS] [--json]
       sare trial run --connect URL --subject CODE --out DIR [OPTIONS]   (a suit: --connect --help)
       sare trial list --db FILE [--json]
       sare trial resume --db FILE --trial ID --out DIR [--realtime] [--json]
       sare trial attach-emg --db FILE --run ID --file PATH --channel NAME
                             (--offset S | --align-annotation LABEL) [--json]

Runs a trial protocol for virtual subjects through the trial service that the
Trials screen runs, on the simulated suit in fast lockstep (the suit, the link
and the controller on the simulated clock; the same seeds give the same
files): per subject relaxation and baseline, then each scenario in the
protocol's order with its lift cues, which the virtual worker follows, live
lift counting from the controller's strain, and rest; assistance armed for
the assisted scenarios. Writes DIR/<subject>-<scenario>-<run>.edf (and -baseline.edf),
DIR/results.json and DIR/results.csv (peak and iEMG per lift, scenario and
subject, E by the paper's eq. 9, group mean, SD, 95 % CI, paired t-tests,
exclusions), DIR/report.pdf (the efficiency report `sare report` prints) and
DIR/trial-events.csv (every action and event of the runner).

Options:
  --simulate            the virtual subjects of the simulated suit, in fast lockstep
                        (a suit, or the simulated suit at its own pace: --connect URL)
  --subjects N|A-B      subjects 1..N, or A..B (subject n takes Latin-square row n mod 4)
  --out DIR             output directory (created; must be empty unless --force)
  --protocol FILE       protocol JSON (default: the paper's, :/protocols/paper.json;
                        "counterbalanced" names the compiled-in counterbalanced one, "sham"
                        the paper's four and the two sham runs, docs/trials.md)
  --seed S              virtual subjects' seed (default 1: subject n is `sare simulate --subject n`)
  --skip-relaxation     leave out the protocol's relaxation
  --realtime            at the subject's pace (1x): the suit session runs in real time and
                        the relaxation, rests and countdowns last as long as the protocol
                        says; not bit-for-bit reproducible (threads and the wall clock)
  --force               write into a non-empty DIR, replacing results
  --db FILE             register the session, each subject's trial, every scenario
                        run (before it records and when it ends), file (size, SHA-256)
                        and the result in the studio database FILE
  --worker CODE         the stored worker of --db (one subject, recorded as CODE): the
                        session starts with their newest parameter set's values, each
                        changed value audited; the trial names worker, set and audit seq
  --parameter-set ID    that stored set of the worker's instead of the newest
  --operator NAME       who runs the trial (default: $USER)
  --json                one JSON object on stdout: runs, timing, group efficiency

trial list: the database's sessions and trials with their state (running,
complete, interrupted, aborted) and each trial's scenario runs and files.
trial resume: continues an interrupted trial at its next scenario, recording
into DIR (new or empty), then reports the session from the database; --realtime
as for trial run.
trial attach-emg: attaches the lab amplifier's EMG file to a scenario run
(`sare trial attach-emg --help`).
Progress on stderr: a bar on a terminal, else one line per scenario run.)";

struct SubjectRange {
    int first = 1;
    int last = 1;
};

SubjectRange parseSubjects(const QString &text)
{
    static const QRegularExpression re(QStringLiteral("^(\\d+)(?:-(\\d+))?$"));
    const auto m = re.match(text.trimmed());
    if (!m.hasMatch())
        throw UsageError(QStringLiteral("--subjects: '%1' is not N or A-B").arg(text));
    SubjectRange r;
    if (m.captured(2).isEmpty()) {
        r.last = m.captured(1).toInt();
    } else {
        r.first = m.captured(1).toInt();
        r.last = m.captured(2).toInt();
    }
    if (r.first < 1 || r.last < r.first || r.last > 999)
        throw UsageError(QStringLiteral("--subjects: '%1' is not a range within 1..999").arg(text));
    return r;
}

QByteArray eventsCsv(const std::vector<SimulatedSubject> &subjects)
{
    QByteArray out = "subject,time_s,kind,phase,scenario,lift,text\n";
    for (const SimulatedSubject &s : subjects)
        for (const trial::TrialEvent &e : s.events) {
            QString text = e.text;
            text.replace(QLatin1String("\""), QLatin1String("\"\""));
            out += QStringLiteral("%1,%2,%3,%4,%5,%6,\"%7\"\n")
                       .arg(s.record.subject)
                       .arg(e.timeS, 0, 'f', 4)
                       .arg(trial::trialEventKindName(e.kind), trial::trialPhaseName(e.phase),
                            e.scenario ? trial::scenarioName(*e.scenario) : QString())
                       .arg(e.lift)
                       .arg(text)
                       .toUtf8();
        }
    return out;
}

int runTrialRun(const QStringList &args)
{
    if (args.contains(QStringLiteral("--connect")))
        return runConnectedTrial(args); // a suit, through the trial service (ConnectedTrialCommand.cpp)
    quietVirtualCan();
    const QString usage = QString::fromUtf8(kTrialUsage);
    trial::TrialProtocol protocol;
    SubjectRange subjects;
    SimulatedTrialOptions options;
    bool json = false, force = false;
    QString subjectsText, dbPath, workerCode, operatorName;
    std::optional<qint64> setId;
    QByteArray protocolBytes;
    try {
        const CommandLine cl(args,
                             {QStringLiteral("subjects"), QStringLiteral("out"), QStringLiteral("protocol"),
                              QStringLiteral("seed"), QStringLiteral("db"), QStringLiteral("worker"),
                              QStringLiteral("parameter-set"), QStringLiteral("operator")},
                             {QStringLiteral("simulate"), QStringLiteral("realtime"),
                              QStringLiteral("skip-relaxation"), QStringLiteral("force"),
                              QStringLiteral("json"), QStringLiteral("help")});
        if (cl.flag(QStringLiteral("help"))) {
            printText(usage);
            return ExitOk;
        }
        if (!cl.positional().isEmpty())
            throw UsageError(QStringLiteral("unexpected argument '%1'").arg(cl.positional().first()));
        if (!cl.flag(QStringLiteral("simulate")))
            throw UsageError(QStringLiteral("trial run needs --simulate (virtual subjects) or --connect URL "
                                            "(a suit: sare trial run --connect --help)"));
        subjectsText = cl.requiredText(QStringLiteral("subjects"));
        subjects = parseSubjects(subjectsText);
        dbPath = cl.text(QStringLiteral("db"), {});
        if (cl.has(QStringLiteral("db")) && dbPath.trimmed().isEmpty())
            throw UsageError(QStringLiteral("--db needs a database file"));
        workerCode = cl.text(QStringLiteral("worker")).trimmed();
        if (cl.has(QStringLiteral("worker")) && (workerCode.isEmpty() || dbPath.isEmpty()))
            throw UsageError(QStringLiteral("--worker needs a worker's code and the --db that holds them"));
        if (!workerCode.isEmpty() && subjects.last != subjects.first)
            throw UsageError(QStringLiteral("--worker is one subject: give --subjects N or N-N"));
        if (cl.has(QStringLiteral("parameter-set"))) {
            if (workerCode.isEmpty())
                throw UsageError(QStringLiteral("--parameter-set needs --worker"));
            setId = cl.integer(QStringLiteral("parameter-set"), 1, 1, 2'000'000'000);
        }
        operatorName = trialOperatorName(cl.text(QStringLiteral("operator")));
        options.outDir = cl.requiredText(QStringLiteral("out"));
        options.seed = std::uint64_t(cl.integer(QStringLiteral("seed"), 1, 1, 1'000'000));
        options.skipRelaxation = cl.flag(QStringLiteral("skip-relaxation"));
        options.realTime = cl.flag(QStringLiteral("realtime"));
        force = cl.flag(QStringLiteral("force"));
        json = cl.flag(QStringLiteral("json"));
        QString protocolPath = cl.text(QStringLiteral("protocol"), resources::protocolsDir() + "/paper.json");
        if (protocolPath == QLatin1String("counterbalanced") || protocolPath == QLatin1String("paper") ||
            protocolPath == QLatin1String("sham"))
            protocolPath =
                resources::protocolsDir() + QLatin1Char('/') + protocolPath + QStringLiteral(".json");
        // Read once: the bytes parsed are the bytes stored with the session.
        protocolBytes = trial::readProtocolFile(protocolPath);
        protocol = trial::parseProtocol(protocolBytes, storage::printableFileName(protocolPath));
    } catch (const UsageError &e) {
        return usageFailure(e.message(), usage);
    } catch (const trial::ProtocolError &e) {
        return runtimeFailure(e.message());
    }

    // The worker and their set before anything is written: unknown ones are refused here.
    std::optional<TrialWorkerPlan> plan;
    if (!workerCode.isEmpty()) {
        QString error;
        plan = planTrialWorker(dbPath, workerCode, setId, options.settings, &error);
        if (!plan)
            return runtimeFailure(error);
        options.settings = plan->settings;
        options.subjectCode = plan->subject.worker.code;
    }
    std::unique_ptr<storage::StudioDatabase> db; // outlives the trial's link to it
    try {
        const QDir dir(options.outDir);
        if (dir.exists() && !dir.isEmpty() && !force)
            return runtimeFailure(
                QStringLiteral("%1 is not empty (use --force to write into it)").arg(options.outDir));
        if (!QDir().mkpath(options.outDir))
            return runtimeFailure(QStringLiteral("cannot create %1").arg(options.outDir));
        StopSignals::install();
        options.stopRequested = [] { return StopSignals::received() != 0; };
        const int totalRuns = (subjects.last - subjects.first + 1) * int(protocol.scenarios.size());
        TrialProgress progress(totalRuns);
        options.progress = [&progress](const QString &line) { progress(line); };
        SimulatedTrial simulated(protocol, options);
        if (!dbPath.isEmpty()) {
            QString error;
            db = storage::StudioDatabase::open(dbPath, &error);
            if (!db)
                return runtimeFailure(error);
            auto link = std::make_unique<trialdb::TrialDatabaseLink>(*db);
            link->setOperatorName(operatorName);
            link->prepare(QStringLiteral("sim"), protocolBytes);
            storage::TrialSessionRecord session;
            session.operatorName = operatorName;
            session.kind = QStringLiteral("simulated");
            session.protocolName = protocol.name;
            session.protocolJson = protocolBytes;
            session.subjects = subjectsText;
            session.seed = qint64(options.seed);
            session.skipRelaxation = options.skipRelaxation;
            session.outDir = QFileInfo(options.outDir).absoluteFilePath();
            session.notes = QStringLiteral("sare trial run --simulate");
            link->beginSession(session);
            if (plan)
                applyTrialWorker(*db, *link, *plan, operatorName);
            simulated.setDatabaseLink(std::move(link));
        }
        QObject::connect(
            &simulated.service(), &runtime::TrialService::databaseNote, [](const QString &text, bool bad) {
                if (bad)
                    std::fprintf(stderr, "sare trial: database ERROR: %s\n", qUtf8Printable(text));
            });
        const double ownPeriodS = sim::SubjectModel::builtIn().liftPeriodS;
        if (protocol.cadenceS < ownPeriodS)
            std::fprintf(
                stderr,
                "sare trial: note: the virtual subjects lift at most every %.1f s; the protocol cues "
                "every %.1f s\n",
                ownPeriodS, protocol.cadenceS);
        QElapsedTimer wall;
        wall.start();
        const QDateTime startedUtc = QDateTime::currentDateTimeUtc();
        std::vector<SimulatedSubject> done;
        for (int n = subjects.first; n <= subjects.last && !StopSignals::received(); ++n) {
            done.push_back(simulated.run(n));
            if (!done.back().stoppedReason.isEmpty())
                std::fprintf(stderr, "sare trial: %s stopped: %s\n", qPrintable(subjectCode(n)),
                             qPrintable(done.back().stoppedReason));
        }
        const double simulateWallS = double(wall.nsecsElapsed()) * 1e-9;

        std::vector<report::SubjectInput> inputs;
        for (SimulatedSubject &s : done)
            inputs.push_back(std::move(s.input));
        report::TrialResult result =
            report::TrialResultBuilder(protocol.name, protocol.normalisation).build(inputs);
        if (db) // the trail's head, for `sare db verify --against` (docs/architecture.md, "Audit trail")
            result.auditHead = trialdb::currentAuditHeadMark(*db);
        const QString jsonPath = dir.filePath(QStringLiteral("results.json"));
        const QString csvPath = dir.filePath(QStringLiteral("results.csv"));
        const QJsonObject resultJson = report::toJson(result);
        writeTrialFile(jsonPath, QJsonDocument(resultJson).toJson(), force);
        writeTrialFile(csvPath, report::toCsv(result), force);
        writeTrialFile(dir.filePath(QStringLiteral("trial-events.csv")), eventsCsv(done), force);
        // The title block names the trials' worker, set and operator as the database holds them.
        std::vector<trial::TrialRecord> records;
        for (const SimulatedSubject &s : done)
            records.push_back(s.record);
        const report::ReportProvenance provenance =
            db && simulated.databaseLink()
                ? trialdb::sessionProvenance(*db, simulated.databaseLink()->sessionId())
                : provenanceOfRecords(records, operatorName, startedUtc);
        const QString pdfPath = writeTrialReport(result, options.outDir,
                                                 QFileInfo(jsonPath).absoluteFilePath(), force, provenance);
        // The database's result is the service's: stored as each subject's trial ended.
        const double totalWallS = double(wall.nsecsElapsed()) * 1e-9;

        double simulatedS = 0.0, suitS = 0.0;
        QJsonArray runs;
        for (const SimulatedSubject &s : done) {
            simulatedS += s.simulatedS;
            for (const SimulatedRunInfo &r : s.runs) {
                suitS += r.simulatedS;
                runs.append(QJsonObject{{"subject", s.record.subject},
                                        {"recording", r.recording},
                                        {"file", r.path},
                                        {"simulated_s", r.simulatedS},
                                        {"wall_s", r.wallS},
                                        {"suit_lifts", r.suitLifts}});
            }
        }
        const bool interrupted = StopSignals::received() != 0;
        if (json) {
            printJson(QJsonObject{
                {"protocol", protocol.name},
                {"subjects", int(done.size())},
                {"out", options.outDir},
                {"results_json", jsonPath},
                {"results_csv", csvPath},
                {"report_pdf", pdfPath.isEmpty() ? QJsonValue() : QJsonValue(pdfPath)},
                {"runs", runs},
                {"mode", options.realTime ? "realtime" : "fast"},
                {"trial_simulated_s", simulatedS},
                {"suit_simulated_s", suitS},
                {"simulation_wall_s", simulateWallS},
                {"wall_s", totalWallS},
                {"suit_speedup", simulateWallS > 0 ? suitS / simulateWallS : 0.0},
                {"trial_speedup", simulateWallS > 0 ? simulatedS / simulateWallS : 0.0},
                {"interrupted", interrupted},
                {"session", simulated.databaseLink()
                                ? QJsonValue(double(simulated.databaseLink()->sessionId()))
                                : QJsonValue()},
                {"group", resultJson.value(QStringLiteral("group"))},
                {"exclusions", resultJson.value(QStringLiteral("exclusions"))},
                {"worker", plan && !done.empty()
                               ? QJsonValue(trialWorkerJson(*plan, done.back().controllerSettings))
                               : QJsonValue()}});
        } else {
            // The speed is the whole trial's simulated time (relaxation, baselines, rests) over
            // the wall time; the recorded runs are a part of it.
            printText(trialResultTable(result) +
                      (done.size() == 1
                           ? QStringLiteral("1 subject, %2 suit runs: %3 s of the trial simulated (%4 s "
                                            "recorded) in %5 s (%6x), %7 s in all; results in %8")
                           : QStringLiteral("%1 subjects, %2 suit runs: %3 s of the trial simulated (%4 s "
                                            "recorded) in %5 s (%6x), %7 s in all; results in %8")
                                 .arg(done.size()))
                          .arg(runs.size())
                          .arg(simulatedS, 0, 'f', 1)
                          .arg(suitS, 0, 'f', 1)
                          .arg(simulateWallS, 0, 'f', 2)
                          .arg(simulateWallS > 0 ? simulatedS / simulateWallS : 0.0, 0, 'f', 0)
                          .arg(totalWallS, 0, 'f', 2)
                          .arg(options.outDir));
        }
        return interrupted ? 128 + StopSignals::received() : ExitOk;
    } catch (const std::exception &e) {
        return runtimeFailure(QString::fromUtf8(e.what()));
    }
}

} // namespace

int runTrial(const QStringList &args)
{
    const QString what = args.value(0);
    if (what == QLatin1String("run"))
        return runTrialRun(args.mid(1));
    if (what == QLatin1String("list"))
        return runTrialList(args.mid(1));
    if (what == QLatin1String("resume"))
        return runTrialResume(args.mid(1));
    if (what == QLatin1String("attach-emg"))
        return runTrialAttachEmg(args.mid(1));
    const QString usage = QString::fromUtf8(kTrialUsage);
    if (what == QLatin1String("--help")) {
        printText(usage);
        return ExitOk;
    }
    return usageFailure(what.isEmpty()
                            ? QStringLiteral("trial needs a subcommand (run, list, resume, attach-emg)")
                            : QStringLiteral("unknown trial subcommand '%1'").arg(what),
                        usage);
}

} // namespace sare::cli
