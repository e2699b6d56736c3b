// sare: the command-line face of SARE Studio (DESIGN §10). Dispatches to the
// subcommands; each parses its own options and prints text or --json.

#include "SareVersion.h"
#include "app/cli/CommandLine.h"
#include "app/cli/Commands.h"
#include "app/cli/Output.h"
#include "core/storage/LocalFile.h"

#include <QCoreApplication>
#include <cstdio>
#include <cstring>
#include <exception>

namespace {

const char *const kUsage = R"(usage: sare COMMAND [OPTIONS]

Commands:
  model sks|msam|lift|sensitivity
                          the paper's physical models; E's sensitivity to the subject model
                          (sare model --help)
  emg filter|summary|channels
                          EMG analysis of LabChart text, EDF/EDF+ or CSV files
  simulate                run the closed loop on the simulated suit, record EDF+
  record --connect URL    record a suit session (a suit on can0, a bench emulator, sim) to EDF+
  emulate --connect URL   the simulated suit's SKS and actuator nodes alone on a bus, as its firmware
  recover FILE.edf        repair an EDF+ recording cut short by a crash
  trial run|list|resume   run a trial protocol for virtual subjects, write EDF+, results and report.pdf
  fit --worker CODE       fit the suit to a worker (baseline, three stoops, SKS calibration,
                          thresholds) on a suit or --simulate, stored in the studio database
  report                  print a trial's efficiency report (PDF, CSV) from its results.json
                          or from a session in the studio database (--db FILE --session ID)
  db verify --db FILE     verify the studio database's audit trail (keyed MACs, head, triggers),
                          and --against a results.json or recording that it still holds their head
  replay RECORDING        replay a recorded session through other controller parameters
                          (--params, --against): activation, release, assist per lift
  can dbc                 print the suit's CAN frame table
  bench emg|import|control
                          measure EMG pipeline, importer and controller speed

Options:
  --help                  this text (after a command: that command's help)
  --version               program version

Every command accepts --json where it prints results; errors go to stderr and
the exit code is 0 on success, 1 on a failure, 2 on a usage error.)";

int runBench(const QStringList &args)
{
    using namespace sare::cli;
    const QString what = args.value(0);
    if (what == QLatin1String("emg"))
        return runBenchEmg(args.mid(1));
    if (what == QLatin1String("import"))
        return runBenchImport(args.mid(1));
    if (what == QLatin1String("control"))
        return runBenchControl(args.mid(1));
    const QString usage = QStringLiteral("usage: sare bench emg|import|control [OPTIONS] [--json]");
    if (what == QLatin1String("--help")) {
        printText(usage);
        return ExitOk;
    }
    return usageFailure(what.isEmpty() ? QStringLiteral("bench needs a target")
                                       : QStringLiteral("unknown bench target '%1'").arg(what),
                        usage);
}

} // namespace

int main(int argc, char **argv)
{
#ifdef SARE_HAS_REPORT_PDF
    // The report's PDF needs fonts, hence a QGuiApplication instead of the QCoreApplication below;
    // `sare trial` writes one too.
    if (argc > 1 && (std::strcmp(argv[1], "report") == 0 || std::strcmp(argv[1], "trial") == 0))
        return sare::cli::offscreenMain(argc, argv);
#endif
    QCoreApplication app(argc, argv);
    QCoreApplication::setApplicationName(QStringLiteral("sare"));
    QCoreApplication::setOrganizationName(QStringLiteral("SARE Studio"));
    QCoreApplication::setApplicationVersion(QStringLiteral(SARE_VERSION));

    using namespace sare::cli;
    // Not QCoreApplication::arguments(): Qt decodes argv as UTF-8 only, so a file name with a
    // byte that is not UTF-8 would no longer open (core/storage/LocalFile.h).
    QStringList args;
    for (int i = 1; i < argc; ++i)
        args << sare::storage::fileNameFromArgument(argv[i]);
    const QString usage = QString::fromUtf8(kUsage);
    if (args.isEmpty())
        return usageFailure(QStringLiteral("no command given"), usage);

    const QString command = args.first();
    const QStringList rest = args.mid(1);
    try {
        if (command == QLatin1String("--help") || command == QLatin1String("-h") ||
            command == QLatin1String("help")) {
            printText(usage);
            return ExitOk;
        }
        if (command == QLatin1String("--version")) {
            printText(
                QStringLiteral("sare " SARE_VERSION_FULL "\nQt %1").arg(QString::fromLatin1(qVersion())));
            return ExitOk;
        }
        if (command == QLatin1String("model"))
            return runModel(rest);
        if (command == QLatin1String("emg"))
            return runEmg(rest);
        if (command == QLatin1String("bench"))
            return runBench(rest);
        if (command == QLatin1String("can"))
            return runCan(rest);
        if (command == QLatin1String("simulate"))
            return runSimulate(rest);
        if (command == QLatin1String("record"))
            return runRecord(rest);
        if (command == QLatin1String("emulate"))
            return runEmulate(rest);
        if (command == QLatin1String("recover"))
            return runRecover(rest);
        if (command == QLatin1String("trial"))
            return runTrial(rest);
        if (command == QLatin1String("fit"))
            return runFit(rest);
        if (command == QLatin1String("db"))
            return runDb(rest);
        if (command == QLatin1String("replay"))
            return runReplay(rest);
        if (command == QLatin1String("report"))
            return runtimeFailure(
                QStringLiteral("this sare was built without the report (SARE_BUILD_GUI=OFF)"));
        return usageFailure(QStringLiteral("unknown command '%1'").arg(command), usage);
    } catch (const UsageError &e) {
        // Commands normally catch their own usage errors to print their own usage.
        return usageFailure(e.message(), usage);
    } catch (const std::exception &e) {
        return runtimeFailure(QString::fromUtf8(e.what()));
    }
}
