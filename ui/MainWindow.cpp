#include "ui/MainWindow.h"

#include "devices/runtime/SuitSession.h"
#include "ui/AboutDialog.h"
#include "ui/AssistGuard.h"
#include "ui/StudyPushDialog.h"
#include "ui/SuitConnection.h"

#include <QAction>
#include <QApplication>
#include <QCloseEvent>
#include <QGuiApplication>
#include <QLabel>
#include <QMenuBar>
#include <QMessageBox>
#include <QPushButton>
#include <QScreen>
#include <QSettings>
#include <QStatusBar>
#include <QTabWidget>
#include <QTimer>
#include <QVBoxLayout>
#include <algorithm>

namespace sare::ui {

namespace {
const QString kGeometryKey = QStringLiteral("window/geometry");
const QString kScreenKey = QStringLiteral("window/lastScreen");
} // namespace

MainWindow::MainWindow(QWidget *parent) : QMainWindow(parent)
{
    setObjectName(QStringLiteral("mainWindow"));
    setWindowTitle(tr("SARE Studio"));
    auto *central = new QWidget(this);
    m_frame = new QVBoxLayout(central);
    m_frame->setContentsMargins(0, 0, 0, 0);
    m_frame->setSpacing(0);
    m_tabs = new QTabWidget(central);
    m_tabs->setObjectName(QStringLiteral("screens"));
    m_tabs->setDocumentMode(true);
    m_frame->addWidget(m_tabs, 1);
    setCentralWidget(central);

    m_connection = new QLabel(this);
    m_connection->setObjectName(QStringLiteral("connectionStatus"));
    statusBar()->addPermanentWidget(m_connection);
    setConnectionText(tr("Suit: not connected"), false);

    buildMenus();
    setMinimumSize(1000, 600); // fits a 1024×640 screen with its window frame
    resize(1280, 800);
}

void MainWindow::addScreen(const QString &id, QWidget *screen, const QString &title)
{
    screen->setProperty("screenId", id);
    pressOnReturn(screen);
    m_tabs->addTab(screen, title);
}

void MainWindow::pressOnReturn(QWidget *widget)
{
    // Outside a dialog a push button takes only Space; operators press Return on the button they
    // tabbed to. autoDefault gives Return to the focused button (and, outside dialogs, draws no
    // default frame, so nothing changes on screen).
    for (QPushButton *button : widget->findChildren<QPushButton *>())
        button->setAutoDefault(true);
}

bool MainWindow::showScreen(const QString &id)
{
    for (int i = 0; i < m_tabs->count(); ++i) {
        if (m_tabs->widget(i)->property("screenId").toString() == id) {
            m_tabs->setCurrentIndex(i);
            return true;
        }
    }
    return false;
}

QStringList MainWindow::screenIds() const
{
    QStringList ids;
    for (int i = 0; i < m_tabs->count(); ++i)
        ids << m_tabs->widget(i)->property("screenId").toString();
    return ids;
}

QString MainWindow::currentScreenId() const
{
    return m_tabs->currentWidget() ? m_tabs->currentWidget()->property("screenId").toString() : QString();
}

void MainWindow::setConnectionText(const QString &text, bool online)
{
    m_connection->setText(text);
    m_connection->setStyleSheet(online
                                    ? QStringLiteral("color: #1b7f3b; font-weight: bold; padding: 0 8px;")
                                    : QStringLiteral("color: #c62828; font-weight: bold; padding: 0 8px;"));
}

void MainWindow::setSafetyStrip(QWidget *strip)
{
    strip->setParent(centralWidget());
    pressOnReturn(strip);
    m_frame->insertWidget(0, strip);
}

void MainWindow::watchConnection(SuitConnection &connection, AssistGuard *guard)
{
    m_suit = &connection;
    m_guard = guard;
    auto *timer = new QTimer(this);
    timer->setInterval(250); // nodes going silent has no signal of its own
    connect(timer, &QTimer::timeout, this, &MainWindow::refreshConnectionText);
    connect(&connection, &SuitConnection::sessionOpened, this, [this, timer](runtime::SuitSession *s) {
        connect(s, &runtime::SuitSession::linkStateChanged, this, &MainWindow::refreshConnectionText);
        timer->start();
        refreshConnectionText();
    });
    connect(&connection, &SuitConnection::sessionClosed, this, [this, timer] {
        timer->stop();
        setConnectionText(tr("Suit: not connected"), false);
    });
    connect(&connection, &SuitConnection::connectionFailed, this, [this](const QString &to, const QString &) {
        setConnectionText(tr("Suit: %1 failed (see Connection)").arg(to), false);
    });
}

void MainWindow::refreshConnectionText()
{
    const runtime::SuitSession *s = m_suit ? m_suit->session() : nullptr;
    if (!s)
        return;
    using State = devices::SuitLink::State;
    const runtime::SessionStatus st = s->status();
    const QString name =
        m_suit->connectionString() == QLatin1String("sim") ? tr("simulated") : m_suit->connectionString();
    const bool sks = st.statistics.online(devices::NodeId::Sks);
    const bool actuator = st.statistics.online(devices::NodeId::Actuator);
    switch (st.linkState) {
    case State::Connected:
        // Green only when the suit answers: a bus with nobody on it is not a connected suit.
        if (sks && actuator)
            setConnectionText(tr("Suit: %1, connected").arg(name), true);
        else
            setConnectionText(tr("Suit: %1, bus open, %2 not answering")
                                  .arg(name, !sks && !actuator ? tr("sensor and actuator")
                                                               : (!sks ? tr("sensor") : tr("actuator"))),
                              false);
        break;
    case State::Connecting: setConnectionText(tr("Suit: %1, connecting…").arg(name), false); break;
    case State::Reconnecting:
        setConnectionText(tr("Suit: %1, LINK DOWN, retrying (%2)").arg(name, st.linkText), false);
        break;
    case State::Disconnected: setConnectionText(tr("Suit: %1, disconnected").arg(name), false); break;
    }
}

void MainWindow::buildMenus()
{
    QMenu *file = menuBar()->addMenu(tr("&File"));
    file->setObjectName(QStringLiteral("menuFile"));
    QAction *connectAction = file->addAction(tr("&Connect…"), this, [this] {
        showScreen(QStringLiteral("connection"));
        Q_EMIT connectRequested();
    });
    connectAction->setShortcut(QKeySequence(Qt::CTRL | Qt::Key_K));
    connectAction->setObjectName(QStringLiteral("actionConnect"));
    QAction *disconnectAction = file->addAction(tr("&Disconnect"), this, [this] {
        if (!m_suit)
            return;
        askToStopBusy(tr("disconnect"), [this] {
            if (m_guard)
                m_guard->runSafely(this, tr("disconnect"), [this] { m_suit->disconnectSuit(); });
            else
                m_suit->disconnectSuit();
        });
    });
    disconnectAction->setObjectName(QStringLiteral("actionDisconnect"));
    file->addSeparator();
    m_pushAction = file->addAction(tr("&Push to study database…"), this, &MainWindow::openStudyPush);
    m_pushAction->setObjectName(QStringLiteral("actionPushToStudy"));
    m_pushAction->setShortcut(QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_P));
    setStudyPushSource({}, {});
    file->addSeparator();
    QAction *quit = file->addAction(tr("&Quit"), this, &QWidget::close);
    // Ctrl+Q everywhere, also where the platform's own Quit binding is something else or none.
    QList<QKeySequence> quitKeys = QKeySequence::keyBindings(QKeySequence::Quit);
    if (!quitKeys.contains(QKeySequence(Qt::CTRL | Qt::Key_Q)))
        quitKeys << QKeySequence(Qt::CTRL | Qt::Key_Q);
    quit->setShortcuts(quitKeys);
    quit->setObjectName(QStringLiteral("actionQuit"));

