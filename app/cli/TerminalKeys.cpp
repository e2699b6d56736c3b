#include "app/cli/TerminalKeys.h"

#include <unistd.h>

namespace sare::cli {

TerminalKeys::TerminalKeys(QObject *parent) : QObject(parent)
{
    m_terminal = isatty(STDIN_FILENO) == 1;
    if (m_terminal && tcgetattr(STDIN_FILENO, &m_saved) == 0) {
        struct termios raw = m_saved;
        raw.c_lflag &= tcflag_t(~(ICANON | ECHO)); // keys at once, unechoed; Ctrl+C still signals
        raw.c_cc[VMIN] = 1;
        raw.c_cc[VTIME] = 0;
        m_restore = tcsetattr(STDIN_FILENO, TCSANOW, &raw) == 0;
    }
    m_notifier = std::make_unique<QSocketNotifier>(STDIN_FILENO, QSocketNotifier::Read);
    connect(m_notifier.get(), &QSocketNotifier::activated, this, &TerminalKeys::readKeys);
}

TerminalKeys::~TerminalKeys()
{
    if (m_restore)
        tcsetattr(STDIN_FILENO, TCSANOW, &m_saved);
}

void TerminalKeys::readKeys()
{
    char buffer[64];
    const ssize_t n = ::read(STDIN_FILENO, buffer, sizeof buffer);
    if (n <= 0) {
        m_notifier->setEnabled(false); // end of input: the trial goes on without keys
        return;
    }
    for (ssize_t i = 0; i < n; ++i)
        Q_EMIT keyPressed(buffer[i]);
}

} // namespace sare::cli
