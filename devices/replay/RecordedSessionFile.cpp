#include "devices/replay/RecordedSessionFile.h"

#include "core/control/ControllerParameters.h"
#include "core/storage/EdfReader.h"

#include <QFile>
#include <QFileInfo>

namespace sare::replay {

RecordedSession readRecordedSession(const QString &path)
{
    QFile file(path);
    if (!file.open(QIODevice::ReadOnly))
        throw ReplayInputError(QStringLiteral("%1: %2").arg(QFileInfo(path).fileName(), file.errorString()));
    const QByteArray head = file.read(4096);
    if (storage::EdfReader::looksLikeEdf(std::string_view(head.constData(), std::size_t(head.size()))))
        return readEdfSession(path);
    if (head.startsWith('('))
        return readFrameLogSession(path);
    throw ReplayInputError(
        QStringLiteral("%1: neither an EDF+ recording nor a candump -L frame log (it begins "
                       "\"%2\")")
            .arg(QFileInfo(path).fileName(), QString::fromLatin1(head.left(16).toPercentEncoding(" ()#.:"))));
}

} // namespace sare::replay
