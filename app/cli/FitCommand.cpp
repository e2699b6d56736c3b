// sare fit: the Fitting screen's procedure from a terminal (docs/fitting.md). The worker is found by
// code in the studio database or added (its record checked as the screen checks it), the suit
// connected, the donning checklist confirmed, the upright baseline and three full stoops captured
// (core/fitting/FittingProcedure, fed by app/cli/HeadlessFitting), and the SKS calibration with
// its suggested thresholds stored as a fitting and a parameter set for the worker. Any refusal
// stores nothing.

#include "app/cli/CommandLine.h"
#include "app/cli/Commands.h"
#include "app/cli/FitOutput.h"
#include "app/cli/HeadlessFitting.h"
#include "app/cli/Output.h"
#include "app/cli/StopSignals.h"
#include "app/cli/TerminalKeys.h"
#include "app/session/ComposedSuitSession.h"

#include "core/fitting/WorkerValidation.h"

#include <QElapsedTimer>
#include <cmath>
#include <cstdio>
#include <limits>
#include <memory>

namespace sare::cli {

namespace {

const char *const kFitUsage =
    R"(usage: sare fit (--connect URL | --simulate) --worker CODE [--height M --mass KG] --db FILE
                [--operator NAME] [--donned] [--connect-timeout S] [--stoop-timeout S] [--json]

