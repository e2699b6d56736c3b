#include "core/study/StudyFileStore.h"

#include <QCoreApplication>
#include <QCryptographicHash>
#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QRandomGenerator>

#include <fcntl.h>
#include <unistd.h>

namespace sare::study {

namespace {

QString tr(const char *text)
{
    return QCoreApplication::translate("sare::study::StudyFileStore", text);
}

bool isSha256(const QString &s)
{
    if (s.size() != 64)
        return false;
    for (const QChar c : s)
        if (!((c >= QLatin1Char('0') && c <= QLatin1Char('9')) ||
              (c >= QLatin1Char('a') && c <= QLatin1Char('f'))))
            return false;
    return true;
}

} // namespace

StudyFileStore::StudyFileStore(QString folder) : m_folder(std::move(folder)) {}

QString StudyFileStore::pathFor(const QString &sha256, const QString &suffix) const
{
    const QString name = suffix.isEmpty() ? sha256 : sha256 + QLatin1Char('.') + suffix.toLower();
    return QDir(m_folder).filePath(sha256.left(2) + QLatin1Char('/') + name);
}

std::optional<StoredRecording> StudyFileStore::store(const QString &source, const QString &sha256,
                                                     QString *error) const
{
    if (!isSha256(sha256)) {
        *error = tr("%1 has no registered SHA-256 (it was still being written)").arg(source);
        return std::nullopt;
    }
    const QString target = pathFor(sha256, QFileInfo(source).suffix());
    QFile in(source);
    if (!in.open(QIODevice::ReadOnly)) {
        *error = tr("cannot read the recording %1: %2").arg(source, in.errorString());
        return std::nullopt;
    }
    const QFileInfo existing(target);
    // Named by its hash: a file of that name and size is that content (a copy is only renamed
    // into place after its hash was checked).
    if (existing.exists() && existing.size() == in.size())
        return StoredRecording{target, false, in.size()};
    if (!QDir().mkpath(QFileInfo(target).absolutePath())) {
        *error =
            tr("cannot create the folder %1 in the study's file store").arg(QFileInfo(target).absolutePath());
        return std::nullopt;
    }
    const QString part = QStringLiteral("%1.part-%2-%3")
                             .arg(target)
                             .arg(QCoreApplication::applicationPid())
                             .arg(QRandomGenerator::global()->generate(), 8, 16, QLatin1Char('0'));
    QFile out(part);
    if (!out.open(QIODevice::WriteOnly | QIODevice::Truncate)) {
        *error = tr("cannot write %1 in the study's file store: %2").arg(part, out.errorString());
        return std::nullopt;
    }
    QCryptographicHash hash(QCryptographicHash::Sha256);
    qint64 bytes = 0;
    const auto fail = [&](const QString &why) {
        out.close();
        QFile::remove(part);
        *error = why;
        return std::optional<StoredRecording>();
    };
    QByteArray buffer;
    for (;;) {
        buffer = in.read(1 << 20);
        if (buffer.isEmpty())
            break;
        hash.addData(buffer);
        if (out.write(buffer) != buffer.size())
            return fail(tr("cannot write %1 in the study's file store: %2").arg(part, out.errorString()));
        bytes += buffer.size();
    }
    if (in.error() != QFileDevice::NoError)
        return fail(tr("cannot read the recording %1: %2").arg(source, in.errorString()));
    const QString got = QString::fromLatin1(hash.result().toHex());
    if (got != sha256)
        return fail(tr("the recording %1 changed since it was registered: its SHA-256 is %2, the database "
                       "registered %3")
                        .arg(source, got, sha256));
    if (!out.flush() || ::fsync(out.handle()) != 0)
        return fail(tr("cannot flush %1 to disk").arg(part));
    out.close();
    QFile::remove(target); // a shorter file left under the name by something else
    if (!QFile::rename(part, target)) {
        QFile::remove(part);
        *error = tr("cannot move %1 into place as %2").arg(part, target);
        return std::nullopt;
    }
    return StoredRecording{target, true, bytes};
}

} // namespace sare::study