    QMenu *view = menuBar()->addMenu(tr("&View"));
    QAction *next = view->addAction(tr("&Next screen"), this, [this] {
        m_tabs->setCurrentIndex((m_tabs->currentIndex() + 1) % m_tabs->count());
    });
    next->setShortcut(QKeySequence(Qt::CTRL | Qt::Key_PageDown));
    QAction *prev = view->addAction(tr("&Previous screen"), this, [this] {
        m_tabs->setCurrentIndex((m_tabs->currentIndex() + m_tabs->count() - 1) % m_tabs->count());
    });
    prev->setShortcut(QKeySequence(Qt::CTRL | Qt::Key_PageUp));

    QMenu *help = menuBar()->addMenu(tr("&Help"));
    QAction *about = help->addAction(tr("&About SARE Studio"), this, &MainWindow::showAbout);
    about->setObjectName(QStringLiteral("actionAbout"));
    help->addAction(tr("About &Qt"), qApp, &QApplication::aboutQt);
}

void MainWindow::setStudyPushSource(const QString &siteDatabase, const QString &pushedBy)
{
    m_pushSource = siteDatabase;
    m_pushedBy = pushedBy;
    m_pushAction->setEnabled(!siteDatabase.isEmpty());
    m_pushAction->setStatusTip(
        siteDatabase.isEmpty()
            ? tr("No studio database is open (sare-studio --database FILE): nothing to push")
            : tr("Send this site's sessions and audit trail to the study's database"));
}

