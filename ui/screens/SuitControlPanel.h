#pragma once
// The operator's strip beside the live plots: link and node health, the
// controller's state and latched fault, and the buttons that change it. The
// E-stop button is always enabled and also bound to Esc, application-wide:
// an accidental stop is safe, a missed one is not.

#include <QWidget>

class QLabel;
class QPushButton;
class QTimer;

namespace sare::ui {

class SuitControlPort;

class SuitControlPanel : public QWidget {
    Q_OBJECT
public:
    explicit SuitControlPanel(SuitControlPort &port, QWidget *parent = nullptr);

    // Reads the port's status and updates labels and button states (the timer calls this).
    void refresh();

private:
    static QString badge(const QString &text, bool good);

    SuitControlPort &m_port;
    QLabel *m_link = nullptr;
    QLabel *m_nodes = nullptr;
    QLabel *m_state = nullptr;
    QLabel *m_fault = nullptr;
    QLabel *m_health = nullptr;
    QPushButton *m_arm = nullptr;
    QPushButton *m_disarm = nullptr;
    QPushButton *m_acknowledge = nullptr;
    QPushButton *m_estop = nullptr;
    QTimer *m_timer = nullptr;
};

} // namespace sare::ui
