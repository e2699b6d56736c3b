// sare-studio: the GUI composition root. Builds the window and, with
// --simulate, the simulated suit; --screenshot renders the window to a PNG.

#include "ui/MainWindow.h"
#include "ui/WindowCapture.h"

#include <QApplication>
#include <QCommandLineParser>
#include <QTimer>
#include <cstdio>

int main(int argc, char **argv)
{
    QApplication app(argc, argv);
    QApplication::setApplicationName(QStringLiteral("SARE Studio"));
    QApplication::setOrganizationName(QStringLiteral("SARE Studio"));
    QApplication::setApplicationVersion(QStringLiteral(SARE_VERSION));

    QCommandLineParser parser;
    parser.setApplicationDescription(QStringLiteral("SARE Studio: operate the SARE spine exosuit"));
    parser.addHelpOption();
    parser.addVersionOption();
    const QCommandLineOption simulate(QStringLiteral("simulate"), QStringLiteral("Connect to the simulated suit."));
    const QCommandLineOption screenshot(QStringLiteral("screenshot"),
                                        QStringLiteral("Render the window to FILE.png, then exit."),
                                        QStringLiteral("FILE.png"));
    const QCommandLineOption quitAfter(QStringLiteral("quit-after"),
                                       QStringLiteral("Quit (after the screenshot, if any) after MS milliseconds."),
                                       QStringLiteral("MS"));
    parser.addOptions({simulate, screenshot, quitAfter});
    parser.process(app);

    int quitAfterMs = -1;
    if (parser.isSet(quitAfter)) {
        bool ok = false;
        quitAfterMs = parser.value(quitAfter).toInt(&ok);
        if (!ok || quitAfterMs < 0) {
            std::fprintf(stderr, "sare-studio: --quit-after needs a whole number of milliseconds\n");
            return 2;
        }
    }

    sare::ui::MainWindow window;
    if (parser.isSet(simulate))
        window.setConnectionText(QObject::tr("Suit: simulated"), true);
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
    return exitCode != 0 ? exitCode : rc;
}
