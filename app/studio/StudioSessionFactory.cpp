#include "app/studio/StudioSessionFactory.h"

#include "app/studio/StudioSuitSession.h"

namespace sare::studio {

std::unique_ptr<ui::SuitSessionHandle>
StudioSessionFactory::create(const QString &connection, const control::ControllerSettings &settings,
                             devices::LiveSignals &live, QString *error)
{
    if (connection.trimmed().isEmpty()) {
        if (error)
            *error = QObject::tr("no connection given");
        return nullptr;
    }
    if (m_worker)
        return std::make_unique<StudioSuitSession>(connection, settings, live, *m_worker);
    return std::make_unique<StudioSuitSession>(connection, settings, live, m_simulatedFirstLiftS,
                                               m_simulatedLiftPeriodS);
}

} // namespace sare::studio
