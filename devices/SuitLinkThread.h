#pragma once
// Owns the thread a SuitLink runs on. Create it on the owner's thread, connect to link()'s
// signals, start(); the destructor (or stop()) closes the link and joins the thread. One use:
// after stop() the link is gone; make a new SuitLinkThread to connect again.

#include "devices/LinkSettings.h"
#include "devices/SuitLink.h"

#include <QThread>

namespace sare::devices {

class SuitLinkThread {
public:
    explicit SuitLinkThread(LinkSettings settings);
    ~SuitLinkThread();
    SuitLinkThread(const SuitLinkThread &) = delete;
    SuitLinkThread &operator=(const SuitLinkThread &) = delete;

    SuitLink *link() const { return m_link; } // nullptr after stop()
    QThread *thread() { return &m_thread; }   // move a controller here to share the link thread

    void start(); // starts the thread and opens the link on it
    void stop();  // closes the link on its thread, then joins the thread

private:
    QThread m_thread;
    SuitLink *m_link;
};

} // namespace sare::devices
