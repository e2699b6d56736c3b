#pragma once
// Paths of the data files compiled in from resources/.
#include <QString>

namespace sare::resources {

inline QString canDbcPath() { return QStringLiteral(":/can/sare.dbc"); }
inline QString controllerParametersPath() { return QStringLiteral(":/params/controller.json"); }
inline QString protocolsDir() { return QStringLiteral(":/protocols"); }

// Whole text of a compiled-in resource; empty if it does not exist.
QByteArray readResource(const QString &path);

} // namespace sare::resources