StudyPushDialog *MainWindow::openStudyPush()
{
    if (m_pushSource.isEmpty())
        return nullptr;
    if (!m_pushDialog) {
        // Not modal: the suit and the screens stay at hand while a long push runs.
        m_pushDialog = new StudyPushDialog(m_pushSource, m_pushedBy, this);
        m_pushDialog->setAttribute(Qt::WA_DeleteOnClose);
    }
    m_pushDialog->show();
    m_pushDialog->raise();
    m_pushDialog->activateWindow();
    return m_pushDialog;
}

void MainWindow::restoreSettings()
{
    const QByteArray saved = QSettings().value(kGeometryKey).toByteArray();
    if (saved.isEmpty() || !restoreGeometry(saved))
        return;
    m_fitOnShow = !isVisible(); // the window frame's size is known once the platform shows it
    fitToScreen();
}

void MainWindow::fitToScreen()
{
    // The geometry was saved on another monitor, a larger one, or before the resolution changed:
    // Qt keeps it as saved when its screen still exists, even where it overhangs the screen.
    if (isMaximized() || isFullScreen())
        return;
    const QRect frame = frameGeometry();
    QScreen *screen = QGuiApplication::screenAt(frame.center());
    if (!screen)
        screen = QGuiApplication::primaryScreen();
    if (!screen)
        return;
    const QRect fitted = fittedToScreen(frame, screen->availableGeometry(), minimumSize());
    if (fitted == frame)
        return;
    // The window frame (title bar, borders) is outside geometry(): keep its margins.
    const QMargins decoration(geometry().left() - frame.left(), geometry().top() - frame.top(),
                              frame.right() - geometry().right(), frame.bottom() - geometry().bottom());
    setGeometry(fitted.marginsRemoved(decoration));
}

void MainWindow::showEvent(QShowEvent *event)
{
    QMainWindow::showEvent(event);
    if (!m_fitOnShow)
        return;
    m_fitOnShow = false;
    fitToScreen();
    // A window manager may add its frame after the show: fit again once it has.
    QTimer::singleShot(0, this, &MainWindow::fitToScreen);
}

QRect MainWindow::fittedToScreen(const QRect &frame, const QRect &available, const QSize &minimum)
{
    if (!available.isValid())
        return frame;
    // Shrink to the screen, never below what the screens need; then move it onto the screen. A
    // screen narrower than the minimum keeps the left edge visible, where the state badge is.
    const QSize size(std::max(std::min(frame.width(), available.width()), minimum.width()),
                     std::max(std::min(frame.height(), available.height()), minimum.height()));
    const int x = std::max(available.left(), std::min(frame.left(), available.right() + 1 - size.width()));
    const int y = std::max(available.top(), std::min(frame.top(), available.bottom() + 1 - size.height()));
    return QRect(QPoint(x, y), size);
}

void MainWindow::saveSettings() const
{
    QSettings settings;
    settings.setValue(kGeometryKey, saveGeometry());
    if (!currentScreenId().isEmpty())
        settings.setValue(kScreenKey, currentScreenId());
}

QString MainWindow::lastScreen()
{
    return QSettings().value(kScreenKey).toString();
}

void MainWindow::closeEvent(QCloseEvent *event)
{
    // A running trial is asked about armed or not: quitting would cut its recording.
    if (!m_closeApproved && (m_busyQuestion || (m_busy && !m_busy().isEmpty()))) {
        event->ignore();
        askToStopBusy(tr("quit"), [this] { QTimer::singleShot(0, this, &QWidget::close); });
        return;
    }
    if (m_guard && !m_closeApproved && (m_guard->isWaiting() || (m_suit && m_suit->isAssistActive()))) {
        event->ignore();
        if (!m_guard->isWaiting())
            m_guard->runSafely(this, tr("quit"), [this] {
                m_closeApproved = true;
                QTimer::singleShot(0, this, &QWidget::close);
            });
        return;
    }
    saveSettings();
    event->accept();
}

void MainWindow::showAbout()
{
    AboutDialog dialog(this);
    dialog.exec();
}

} // namespace sare::ui
