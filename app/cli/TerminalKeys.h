#pragma once
// Single keys from the terminal for `sare trial run --connect`: stdin in non-canonical mode without
// echo while a trial runs (restored when this goes, and by the destructor after a signal), each
// byte handed over as it arrives. When stdin is not a terminal (a pipe, a test) its bytes are
// read the same way, so a script can drive a trial too.

#include <QObject>
#include <QSocketNotifier>
#include <memory>
#include <termios.h>

namespace sare::cli {

class TerminalKeys : public QObject {
    Q_OBJECT
public:
    explicit TerminalKeys(QObject *parent = nullptr);
    ~TerminalKeys() override;
    bool isTerminal() const { return m_terminal; }

Q_SIGNALS:
    void keyPressed(char key);

private:
    void readKeys();

    bool m_terminal = false;
    bool m_restore = false;
    struct termios m_saved {};
    std::unique_ptr<QSocketNotifier> m_notifier;
};

} // namespace sare::cli
