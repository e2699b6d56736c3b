#pragma once
// Something that shares the session's bus and timeline: the simulated suit.
// The session knows only this interface, so no simulator type enters the
// hardware path (docs/architecture.md, "Composition").

#include <QObject>
#include <QString>

namespace sare::runtime {

class SuitPeer {
public:
    virtual ~SuitPeer() = default;
    virtual QObject *peerObject() = 0; // the session moves it to the peer thread in real time
    // On the peer's thread: opens its own device on the session's bus.
    virtual bool attachBus(const QString &plugin, const QString &interfaceName, QString *error) = 0;
    virtual void detachBus() = 0;
    virtual void startRealTime() = 0; // on the peer's thread, after attachBus
};

} // namespace sare::runtime
