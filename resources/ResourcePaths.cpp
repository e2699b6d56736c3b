#include "resources/ResourcePaths.h"

#include <QFile>

namespace sare::resources {

QByteArray readResource(const QString &path)
{
    QFile file(path);
    if (!file.open(QIODevice::ReadOnly))
        return {};
    return file.readAll();
}

} // namespace sare::resources
