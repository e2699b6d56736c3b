#include "ui/SuitConnection.h"

#include "devices/runtime/SuitSession.h"

namespace sare::ui {

SuitConnection::SuitConnection(SuitSessionFactory &factory, devices::LiveSignals &live, QObject *parent)
    : QObject(parent), m_factory(factory), m_live(live)
{
    qRegisterMetaType<sare::runtime::SuitSession *>(); // queued connections and QSignalSpy
}

SuitConnection::~SuitConnection()
{
    disconnectSuit();
}

bool SuitConnection::connectTo(const QString &connection, QString *error)
{
    disconnectSuit();
    QString reason;
    std::unique_ptr<SuitSessionHandle> handle = m_factory.create(connection, m_settings, m_live, &reason);
    if (handle && !handle->session().connectSuit(&reason))
        handle.reset();
    if (!handle) {
        if (reason.isEmpty())
            reason = tr("the connection could not be opened");
        if (error)
            *error = reason;
        Q_EMIT connectionFailed(connection, reason);
        return false;
    }
    m_handle = std::move(handle);
    m_connection = connection;
    runtime::SuitSession *s = &m_handle->session();
    connect(s, &runtime::SuitSession::settingsApplied, this,
            [this](std::uint32_t, const control::ControllerSettings &applied) { m_settings = applied; });
    Q_EMIT sessionOpened(s);
    return true;
}

void SuitConnection::disconnectSuit()
{
    if (!m_handle)
        return;
    runtime::SuitSession *s = &m_handle->session();
    Q_EMIT sessionClosing(s);
    s->disconnectSuit();
    m_handle.reset();
    m_connection.clear();
    Q_EMIT sessionClosed();
}

runtime::SuitSession *SuitConnection::session() const
{
    return m_handle ? &m_handle->session() : nullptr;
}

bool SuitConnection::isAssistActive() const
{
    return m_handle && control::isAssistActive(m_handle->session().status().controllerState);
}

void SuitConnection::emergencyStop()
{
    if (m_handle)
        m_handle->session().emergencyStop();
}

} // namespace sare::ui
