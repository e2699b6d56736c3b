// sare-studio: the GUI composition root. Builds the one SuitConnection, the
// live history, the window with its safety strip and screens; --simulate or
// --connect connects at start, otherwise the connection screen opens with the
// last connection offered. --screen opens a screen, --screenshot renders the
// window to a PNG.

#include "SareVersion.h"
#include "app/studio/StudioWorkstation.h"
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
#include <QJsonDocument>
#include <QJsonObject>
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

    QCommandLineParser parser;
    parser.setApplicationDescription(
        QStringLiteral("SARE Studio: operate the SARE soft spine-assist exosuit over CAN, fit it to a "
                       "worker, run lifting trials and analyse their EMG."));
    parser.addHelpOption();
    const QCommandLineOption version({QStringLiteral("v"), QStringLiteral("version")},
                                     QStringLiteral("Displays version information."));
    parser.addOption(version);
    const QCommandLineOption simulate(
        QStringLiteral("simulate"),
        QStringLiteral("Connect to the in-process simulated suit (same as --connect sim)."));
    const QCommandLineOption connection(
        QStringLiteral("connect"),
        QStringLiteral("Suit connection: socketcan:can0, virtualcan:tcp://HOST:PORT/can0, sim."),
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
    const QCommandLineOption windowSize(QStringLiteral("window-size"),
                                        QStringLiteral("Open the window at WIDTHxHEIGHT (e.g. 1024x640)."),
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
                       "studio.sqlite in the user's data directory."),
        QStringLiteral("FILE"));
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
                       "Reports screen."),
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

    // Workers, fittings, parameter sets and the audit trail. Without it the program still runs
    // the suit; the screens say their data is not kept.
    QString databaseError;
    std::unique_ptr<sare::storage::StudioDatabase> studioDatabase = sare::storage::StudioDatabase::open(
        parser.isSet(database) ? parser.value(database) : sare::storage::StudioDatabase::defaultPath(),
        &databaseError);
    if (!studioDatabase)
        std::fprintf(stderr, "sare-studio: %s\n", qPrintable(databaseError));

    sare::studio::StudioWorkstation workstation(studioDatabase.get(), actor);
    sare::ui::MainWindow &window = workstation.window();
    sare::ui::SuitConnection &suit = workstation.connection();

    if (parser.isSet(results))
        workstation.reportsScreen()->openResults(parser.value(results));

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
        window.resize(w, h);
    }

    const QString connectionString = parser.isSet(connection)
                                         ? parser.value(connection)
                                         : (parser.isSet(simulate) ? QStringLiteral("sim") : QString());
    QString startScreen = QStringLiteral("connection");
    if (!connectionString.isEmpty()) {
        QString error;
        if (!suit.connectTo(connectionString, &error)) {
            // The connection screen shows the reason; stderr serves scripts.
            std::fprintf(stderr, "sare-studio: cannot connect to %s: %s\n", qPrintable(connectionString),
                         qPrintable(error));
            workstation.connectionScreen()->setConnectionText(connectionString);
        } else {
            const QString last = sare::ui::MainWindow::lastScreen();
            startScreen = window.screenIds().contains(last) ? last : QStringLiteral("live");
        }
    }
    if (parser.isSet(screen)) {
        startScreen = parser.value(screen);
        if (!window.screenIds().contains(startScreen)) {
            std::fprintf(stderr, "sare-studio: no screen '%s' (screens: %s)\n", qPrintable(startScreen),
                         qPrintable(window.screenIds().join(QStringLiteral(", "))));
            return 2;
        }
    }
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
    return exitCode != 0 ? exitCode : rc;
}
