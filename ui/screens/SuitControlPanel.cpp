#include "ui/screens/SuitControlPanel.h"

#include "ui/SuitControlPort.h"

#include <QAction>
#include <QGroupBox>
#include <QLabel>
#include <QPushButton>
#include <QTimer>
#include <QVBoxLayout>

namespace sare::ui {

SuitControlPanel::SuitControlPanel(SuitControlPort &port, QWidget *parent) : QWidget(parent), m_port(port)
{
    setObjectName(QStringLiteral("suitControlPanel"));
    setMinimumWidth(260);
    setMaximumWidth(320);
    auto *layout = new QVBoxLayout(this);

    auto *linkBox = new QGroupBox(tr("Suit"), this);
    auto *linkLayout = new QVBoxLayout(linkBox);
    m_link = new QLabel(linkBox);
    m_link->setWordWrap(true);
    m_nodes = new QLabel(linkBox);
    m_nodes->setObjectName(QStringLiteral("nodeStatus"));
    m_health = new QLabel(linkBox);
    m_health->setWordWrap(true);
    linkLayout->addWidget(m_link);
    linkLayout->addWidget(m_nodes);
    linkLayout->addWidget(m_health);
    layout->addWidget(linkBox);

    auto *controlBox = new QGroupBox(tr("Assist controller"), this);
    auto *controlLayout = new QVBoxLayout(controlBox);
    m_state = new QLabel(controlBox);
    m_state->setObjectName(QStringLiteral("controllerState"));
    m_state->setAlignment(Qt::AlignCenter);
    m_state->setMinimumHeight(44);
    m_fault = new QLabel(controlBox);
    m_fault->setObjectName(QStringLiteral("faultText"));
    m_fault->setWordWrap(true);
    controlLayout->addWidget(m_state);
    controlLayout->addWidget(m_fault);

    m_arm = new QPushButton(tr("&Arm"), controlBox);
    m_arm->setObjectName(QStringLiteral("armButton"));
    m_arm->setToolTip(tr("Arm the controller: it assists from the next flexion (Alt+A)"));
    m_disarm = new QPushButton(tr("&Disarm"), controlBox);
    m_disarm->setObjectName(QStringLiteral("disarmButton"));
    m_disarm->setToolTip(tr("Stop assisting and return the actuator home slowly (Alt+D)"));
    m_acknowledge = new QPushButton(tr("Ac&knowledge fault"), controlBox);
    m_acknowledge->setObjectName(QStringLiteral("acknowledgeButton"));
    m_acknowledge->setToolTip(tr("Clear a latched fault once its cause is gone (Alt+K)"));
    for (QPushButton *b : {m_arm, m_disarm, m_acknowledge})
        controlLayout->addWidget(b);
    layout->addWidget(controlBox);

    m_estop = new QPushButton(tr("EMERGENCY STOP\n(Esc)"), this);
    m_estop->setObjectName(QStringLiteral("estopButton"));
    m_estop->setMinimumHeight(84);
    m_estop->setStyleSheet(QStringLiteral("QPushButton { background: #c62828; color: white; font-size: 15pt;"
                                          " font-weight: bold; border-radius: 8px; }"
                                          "QPushButton:pressed { background: #8e0000; }"));
    layout->addWidget(m_estop);
    layout->addStretch(1);

    auto *estopAction = new QAction(tr("Emergency stop"), this);
    estopAction->setShortcut(Qt::Key_Escape);
    estopAction->setShortcutContext(Qt::ApplicationShortcut);
    addAction(estopAction);

    connect(m_arm, &QPushButton::clicked, this, [this] { m_port.requestArm(); });
    connect(m_disarm, &QPushButton::clicked, this, [this] { m_port.requestDisarm(); });
    connect(m_acknowledge, &QPushButton::clicked, this, [this] { m_port.requestAcknowledge(); });
    connect(m_estop, &QPushButton::clicked, this, [this] { m_port.requestEmergencyStop(); });
    connect(estopAction, &QAction::triggered, this, [this] { m_port.requestEmergencyStop(); });

    m_timer = new QTimer(this);
    m_timer->setInterval(100);
    connect(m_timer, &QTimer::timeout, this, &SuitControlPanel::refresh);
    m_timer->start();
    refresh();
}

QString SuitControlPanel::badge(const QString &text, bool good)
{
    return QStringLiteral("<span style='color:%1'>&#9679;</span> %2")
        .arg(good ? QStringLiteral("#1b7f3b") : QStringLiteral("#a33"), text);
}

void SuitControlPanel::refresh()
{
    const SuitStatusSnapshot s = m_port.status();
    m_link->setText(badge(s.linkText.isEmpty() ? tr("not connected") : s.linkText, s.linkUp));
    m_nodes->setText(badge(tr("SKS sensor"), s.sksOnline) + QStringLiteral("<br>") +
                     badge(tr("Actuator"), s.actuatorOnline));
    QString health =
        tr("Bus load %1 %, %2 frames rejected").arg(s.busLoadPercent, 0, 'f', 1).arg(s.framesRejected);
    if (s.reactionP99Ms >= 0)
        health += tr("<br>Reaction p99 %1 ms").arg(s.reactionP99Ms, 0, 'f', 3);
    m_health->setText(health);

    const bool fault = !s.faultText.isEmpty();
    const bool estop = s.controllerState == QLatin1String("E-stop");
    QString colour = QStringLiteral("#546e7a");
    if (fault || estop)
        colour = QStringLiteral("#c62828");
    else if (s.controllerState == QLatin1String("Following") ||
             s.controllerState == QLatin1String("Assisting"))
        colour = QStringLiteral("#2e7d32");
    else if (s.controllerState == QLatin1String("Armed"))
        colour = QStringLiteral("#1565c0");
    m_state->setText(s.controllerState.isEmpty() ? tr("—") : s.controllerState);
    m_state->setStyleSheet(QStringLiteral("background:%1; color:white; font-size:16pt; font-weight:bold;"
                                          " border-radius:6px;")
                               .arg(colour));
    QString faultLine = fault ? tr("<b>Fault:</b> %1").arg(s.faultText.toHtmlEscaped()) : QString();
    if (!s.lastRefusal.isEmpty())
        faultLine += (faultLine.isEmpty() ? QString() : QStringLiteral("<br>")) +
                     tr("Refused: %1").arg(s.lastRefusal.toHtmlEscaped());
    m_fault->setText(faultLine);

    const bool controllable = s.linkUp && s.sksOnline && s.actuatorOnline;
    m_arm->setEnabled(controllable && s.controllerState == QLatin1String("Disarmed"));
    m_disarm->setEnabled(s.controllerState == QLatin1String("Armed") ||
                         s.controllerState == QLatin1String("Following") ||
                         s.controllerState == QLatin1String("Assisting"));
    m_acknowledge->setEnabled(fault || estop);
}

} // namespace sare::ui
