#include "devices/runtime/VirtualCanPortClaim.h"

#include <QCoreApplication>
#include <QHostAddress>
#include <QTcpServer>

namespace sare::runtime {

bool VirtualCanPortClaim::claim(int port, QString *error)
{
    const auto refuse = [&](const QString &who) {
        if (error)
            *error = QCoreApplication::translate("SuitSession",
                                                 "port %1 on 127.0.0.1 is already served by another program "
                                                 "(%2): a simulated suit never joins another program's bus; "
                                                 "choose another port or use 'sim' for a private bus")
                         .arg(port)
                         .arg(who);
        return false;
    };
    auto name = std::make_unique<QLocalServer>();
    name->setSocketOptions(QLocalServer::AbstractNamespaceOption);
    if (!name->listen(QStringLiteral("sare-virtualcan-%1").arg(port)))
        return refuse(QStringLiteral("another SARE session holds it"));
    QTcpServer probe;
    if (!probe.listen(QHostAddress::LocalHost, quint16(port)))
        return refuse(probe.errorString());
    m_claim = std::move(name);
    return true;
}

} // namespace sare::runtime