  --connect URL       the suit: socketcan:can0, virtualcan:tcp://127.0.0.1:PORT/can0, or sim (the
                      simulated suit at its worker's own pace)
  --simulate          the simulated suit in fast lockstep (the whole fitting in about a second)
  --worker CODE       the worker's pseudonymous code (e.g. W-017), found in the database or added
  --height M, --mass KG  the worker's height and mass: required to add a worker (checked as the
                      Fitting screen checks them); a stored worker's must match when given
  --db FILE           the studio database the fitting and its parameter set are stored in
  --operator NAME     who fits the suit (default: $USER)
  --donned            the operator has checked every item of the donning checklist (sare fit
                      without it prints the list); implied on the simulated suit
  --connect-timeout S give up when both suit nodes do not answer within S seconds (default 5)
  --stoop-timeout S   the three full stoops must be in within S seconds (default 120)
  --json              print the fitting, the suggested thresholds and the stored ids as one object

The worker stands still for the 5 s baseline, then stoops fully three times (the simulated worker is
told so). Progress goes to stderr; Esc is the E-stop, q aborts, so do SIGINT and SIGTERM. The
controller stays disarmed throughout and the fitting is refused when it is armed. Exit 1, with
nothing stored, when the worker's record is refused, no suit answers, the baseline was not still,
the stoops were too shallow, the calibration's R² is below 0.98 or the fitting was stopped.)";

constexpr double kAnyNumber = 1e9; // out-of-range values are the worker check's to name

struct FitOptions {
    QString connection; // "sim" with simulate
    bool simulate = false;
    QString workerCode, dbPath, operatorName;
    std::optional<double> heightM, massKg;
    bool donned = false, json = false;
    double connectTimeoutS = 5.0, stoopTimeoutS = 120.0;
};

FitOptions parse(const QStringList &args, bool *help)
{
    const CommandLine cl(args,
                         {QStringLiteral("connect"), QStringLiteral("worker"), QStringLiteral("height"),
                          QStringLiteral("mass"), QStringLiteral("db"), QStringLiteral("operator"),
                          QStringLiteral("connect-timeout"), QStringLiteral("stoop-timeout")},
                         {QStringLiteral("simulate"), QStringLiteral("donned"), QStringLiteral("json"),
                          QStringLiteral("help")});
    *help = cl.flag(QStringLiteral("help"));
    FitOptions o;
    if (*help)
        return o;
    if (!cl.positional().isEmpty())
        throw UsageError(QStringLiteral("unexpected argument '%1'").arg(cl.positional().first()));
    o.simulate = cl.flag(QStringLiteral("simulate"));
    if (o.simulate == cl.has(QStringLiteral("connect")))
        throw UsageError(QStringLiteral("give either --connect URL or --simulate"));
    o.connection = o.simulate ? QStringLiteral("sim") : cl.requiredText(QStringLiteral("connect"));
    o.workerCode = cl.requiredText(QStringLiteral("worker")).trimmed();
    o.dbPath = cl.requiredText(QStringLiteral("db"));
    o.operatorName = cl.text(QStringLiteral("operator"), qEnvironmentVariable("USER")).trimmed();
    if (cl.has(QStringLiteral("height")))
        o.heightM = cl.number(QStringLiteral("height"), -kAnyNumber, kAnyNumber);
    if (cl.has(QStringLiteral("mass")))
        o.massKg = cl.number(QStringLiteral("mass"), -kAnyNumber, kAnyNumber);
    o.donned = cl.flag(QStringLiteral("donned"));
    o.json = cl.flag(QStringLiteral("json"));
    o.connectTimeoutS = cl.number(QStringLiteral("connect-timeout"), 5.0, 0.1, 600.0);
    o.stoopTimeoutS = cl.number(QStringLiteral("stoop-timeout"), 120.0, 5.0, 3600.0);
    return o;
}

// The stored worker of that code, or a new one from the command line (id 0, stored with its first
// fitting); nullopt with *why naming the field when it cannot be.
std::optional<storage::WorkerRecord> workerFor(const storage::StudioDatabase &db, const FitOptions &o,
                                               QString *why)
{
    for (const storage::WorkerRecord &w : db.workers()) {
        if (w.code != o.workerCode)
            continue;
        // A worker's record is kept as stored; different figures mean another worker or a typing slip.
        if (o.heightM && std::abs(*o.heightM - w.heightM) > 0.005) {
            *why = QStringLiteral("worker %1 is stored with height %2 m, not %3 m (--height)")
                       .arg(w.code)
                       .arg(w.heightM, 0, 'f', 2)
                       .arg(*o.heightM, 0, 'f', 2);
            return std::nullopt;
        }
        if (o.massKg && std::abs(*o.massKg - w.massKg) > 0.05) {
            *why = QStringLiteral("worker %1 is stored with mass %2 kg, not %3 kg (--mass)")
                       .arg(w.code)
                       .arg(w.massKg, 0, 'f', 1)
                       .arg(*o.massKg, 0, 'f', 1);
            return std::nullopt;
        }
        return w;
    }
    if (!o.heightM || !o.massKg) {
        *why = QStringLiteral("worker %1 is not in %2: give %3 to add it")
                   .arg(o.workerCode, db.path(),
                        !o.heightM && !o.massKg ? QStringLiteral("--height and --mass")
                        : !o.heightM            ? QStringLiteral("--height")
                                                : QStringLiteral("--mass"));
        return std::nullopt;
    }
    storage::WorkerRecord w;
    w.code = o.workerCode;
    w.heightM = *o.heightM;
    w.massKg = *o.massKg;
    if (const QStringList problems = fitting::WorkerValidation::problems(w); !problems.isEmpty()) {
        *why = QStringLiteral("worker %1: %2").arg(o.workerCode, problems.join(QLatin1Char(' ')));
        return std::nullopt;
    }
    return w;
}

QString checklistText(const fitting::DonningChecklist &checklist)
{
    QString text = QStringLiteral("donning checklist (check each item while the worker puts the suit on):");
    for (const QString &item : checklist.items())
        text += QStringLiteral("\n  [ ] ") + item;
    return text;
}

void progressLine(const QString &line)
{
    std::fprintf(stderr, "fit: %s\n", qUtf8Printable(line));
    std::fflush(stderr);
}

} // namespace

