#include "ui/screens/ConnectionScreen.h"

#include "devices/SuitProtocol.h"
#include "devices/runtime/SuitSession.h"
#include "ui/AssistGuard.h"
#include "ui/SuitConnection.h"
#include "ui/SuitStateText.h"
#include "ui/screens/ConnectionChoices.h"

#include <QFormLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QLineEdit>
#include <QListWidget>
#include <QPushButton>
#include <QSettings>
#include <QTableWidget>
#include <QTimer>
#include <QToolButton>
#include <QVBoxLayout>
#include <algorithm>

namespace sare::ui {

namespace {
enum NodeColumn { NodeName, NodeState, NodeRate, NodeColumnCount };

double rxRate(const devices::LinkStatistics &st, std::initializer_list<std::uint32_t> ids)
{
    double hz = 0.0;
    for (std::uint32_t id : ids) {
        const auto it = st.perFrameId.find(id);
        if (it != st.perFrameId.end())
            hz += it->second.rxRateHz;
    }
    return hz;
}

QString linkStateWords(devices::SuitLink::State state)
{
    using State = devices::SuitLink::State;
    switch (state) {
    case State::Connected: return QObject::tr("Connected");
    case State::Connecting: return QObject::tr("Connecting…");
    case State::Reconnecting: return QObject::tr("Link lost, reconnecting…");
    case State::Disconnected: return QObject::tr("Disconnected");
    }
    return QObject::tr("Unknown");
}
} // namespace

ConnectionScreen::ConnectionScreen(SuitConnection &connection, AssistGuard *guard, QWidget *parent)
    : QWidget(parent), m_connection(connection), m_guard(guard)
{
    setObjectName(QStringLiteral("connectionScreen"));
    auto *layout = new QHBoxLayout(this);
    layout->addWidget(buildChoiceBox(), 1);
    layout->addWidget(buildStatusBox(), 1);

    connect(&m_connection, &SuitConnection::connectionFailed, this,
            [this](const QString &to, const QString &reason) {
                m_lastFailure = reason;
                m_error->setText(tr("Could not connect to %1:\n%2").arg(to, reason));
                m_error->show();
            });
    connect(&m_connection, &SuitConnection::sessionOpened, this, [this](runtime::SuitSession *s) {
        m_lastFailure.clear();
        m_error->hide();
        QSettings().setValue(lastConnectionKey(), m_connection.connectionString());
        m_edit->setText(m_connection.connectionString());
        connect(s, &runtime::SuitSession::linkStateChanged, this, &ConnectionScreen::refresh);
        refresh();
    });
    connect(&m_connection, &SuitConnection::sessionClosed, this, &ConnectionScreen::refresh);

    m_timer = new QTimer(this);
    m_timer->setInterval(250); // the link publishes its statistics every 500 ms
    connect(m_timer, &QTimer::timeout, this, &ConnectionScreen::refresh);
    const QString last = QSettings().value(lastConnectionKey()).toString();
    setConnectionText(last.isEmpty() ? QStringLiteral("sim") : last);
    if (!last.isEmpty())
        m_choiceDetail->setText(tr("Last connection: %1. Press Connect to use it again.").arg(last));
    refresh();
}

QWidget *ConnectionScreen::buildChoiceBox()
{
    auto *box = new QGroupBox(tr("Connect to"), this);
    auto *layout = new QVBoxLayout(box);
    m_choices = new QListWidget(box);
    m_choices->setObjectName(QStringLiteral("connectionChoices"));
    m_choices->setWordWrap(true);
    layout->addWidget(m_choices);
    m_choiceDetail = new QLabel(tr("Choose what to connect to, or type a connection below."), box);
    m_choiceDetail->setObjectName(QStringLiteral("choiceDetail"));
    m_choiceDetail->setWordWrap(true);
    layout->addWidget(m_choiceDetail);

    auto *form = new QFormLayout;
    m_edit = new QLineEdit(box);
    m_edit->setObjectName(QStringLiteral("connectionEdit"));
    m_edit->setPlaceholderText(tr("sim, socketcan:can0, virtualcan:tcp://HOST:PORT/can0"));
    form->addRow(tr("Connection:"), m_edit);
    auto *bitrate =
        new QLabel(tr("1 Mbit/s, fixed by the suit's protocol (a SocketCAN interface's bitrate is set "
                      "with <code>ip link set can0 type can bitrate 1000000</code>)"),
                   box);
    bitrate->setWordWrap(true);
    form->addRow(tr("Bitrate:"), bitrate);
    layout->addLayout(form);

    auto *buttons = new QHBoxLayout;
    m_connect = new QPushButton(tr("&Connect"), box);
    m_connect->setObjectName(QStringLiteral("connectButton"));
    m_connect->setDefault(true);
    m_disconnect = new QPushButton(tr("D&isconnect"), box);
    m_disconnect->setObjectName(QStringLiteral("disconnectButton"));
    m_reconnect = new QPushButton(tr("&Reconnect"), box);
    m_reconnect->setObjectName(QStringLiteral("reconnectButton"));
    buttons->addWidget(m_connect);
    buttons->addWidget(m_disconnect);
    buttons->addWidget(m_reconnect);
    buttons->addStretch(1);
    layout->addLayout(buttons);

    m_error = new QLabel(box);
    m_error->setObjectName(QStringLiteral("connectionError"));
    m_error->setWordWrap(true);
    m_error->setTextInteractionFlags(Qt::TextSelectableByMouse);
    m_error->setStyleSheet(
        QStringLiteral("QLabel { border: 2px solid #c62828; border-radius: 6px; padding: 6px; }"));
    m_error->hide();
    layout->addWidget(m_error);
    layout->addStretch(1);

    fillChoices();
    connect(m_choices, &QListWidget::currentItemChanged, this, [this](QListWidgetItem *item) {
        if (!item)
            return;
        m_edit->setText(item->data(Qt::UserRole).toString());
        m_choiceDetail->setText(item->data(Qt::UserRole + 1).toString());
    });
    connect(m_choices, &QListWidget::itemActivated, this, [this] { connectSuit(); });
    connect(m_edit, &QLineEdit::returnPressed, this, &ConnectionScreen::connectSuit);
    connect(m_connect, &QPushButton::clicked, this, &ConnectionScreen::connectSuit);
    connect(m_disconnect, &QPushButton::clicked, this, &ConnectionScreen::disconnectSuit);
    connect(m_reconnect, &QPushButton::clicked, this, &ConnectionScreen::reconnectSuit);
    return box;
}

QWidget *ConnectionScreen::buildStatusBox()
{
    auto *box = new QGroupBox(tr("Suit"), this);
    auto *layout = new QVBoxLayout(box);
    m_link = new QLabel(box);
    m_link->setObjectName(QStringLiteral("linkState"));
    m_link->setWordWrap(true);
    QFont big = m_link->font();
    big.setPointSizeF(big.pointSizeF() * 1.3);
    big.setBold(true);
    m_link->setFont(big);
    layout->addWidget(m_link);

    m_nodes = new QTableWidget(2, NodeColumnCount, box);
    m_nodes->setObjectName(QStringLiteral("nodeTable"));
    m_nodes->setHorizontalHeaderLabels({tr("Node"), tr("State"), tr("Frames/s")});
    m_nodes->verticalHeader()->hide();
    m_nodes->setEditTriggers(QAbstractItemView::NoEditTriggers);
    m_nodes->setSelectionMode(QAbstractItemView::NoSelection);
    m_nodes->horizontalHeader()->setSectionResizeMode(QHeaderView::Stretch);
    m_nodes->setItem(0, NodeName, new QTableWidgetItem(tr("SKS sensor")));
    m_nodes->setItem(1, NodeName, new QTableWidgetItem(tr("Actuator")));
    for (int r = 0; r < 2; ++r)
        for (int c = NodeState; c < NodeColumnCount; ++c)
            m_nodes->setItem(r, c, new QTableWidgetItem);
    m_nodes->setVerticalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
    m_nodes->setFixedHeight(m_nodes->horizontalHeader()->sizeHint().height() +
                            2 * m_nodes->verticalHeader()->defaultSectionSize() + 4);
    layout->addWidget(m_nodes);

    m_bus = new QLabel(box);
    m_bus->setObjectName(QStringLiteral("busFigures"));
    m_bus->setWordWrap(true);
    layout->addWidget(m_bus);

    // Developer figures, closed by default: the operator's view is the table and the bus line.
    m_diagnostics = new QToolButton(box);
    m_diagnostics->setObjectName(QStringLiteral("diagnostics"));
    m_diagnostics->setText(tr("Diagnostics"));
    m_diagnostics->setCheckable(true);
    m_diagnostics->setToolButtonStyle(Qt::ToolButtonTextBesideIcon);
    m_diagnostics->setArrowType(Qt::RightArrow);
    m_diagnostics->setAutoRaise(true);
    m_diagnosticsText = new QLabel(box);
    m_diagnosticsText->setObjectName(QStringLiteral("diagnosticsText"));
    m_diagnosticsText->setWordWrap(true);
    m_diagnosticsText->setTextInteractionFlags(Qt::TextSelectableByMouse);
    m_diagnosticsText->hide();
    connect(m_diagnostics, &QToolButton::toggled, this, [this](bool open) {
        m_diagnostics->setArrowType(open ? Qt::DownArrow : Qt::RightArrow);
        m_diagnosticsText->setVisible(open);
    });
    layout->addWidget(m_diagnostics, 0, Qt::AlignLeft);
    layout->addWidget(m_diagnosticsText);
    layout->addStretch(1);
    return box;
}

void ConnectionScreen::fillChoices()
{
    for (const ConnectionChoice &c : availableConnections()) {
        auto *item = new QListWidgetItem(c.title, m_choices);
        item->setData(Qt::UserRole, c.connection);
        item->setData(Qt::UserRole + 1, c.detail);
        item->setToolTip(c.detail);
        item->setSizeHint(QSize(0, m_choices->fontMetrics().height() * 2));
    }
    // As tall as its entries (up to ten), so a large window does not show a large empty list.
    const int rows = std::min(std::max(m_choices->count(), 3), 10);
    m_choices->setMaximumHeight(rows * m_choices->fontMetrics().height() * 2 + 2 * m_choices->frameWidth() +
                                4);
}

QString ConnectionScreen::connectionText() const
{
    return m_edit->text().trimmed();
}

void ConnectionScreen::setConnectionText(const QString &connection)
{
    m_edit->setText(connection);
}

void ConnectionScreen::focusConnection()
{
    m_edit->setFocus(Qt::ShortcutFocusReason);
    m_edit->selectAll();
}

QString ConnectionScreen::lastFailure() const
{
    return m_lastFailure;
}

void ConnectionScreen::connectSuit()
{
    const QString target = connectionText();
    auto open = [this, target] { m_connection.connectTo(target); };
    if (m_guard && m_connection.session())
        m_guard->runSafely(this, tr("connect to %1").arg(target), open);
    else
        open();
}

void ConnectionScreen::disconnectSuit()
{
    auto close = [this] { m_connection.disconnectSuit(); };
    if (m_guard)
        m_guard->runSafely(this, tr("disconnect"), close);
    else
        close();
}

void ConnectionScreen::reconnectSuit()
{
    const QString target = m_connection.session() ? m_connection.connectionString() : connectionText();
    auto open = [this, target] { m_connection.connectTo(target); };
    if (m_guard)
        m_guard->runSafely(this, tr("reconnect"), open);
    else
        open();
}

void ConnectionScreen::showEvent(QShowEvent *event)
{
    QWidget::showEvent(event);
    m_timer->start();
    refresh();
}

void ConnectionScreen::hideEvent(QHideEvent *event)
{
    m_timer->stop(); // nothing to draw while another screen is up
    QWidget::hideEvent(event);
}

void ConnectionScreen::refresh()
{
    runtime::SuitSession *s = m_connection.session();
    m_disconnect->setEnabled(s != nullptr);
    m_reconnect->setEnabled(s != nullptr || !connectionText().isEmpty());
    if (!s) {
        m_link->setText(tr("Not connected"));
        for (int r = 0; r < 2; ++r) {
            m_nodes->item(r, NodeState)->setText(tr("—"));
            m_nodes->item(r, NodeState)->setBackground(QBrush());
            m_nodes->item(r, NodeRate)->setText(QString());
        }
        m_bus->clear();
        m_diagnosticsText->setText(tr("No session."));
        return;
    }
    const runtime::SessionStatus st = s->status();
    const QString name = m_connection.connectionString() == QLatin1String("sim")
                             ? tr("the simulated suit")
                             : m_connection.connectionString();
    const devices::LinkStatistics &ls = st.statistics;
    const bool online[2] = {ls.online(devices::NodeId::Sks), ls.online(devices::NodeId::Actuator)};
    if (st.linkState == devices::SuitLink::State::Connected && !(online[0] && online[1]))
        m_link->setText(tr("Bus open, the suit is not answering — %1").arg(name));
    else
        m_link->setText(tr("%1 — %2").arg(linkStateWords(st.linkState), name));
    const double rate[2] = {
        rxRate(ls, {devices::frame_id::SksPressure, devices::frame_id::nodeIdentity(devices::NodeId::Sks)}),
        rxRate(ls, {devices::frame_id::ActuatorStatus,
                    devices::frame_id::nodeIdentity(devices::NodeId::Actuator)})};
    for (int r = 0; r < 2; ++r) {
        QTableWidgetItem *state = m_nodes->item(r, NodeState);
        state->setText(online[r] ? tr("Online") : tr("OFFLINE"));
        state->setBackground(online[r] ? QColor(0x2e, 0x7d, 0x32) : QColor(0xc6, 0x28, 0x28));
        state->setForeground(Qt::white);
        m_nodes->item(r, NodeRate)->setText(QString::number(rate[r], 'f', 0));
    }
    m_bus->setText(tr("Bus load %1 % · %2 frames accepted · %3 rejected · %4 lost · %5 bus errors · "
                      "%6 sends failed · %7 reconnects")
                       .arg(100.0 * ls.busLoad, 0, 'f', 1)
                       .arg(ls.codec.accepted)
                       .arg(ls.codec.rejectedTotal())
                       .arg(ls.codec.lostFrames)
                       .arg(ls.busErrors)
                       .arg(ls.txFailed)
                       .arg(ls.reconnects));

    const runtime::LatencyHistogram latency = s->latency();
    QString diag = tr("Link: %1").arg(st.linkText.toHtmlEscaped());
    if (latency.count() > 0)
        diag +=
            tr("<br>Control reaction p99: %1 ms").arg(double(latency.percentileUs(0.99)) / 1000.0, 0, 'f', 3);
    diag += tr("<br>Host stalls: %1 · live samples dropped: %2 · recorder dropped: %3 · events dropped: %4")
                .arg(st.hostStalls)
                .arg(st.liveDropped)
                .arg(st.recordDropped)
                .arg(st.eventsDropped);
    diag += tr("<br>Link thread: %1").arg(runtime::RealTimeScheduling::describe(st.realTime).toHtmlEscaped());
    m_diagnosticsText->setText(diag);
}

} // namespace sare::ui
