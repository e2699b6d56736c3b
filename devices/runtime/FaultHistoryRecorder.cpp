#include "devices/runtime/FaultHistoryRecorder.h"

#include "core/storage/FaultLog.h"
#include "core/storage/StudioDatabase.h"
#include "devices/runtime/SuitSession.h"

#include <QDateTime>

namespace sare::runtime {

namespace {
bool isLatched(control::ControllerState s)
{
    return s == control::ControllerState::Fault || s == control::ControllerState::EStop;
}
} // namespace

FaultHistoryRecorder::FaultHistoryRecorder(storage::StudioDatabase &database, QString operatorName,
                                           QObject *parent)
    : QObject(parent), m_database(database),
      m_log(std::make_unique<storage::FaultLog>(database.connection())), m_operator(std::move(operatorName))
{
}

FaultHistoryRecorder::~FaultHistoryRecorder()
{
    detach();
}

void FaultHistoryRecorder::attach(SuitSession &session, const QString &connection)
{
    detach();
    m_session = &session;
    m_latched = isLatched(session.status().controllerState);
    QString error;
    const auto id = m_log->openSession(connection, m_operator, QDateTime::currentDateTimeUtc(), &error);
    if (!id) {
        fail(tr("the suit session could not be stored"), error);
        return;
    }
    m_sessionId = *id;
    m_error.clear();
    m_connections << connect(&session, &SuitSession::faultRaised, this, &FaultHistoryRecorder::onFault)
                  << connect(&session, &SuitSession::controllerStateChanged, this,
                             &FaultHistoryRecorder::onState)
                  << connect(&session, &QObject::destroyed, this, [this] {
                         m_session = nullptr;
                         detach();
                     });
    // Faults the session raised before it was attached (none, unless attached late).
    for (const SessionFault &f : session.faults())
        onFault(f);
}

void FaultHistoryRecorder::detach()
{
    for (const QMetaObject::Connection &c : std::as_const(m_connections))
        disconnect(c);
    m_connections.clear();
    if (m_sessionId > 0) {
        QString error;
        if (!m_log->closeSession(m_sessionId, QDateTime::currentDateTimeUtc(), &error))
            fail(tr("the end of the suit session could not be stored"), error);
    }
    m_sessionId = 0;
    m_session = nullptr;
}

void FaultHistoryRecorder::onFault(const SessionFault &f)
{
    m_latched = true;
    if (m_sessionId <= 0)
        return;
    storage::FaultEntry e;
    e.whenUtc = QDateTime::currentDateTimeUtc();
    e.sessionTimeS = double(f.atUs) / 1e6;
    e.code = f.code;
    e.description = f.description;
    e.value = f.record.value;
    e.limit = f.record.limit;
    QString error;
    if (!m_log->append(m_sessionId, e, &error))
        fail(tr("fault %1 could not be stored").arg(f.code), error);
    else
        Q_EMIT changed();
}

void FaultHistoryRecorder::onState(control::ControllerState state)
{
    const bool latched = isLatched(state);
    // Out of Fault or EStop only through the operator's acknowledge (the controller's rule).
    if (m_latched && !latched && m_sessionId > 0) {
        QString error;
        if (!m_log->acknowledgeAll(m_sessionId, QDateTime::currentDateTimeUtc(), m_operator, &error))
            fail(tr("the acknowledgement could not be stored"), error);
        else
            Q_EMIT changed();
    }
    m_latched = latched;
}

void FaultHistoryRecorder::fail(const QString &what, const QString &error)
{
    m_error =
        tr("Fault history: %1 (%2). The faults of this session are still shown, not kept.").arg(what, error);
    Q_EMIT changed();
}

} // namespace sare::runtime
