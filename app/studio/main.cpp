// sare-studio: the GUI composition root. Builds the one SuitConnection, the
// live history, the window with its safety strip and screens; --simulate or
// --connect connects at start, otherwise the connection screen opens with the
// last connection offered. --screen opens a screen, --screenshot renders the
// window to a PNG. Exit codes: 0; 1 when an argument names something that cannot be had (a
// connection, a database, a results file); 2 for a malformed argument; 128 + N after signal N
// (SIGTERM, SIGHUP, SIGINT) took the normal quit path (docs/architecture.md, "Workstation shell").

#include "SareVersion.h"
#include "app/studio/QuitSignals.h"
#include "app/studio/StartupConnection.h"
#include "app/studio/StudioWorkstation.h"
#include "core/storage/DatabaseLocation.h"
#include "core/storage/StudioDatabase.h"
#include "devices/runtime/SuitSession.h"
#include "ui/MainWindow.h"
#include "ui/SuitConnection.h"
#include "ui/UiBenchmark.h"
#include "ui/WindowCapture.h"
#include "ui/screens/ConnectionScreen.h"
#include "ui/screens/ReportsScreen.h"

#include <QApplication>
#include <QCommandLineParser>
#include <QDir>
#include <QFileInfo>
#include <QJsonDocument>
#include <QJsonObject>
#include <QScreen>
#include <QSqlQuery>
#include <QTimer>
#include <cstdio>
#include <cstring>
#include <memory>

namespace {
// --help and --version answer without a display (a terminal over ssh, a packaging script): a
// QApplication would abort without one before the parser could print anything.
bool asksOnlyForText(int argc, char **argv)
{
    for (int i = 1; i < argc; ++i)
        for (const char *flag : {"-h", "-?", "--help", "--help-all", "-v", "--version"})
            if (std::strcmp(argv[i], flag) == 0)
                return true;
    return false;
}
// Declared after the database and before the workstation, so it runs once the workstation has
// closed its session and before the database closes: the write-ahead log is emptied into the
// database even when another program (sare trial run --db) keeps the file open, where the close
// alone would leave studio.sqlite-wal as it is.
struct CheckpointOnExit {
    sare::storage::StudioDatabase *database = nullptr;
    ~CheckpointOnExit()
    {
        if (database)
            QSqlQuery(database->connection()).exec(QStringLiteral("PRAGMA wal_checkpoint(TRUNCATE)"));
    }
};
} // namespace

