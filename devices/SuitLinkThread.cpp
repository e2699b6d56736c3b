#include "devices/SuitLinkThread.h"

namespace sare::devices {

SuitLinkThread::SuitLinkThread(LinkSettings settings) : m_link(new SuitLink(std::move(settings)))
{
    m_thread.setObjectName(QStringLiteral("suit-link"));
    m_link->moveToThread(&m_thread);
    // Deleted on its own thread as the thread finishes (Qt runs deferred deletes then).
    QObject::connect(&m_thread, &QThread::finished, m_link, &QObject::deleteLater);
}

SuitLinkThread::~SuitLinkThread()
{
    if (m_thread.isRunning()) {
        stop();
    } else if (m_link) {
        delete m_link; // never started: nothing runs on it
        m_link = nullptr;
    }
}

void SuitLinkThread::start()
{
    if (!m_link || m_thread.isRunning())
        return;
    m_thread.start(QThread::TimeCriticalPriority);
    QMetaObject::invokeMethod(m_link, &SuitLink::open, Qt::QueuedConnection);
}

void SuitLinkThread::stop()
{
    if (!m_link || !m_thread.isRunning())
        return;
    QMetaObject::invokeMethod(m_link, &SuitLink::close, Qt::BlockingQueuedConnection);
    m_thread.quit();
    m_thread.wait();
    m_link = nullptr; // deleted by the finished -> deleteLater connection
}

} // namespace sare::devices
