#pragma once
#include <QMainWindow>
#include <QPointer>
#include <QRect>
#include <QStringList>
#include <functional>

class QLabel;
class QMessageBox;
class QTabWidget;
class QVBoxLayout;

namespace sare::ui {

class AssistGuard;
class StudyPushDialog;
class SuitConnection;

// The application frame: menus, the safety strip above the work screens (tabs),
// and a status bar that says truthfully where the suit connection stands.
// Screens and the strip are added by the composition root (app/studio).
class MainWindow : public QMainWindow {
    Q_OBJECT
public:
    explicit MainWindow(QWidget *parent = nullptr);

    // id is what --screen names ("connection", "live", "thresholds", "fitting", "faults", ...).
    // Return presses the screen's focused push button.
    void addScreen(const QString &id, QWidget *screen, const QString &title);
    bool showScreen(const QString &id); // false when no screen has that id
    QStringList screenIds() const;
    QString currentScreenId() const;
    void setConnectionText(const QString &text, bool online);

    // Shown above the screens, on every one of them (the window takes ownership).
    void setSafetyStrip(QWidget *strip);
    // The status bar follows this connection; File ▸ Disconnect and closing ask the guard first.
    void watchConnection(SuitConnection &connection, AssistGuard *guard);

    // File ▸ Push to study database… pushes this studio database (a file; empty: none is open, and
    // the item is disabled) with pushedBy as who pushed (docs/architecture.md, "Pushing from the GUI").
    void setStudyPushSource(const QString &siteDatabase, const QString &pushedBy);
    // What the menu item does: opens the push dialog, or raises the one already open.
    StudyPushDialog *openStudyPush();

    // Quitting, closing and File ▸ Disconnect ask first while this says what is busy ("A trial is
    // running (scenario 2 of 4, lift 3 of 10)"; empty: nothing), whether the suit is armed or
    // not; stop(why) is called when the operator answers yes (MainWindowBusy.cpp).
    void setBusyQuestion(std::function<QString()> whatIsBusy, std::function<void(const QString &)> stop);
    // The quit a signal asks for (SIGTERM, SIGHUP): nobody is there to answer a question, so it
    // closes the open dialogs unanswered, stops what is busy with why (as "stop it and quit"
    // does), disarms through the guard and waits for the controller to leave the assist states
    // (E-stop after the guard's timeout), then closes the window. Called again while it waits,
    // it E-stops the suit at once.
    void quitWithoutAsking(const QString &why);
    bool isQuittingWithoutAsking() const { return m_quittingWithoutAsking; }

    // Window geometry and the last screen (QSettings). The restored window is fitted to the
    // screen it lands on, so the safety strip (E-STOP at its right end) is never off-screen.
    void restoreSettings();
    // frame moved and shrunk to lie inside available, keeping at least minimum (a frame rect).
    static QRect fittedToScreen(const QRect &frame, const QRect &available, const QSize &minimum);
    void saveSettings() const;
    static QString lastScreen(); // "" when none was saved

Q_SIGNALS:
    void connectRequested(); // File ▸ Connect…

public Q_SLOTS:
    void showAbout();

protected:
    void closeEvent(QCloseEvent *event) override;
    void showEvent(QShowEvent *event) override;

private:
    void buildMenus();
    void refreshConnectionText();
    void fitToScreen();
    static void pressOnReturn(QWidget *widget);

    QTabWidget *m_tabs = nullptr;
    QVBoxLayout *m_frame = nullptr;
    QLabel *m_connection = nullptr;
    SuitConnection *m_suit = nullptr;
    AssistGuard *m_guard = nullptr;
    bool m_closeApproved = false;
    bool m_quittingWithoutAsking = false;
    // Runs then() at once when nothing is busy, else after the operator agreed to stop it.
    void askToStopBusy(const QString &verb, std::function<void()> then);
    std::function<QString()> m_busy;
    std::function<void(const QString &)> m_stopBusy;
    QPointer<QMessageBox> m_busyQuestion; // the one open, if any
    QAction *m_pushAction = nullptr;
    QString m_pushSource;
    QString m_pushedBy;
    QPointer<StudyPushDialog> m_pushDialog; // the one open, if any
    bool m_fitOnShow = false;
};

} // namespace sare::ui