int runFit(const QStringList &args)
{
    quietVirtualCan();
    FitOptions o;
    if (const auto exit = parseCommand(parse, args, QString::fromUtf8(kFitUsage), o))
        return *exit;
    const auto refuse = [](const QString &why) {
        const QString sentence = why.endsWith(QLatin1Char('.')) ? why : why + QLatin1Char('.');
        return runtimeFailure(QStringLiteral("fit: %1 Nothing was stored.").arg(sentence));
    };

    QString error;
    const std::unique_ptr<storage::StudioDatabase> db = storage::StudioDatabase::open(o.dbPath, &error);
    if (!db)
        return refuse(error);
    const std::optional<storage::WorkerRecord> worker = workerFor(*db, o, &error);
    if (!worker)
        return refuse(error);

    const control::ControllerParameters metadata = control::ControllerParameters::loadBuiltIn();
    // What the session's controller runs with, as the screen starts from the connection's settings.
    const control::ControllerSettings settings;
    const control::ParameterValues current = control::ControllerParameters::fromSettings(settings);
    fitting::FittingProcedure procedure(metadata, current);
    // The procedure fits only a stored worker; a new one is stored with its fitting (FitOutput.h),
    // so until then it stands in under an id no stored row has.
    storage::WorkerRecord chosen = *worker;
    if (chosen.id <= 0)
        chosen.id = std::numeric_limits<qint64>::max();
    if (!procedure.chooseWorker(chosen))
        return refuse(QStringLiteral("worker %1: %2").arg(o.workerCode, procedure.lastRefusal()));
    // A simulated worker wears the simulated suit as it should; a real one is checked by the operator.
    const bool simulatedSuit = composition::isSimulatedConnection(o.connection);
    if (!o.donned && !simulatedSuit) {
        std::fprintf(stderr, "%s\n", qUtf8Printable(checklistText(procedure.checklist())));
        return refuse(
            QStringLiteral("check the donning list above with the worker, then run again with --donned"));
    }
    for (int i = 0; i < procedure.checklist().size(); ++i)
        procedure.checklist().setTicked(i, true);
    if (!procedure.confirmDonning())
        return refuse(procedure.lastRefusal());

    StopSignals::install();
    devices::LiveSignals live;
    composition::SimulatedWorker simulatedWorker;
    simulatedWorker.lockstep = o.simulate;
    simulatedWorker.followsCues = true; // upright until told to stoop
    composition::ComposedSuitSession composed(o.connection, settings, &live, simulatedWorker);
    QString stopReason;
    std::unique_ptr<TerminalKeys> keys;
    if (!composed.lockstep()) {
        keys = std::make_unique<TerminalKeys>();
        QObject::connect(keys.get(), &TerminalKeys::keyPressed, keys.get(), [&](char key) {
            if (key == 0x1b) { // Esc is the E-stop here as everywhere in SARE Studio
                composed.session().emergencyStop();
                stopReason = QStringLiteral("EMERGENCY STOP (Esc)");
            } else if (key == 'q' || key == 'a') {
                stopReason = QStringLiteral("aborted by the operator");
            }
        });
    }
    HeadlessFittingOptions options;
    options.connectTimeoutS = o.connectTimeoutS;
    options.flexionTimeoutS = o.stoopTimeoutS;
    if (!composed.lockstep())
        options.progress = progressLine;
    options.stopRequested = [&stopReason] {
        if (const int signal = StopSignals::received())
            return QStringLiteral("stopped by signal %1").arg(signal);
        return stopReason;
    };
    QElapsedTimer wall;
    wall.start();
    HeadlessFitting run(composed, live, procedure, options);
    if (!run.connect(&error))
        return StopSignals::received() ? 128 + StopSignals::received() : refuse(error);
    if (!composed.lockstep())
        progressLine(QStringLiteral("%1; both nodes online").arg(composed.session().status().linkText));
    const bool captured = run.capture(&error);
    FitRun info;
    info.connection = o.simulate ? QStringLiteral("sim (lockstep)") : o.connection;
    info.operatorName = o.operatorName;
    info.sessionS = run.sessionS();
    info.stalls = run.stalls();
    run.disconnect();
    info.wallS = double(wall.nsecsElapsed()) * 1e-9;
    if (!captured) {
        refuse(error);
        return StopSignals::received() ? 128 + StopSignals::received() : ExitFailure;
    }

    const std::optional<StoredFitting> stored = fitting::storeFitting(
        *db, *worker, procedure, o.operatorName, QDateTime::currentDateTimeUtc(), &error);
    if (!stored)
        return refuse(QStringLiteral("the fitting could not be stored: %1").arg(error));
    const QJsonObject report = fitReportJson(procedure, metadata, current, *stored, info);
    if (o.json)
        printJson(report);
    else
        printText(fitReportText(report));
    return ExitOk;
}

} // namespace sare::cli