int main(int argc, char **argv)
{
    // Qt's own file dialogs, not the desktop's: a native dialog takes Esc for itself, out of the
    // reach of the E-stop filter, and cannot be told that Esc stops the suit.
    QCoreApplication::setAttribute(Qt::AA_DontUseNativeDialogs);
    const std::unique_ptr<QCoreApplication> application = asksOnlyForText(argc, argv)
                                                              ? std::make_unique<QCoreApplication>(argc, argv)
                                                              : std::make_unique<QApplication>(argc, argv);
    QCoreApplication &app = *application;
    QCoreApplication::setApplicationName(QStringLiteral("SARE Studio"));
    QCoreApplication::setOrganizationName(QStringLiteral("SARE Studio"));
    QCoreApplication::setApplicationVersion(QStringLiteral(SARE_VERSION_FULL)); // About shows it
    // From here a logout, `systemctl stop` or a closed terminal quits the way File > Quit does.
    sare::studio::QuitSignals quitSignals;
    int quitSignal = 0;

    QCommandLineParser parser;
    parser.setApplicationDescription(QStringLiteral(
        "SARE Studio: operate the SARE soft spine-assist exosuit over CAN, fit it to a worker, run "
        "lifting trials and analyse their EMG.\n\n"
        "SIGTERM, SIGHUP and SIGINT quit as File > Quit does, without asking: a running trial is stopped "
        "and kept interrupted (resumable), the suit disarmed, recordings and the database closed. A "
        "signal inherited as ignored (nohup) stays ignored.\n"
        "Exit status: 0; 1 when the connection, --database or --results asked for cannot be had; 2 for "
        "a malformed option; 128 + N after signal N."));
    parser.addHelpOption();
    const QCommandLineOption version({QStringLiteral("v"), QStringLiteral("version")},
                                     QStringLiteral("Displays version information."));
    parser.addOption(version);
    const QCommandLineOption simulate(
        QStringLiteral("simulate"),
        QStringLiteral("Connect to the in-process simulated suit (same as --connect sim)."));
    const QCommandLineOption connection(
        QStringLiteral("connect"),
        QStringLiteral("Suit connection: socketcan:can0, virtualcan:tcp://HOST:PORT/can0, sim. Made "
                       "before the window opens; the program ends (exit 1) when it cannot be made."),
        QStringLiteral("CONNECTION"));
    const QCommandLineOption screen(
        QStringLiteral("screen"),
        QStringLiteral("Open screen NAME at start-up (connection, live, faults, ...)."),
        QStringLiteral("NAME"));
    const QCommandLineOption screenshot(QStringLiteral("screenshot"),
                                        QStringLiteral("Render the window to FILE.png, then exit."),
                                        QStringLiteral("FILE.png"));
    const QCommandLineOption statusJson(
        QStringLiteral("status-json"),
        QStringLiteral("On quitting, print the session's link and controller status as one JSON line."));
    const QCommandLineOption quitAfter(
        QStringLiteral("quit-after"),
        QStringLiteral("Quit (after the screenshot, if any) after MS milliseconds."), QStringLiteral("MS"));
    const QCommandLineOption windowSize(
        QStringLiteral("window-size"),
        QStringLiteral("Open the window at WIDTHxHEIGHT (e.g. 1024x640), at most the screen's size."),
        QStringLiteral("WxH"));
    const QCommandLineOption operatorName(
        QStringLiteral("operator"),
        QStringLiteral("Who operates, as the audit trail records it (default: the login name)."),
        QStringLiteral("NAME"));
    const QCommandLineOption role(
        QStringLiteral("role"),
        QStringLiteral("The operator's role: operator (default), clinician or engineer; "
                       "each may change what the roles before it may."),
        QStringLiteral("ROLE"));
    const QCommandLineOption database(
        QStringLiteral("database"),
        QStringLiteral("The studio database (workers, fittings, parameter sets, audit trail); default: "
                       "studio.sqlite in the user's data directory. The program ends (exit 1) when the "
                       "database given cannot be opened. A study server works too: "
                       "postgresql://USER@HOST/DBNAME, the password from ~/.pgpass or PGPASSWORD."),
        QStringLiteral("FILE|URL"));
    const QCommandLineOption listScreens(
        QStringLiteral("list-screens"),
        QStringLiteral("Print the screen names --screen accepts, then exit."));
    const QCommandLineOption benchUi(
        QStringLiteral("bench-ui"),
        QStringLiteral("Measure the live view's redraw rate and CPU use over SECONDS on the simulated suit, "
                       "armed, print them, exit."),
        QStringLiteral("SECONDS"));
    const QCommandLineOption benchUiMinimised(
        QStringLiteral("bench-ui-minimised"),
        QStringLiteral("With --bench-ui: measure with the window minimised."));
    parser.addOptions({simulate, connection, screen, screenshot, quitAfter, statusJson, windowSize,
                       operatorName, role, database, listScreens, benchUi, benchUiMinimised});
    const QCommandLineOption results(
        QStringLiteral("results"),
        QStringLiteral("Open this trial results.json (or trial directory) on the "
                       "Reports screen; the program ends (exit 1) when it cannot be read."),
        QStringLiteral("FILE"));
    parser.addOption(results);
    parser.process(app);
    if (parser.isSet(version)) {
        std::printf("sare-studio %s\n", SARE_VERSION_FULL);
        return 0;
    }

    int quitAfterMs = -1;
    if (parser.isSet(quitAfter)) {
        bool ok = false;
        quitAfterMs = parser.value(quitAfter).toInt(&ok);
        if (!ok || quitAfterMs < 0) {
            std::fprintf(stderr, "sare-studio: --quit-after needs a whole number of milliseconds\n");
            return 2;
        }
    }

    sare::control::Actor actor;
    actor.name = parser.isSet(operatorName) ? parser.value(operatorName) : qEnvironmentVariable("USER");
    if (actor.name.trimmed().isEmpty())
        actor.name = QObject::tr("unnamed operator");
    if (parser.isSet(role)) {
        const std::optional<sare::control::ParameterRole> r =
            sare::control::parseParameterRole(parser.value(role));
        if (!r) {
            std::fprintf(stderr, "sare-studio: --role is operator, clinician or engineer\n");
            return 2;
        }
        actor.role = *r;
    }

    // Workers, fittings, parameter sets and the audit trail. Without the default one the program
    // still runs the suit (the screens say their data is not kept); a --database that cannot be
    // opened ends it, since the audit trail would be kept nowhere while the operator believes it
    // is kept there. Its folder must exist: a typing error must not make folders.
    if (parser.isSet(database) && !sare::storage::isDatabaseUrl(parser.value(database))) {
        const QFileInfo file(parser.value(database));
        if (!file.absoluteDir().exists()) {
            std::fprintf(stderr, "sare-studio: --database %s: the folder %s does not exist\n",
                         qPrintable(parser.value(database)), qPrintable(file.absolutePath()));
            return 1;
        }
    }
    QString databaseError;
    std::unique_ptr<sare::storage::StudioDatabase> studioDatabase = sare::storage::StudioDatabase::open(
        parser.isSet(database) ? parser.value(database) : sare::storage::StudioDatabase::defaultPath(),
        &databaseError);
    if (!studioDatabase) {
        std::fprintf(stderr, "sare-studio: %s%s\n", parser.isSet(database) ? "--database: " : "",
                     qPrintable(databaseError));
        if (parser.isSet(database))
            return 1;
    }

    const CheckpointOnExit checkpoint{studioDatabase.get()};
    sare::studio::StudioWorkstation workstation(studioDatabase.get(), actor);
    sare::ui::MainWindow &window = workstation.window();
    sare::ui::SuitConnection &suit = workstation.connection();
    // Before this, a signal waits in its pipe (no event loop has run yet).
    QObject::connect(&quitSignals, &sare::studio::QuitSignals::received, &app, [&](int signalNumber) {
        const QString name = sare::studio::QuitSignals::name(signalNumber);
        if (quitSignal == 0) {
            quitSignal = signalNumber;
            std::fprintf(stderr, "sare-studio: %s: stopping any trial, disarming and closing\n",
                         qPrintable(name));
            // The quit path waits for the disarm at most the guard's timeout; should anything
            // else hold the window open, the program still ends (the session closes on the way).
            QTimer::singleShot(15000, &app, [] {
                std::fprintf(stderr, "sare-studio: the window did not close within 15 s; quitting\n");
                QCoreApplication::exit();
            });
        }
        workstation.quitForSignal(signalNumber);
    });

    if (parser.isSet(benchUi)) {
        sare::ui::UiBenchmarkOptions options;
        bool ok = false;
        options.seconds = parser.value(benchUi).toDouble(&ok);
        if (!ok || !(options.seconds > 0.0)) {
            std::fprintf(stderr, "sare-studio: --bench-ui needs a number of seconds above 0\n");
            return 2;
        }
        options.minimised = parser.isSet(benchUiMinimised);
        if (parser.isSet(connection))
            options.connection = parser.value(connection);
        window.showScreen(QStringLiteral("live"));
        const sare::ui::UiBenchmarkResult result =
            sare::ui::runUiBenchmark(window, *workstation.liveScreen(), suit, options);
        std::printf("%s", qPrintable(sare::ui::describe(result)));
        if (quitSignal != 0)
            return 128 + quitSignal;
        return result.error.isEmpty() ? 0 : 1;
    }

    if (parser.isSet(listScreens)) {
        std::printf("%s\n", qPrintable(window.screenIds().join(QLatin1Char('\n'))));
        return 0;
    }
    // An explicit size wins over the saved one (which restoring would fit to the screen).
    if (!parser.isSet(windowSize))
        window.restoreSettings();
    if (parser.isSet(windowSize)) {
        const QStringList wh = parser.value(windowSize).split(QLatin1Char('x'));
        const int w = wh.size() == 2 ? wh[0].toInt() : 0, h = wh.size() == 2 ? wh[1].toInt() : 0;
        if (w < window.minimumWidth() || h < window.minimumHeight()) {
            std::fprintf(stderr, "sare-studio: --window-size needs WIDTHxHEIGHT of at least %dx%d\n",
                         window.minimumWidth(), window.minimumHeight());
            return 2;
        }
        // No larger than the screen: a window the size of 99999x99999 has no backing store to
        // paint into (and Qt crashed trying).
        const QScreen *monitor = window.screen();
        const QRect available = monitor ? monitor->availableGeometry() : QRect();
        const QSize fitted =
            sare::ui::MainWindow::fittedToScreen(QRect(0, 0, w, h), available, window.minimumSize()).size();
        if (fitted != QSize(w, h))
            std::fprintf(stderr,
                         "sare-studio: --window-size %dx%d does not fit the screen (%dx%d available): "
                         "opening at %dx%d\n",
                         w, h, available.width(), available.height(), fitted.width(), fitted.height());
        window.resize(fitted);
    }

    QString startScreen = QStringLiteral("connection");
    if (parser.isSet(screen) && !window.screenIds().contains(parser.value(screen))) {
        std::fprintf(stderr, "sare-studio: no screen '%s' (screens: %s)\n", qPrintable(parser.value(screen)),
                     qPrintable(window.screenIds().join(QStringLiteral(", "))));
        return 2;
    }
    if (parser.isSet(results) && !workstation.reportsScreen()->openResults(parser.value(results))) {
        std::fprintf(stderr, "sare-studio: --results %s: %s\n", qPrintable(parser.value(results)),
                     qPrintable(workstation.reportsScreen()->lastError()));
        return 1;
    }

    const QString connectionString = parser.isSet(connection)
                                         ? parser.value(connection)
                                         : (parser.isSet(simulate) ? QStringLiteral("sim") : QString());
    if (!connectionString.isEmpty()) {
        // Asked for on the command line: made before the window opens, or the program ends.
        QString error;
        bool connected = suit.connectTo(connectionString, &error);
        if (connected) {
            const sare::studio::FirstLinkAttempt link = sare::studio::waitForFirstLinkAttempt(
                *suit.session(), 10000, [&] { return quitSignal != 0; });
            connected = link.connected;
            error = link.text;
        }
        if (quitSignal != 0)
            return 128 + quitSignal;
        if (!connected) {
            std::fprintf(stderr, "sare-studio: cannot connect to %s: %s\n", qPrintable(connectionString),
                         qPrintable(error));
            return 1;
        }
        const QString last = sare::ui::MainWindow::lastScreen();
        startScreen = window.screenIds().contains(last) ? last : QStringLiteral("live");
    }
    if (parser.isSet(screen))
        startScreen = parser.value(screen);
    window.showScreen(startScreen);
    window.show();

    int exitCode = 0;
    if (parser.isSet(screenshot) || quitAfterMs >= 0) {
        const QString path = parser.value(screenshot);
        QTimer::singleShot(quitAfterMs < 0 ? 500 : quitAfterMs, &app, [&] {
            if (!path.isEmpty()) {
                const QString error = sare::ui::captureWidgetToPng(&window, path);
                if (!error.isEmpty()) {
                    std::fprintf(stderr, "sare-studio: %s\n", qPrintable(error));
                    exitCode = 1;
                }
            }
            app.quit();
        });
    }
    const int rc = app.exec();
    if (parser.isSet(statusJson)) {
        // For scripts and tests (two programs side by side must not see each other's frames).
        const sare::runtime::SuitSession *session = suit.session();
        QJsonObject o{{QStringLiteral("connected"), session != nullptr},
                      {QStringLiteral("screen"), window.currentScreenId()}};
        if (session) {
            const sare::runtime::SessionStatus st = session->status();
            o[QStringLiteral("frames_received")] = double(st.statistics.codec.accepted);
            o[QStringLiteral("frames_rejected")] = double(st.statistics.codec.rejectedTotal());
            o[QStringLiteral("counter_gaps")] = double(st.statistics.codec.lostFrames);
            o[QStringLiteral("controller_state")] =
                QLatin1String(sare::control::toString(st.controllerState));
            o[QStringLiteral("faults")] = int(session->faults().size());
            o[QStringLiteral("host_stalls")] = double(st.hostStalls);
            // As `sare record --json` says them: whether the link is up and each node is heard.
            o[QStringLiteral("link_state")] = st.linkState == sare::devices::SuitLink::State::Connected
                                                  ? QStringLiteral("connected")
                                                  : QStringLiteral("not connected");
            const auto node = [&st](sare::devices::NodeId id) {
                return QJsonObject{{QStringLiteral("online"), st.statistics.online(id)}};
            };
            o[QStringLiteral("nodes")] =
                QJsonObject{{QStringLiteral("sks"), node(sare::devices::NodeId::Sks)},
                            {QStringLiteral("actuator"), node(sare::devices::NodeId::Actuator)}};
        }
        std::printf("%s\n", QJsonDocument(o).toJson(QJsonDocument::Compact).constData());
    }
    if (quitSignal != 0)
        return 128 + quitSignal; // as a shell reports a process its signal ended
    return exitCode != 0 ? exitCode : rc;
}
