#include "core/storage/DatabaseLocation.h"

#include <QCoreApplication>
#include <QFileInfo>
#include <QUrl>
#include <QUrlQuery>

namespace sare::storage {

namespace {

QString tr(const char *text)
{
    return QCoreApplication::translate("sare::storage::DatabaseLocation", text);
}

std::optional<int> portOf(const QString &text)
{
    bool ok = false;
    const int port = text.toInt(&ok);
    if (!ok || port < 1 || port > 65535)
        return std::nullopt;
    return port;
}

} // namespace

bool isDatabaseUrl(const QString &text)
{
    const QString t = text.trimmed();
    return t.startsWith(QLatin1String("postgresql://"), Qt::CaseInsensitive) ||
           t.startsWith(QLatin1String("postgres://"), Qt::CaseInsensitive);
}

QString DatabaseLocation::display() const
{
    if (kind == Kind::SqliteFile)
        return path;
    QString text = QStringLiteral("postgresql://");
    if (!user.isEmpty())
        text += user + QLatin1Char('@');
    const bool socketDir = host.startsWith(QLatin1Char('/'));
    if (!socketDir)
        text += host;
    if (port > 0 && !socketDir)
        text += QStringLiteral(":%1").arg(port);
    text += QLatin1Char('/') + database;
    if (socketDir)
        text += QStringLiteral("?host=%1%2")
                    .arg(host, port > 0 ? QStringLiteral("&port=%1").arg(port) : QString());
    return text;
}

std::optional<DatabaseLocation> parseDatabaseLocation(const QString &text, QString *error)
{
    DatabaseLocation loc;
    if (text.trimmed().isEmpty()) {
        *error = tr("no database given");
        return std::nullopt;
    }
    if (!isDatabaseUrl(text)) {
        loc.path = text;
        return loc;
    }
    const QUrl url(text.trimmed(), QUrl::StrictMode);
    const auto fail = [&](const QString &why) {
        // The text is not repeated: it may hold the very password being refused.
        *error = tr("the database URL is not usable: %1").arg(why);
        return std::optional<DatabaseLocation>();
    };
    if (!url.isValid())
        return fail(url.errorString());
    if (!url.password().isEmpty())
        return fail(tr("it holds a password, which would show in the process list and in logs; put "
                       "the password in ~/.pgpass (mode 0600) or the PGPASSWORD environment variable and "
                       "leave it out of the URL"));
    loc.kind = DatabaseLocation::Kind::Postgres;
    loc.user = url.userName();
    loc.host = url.host();
    if (url.port() > 0)
        loc.port = url.port();
    loc.database = url.path().mid(1);
    QStringList options;
    const QUrlQuery query(url);
    for (const auto &[key, value] : query.queryItems(QUrl::FullyDecoded)) {
        if (key == QLatin1String("host")) {
            loc.host = value;
        } else if (key == QLatin1String("port")) {
            const std::optional<int> port = portOf(value);
            if (!port)
                return fail(tr("port '%1' is not a port number").arg(value));
            loc.port = *port;
        } else if (key == QLatin1String("user")) {
            loc.user = value;
        } else if (key == QLatin1String("dbname")) {
            loc.database = value;
        } else if (key == QLatin1String("sslmode") || key == QLatin1String("connect_timeout") ||
                   key == QLatin1String("application_name")) {
            options << QStringLiteral("%1=%2").arg(key, value);
        } else if (key == QLatin1String("password") || key == QLatin1String("passfile")) {
            return fail(tr("it holds a %1 parameter; put the password in ~/.pgpass (mode 0600) or the "
                           "PGPASSWORD environment variable and leave it out of the URL")
                            .arg(key));
        } else {
            return fail(tr("unknown parameter '%1' (known: host, port, user, dbname, sslmode, "
                           "connect_timeout, application_name)")
                            .arg(key));
        }
    }
    if (loc.database.isEmpty() || loc.database.contains(QLatin1Char('/')))
        return fail(tr("it names no database (postgresql://USER@HOST/DBNAME)"));
    // A server that does not answer is reported within seconds, not after libpq's no-limit wait.
    if (!query.hasQueryItem(QStringLiteral("connect_timeout")))
        options << QStringLiteral("connect_timeout=10");
    loc.options = options.join(QLatin1Char(';'));
    return loc;
}

} // namespace sare::storage

namespace sare::storage {

QString databaseDisplayName(const QString &text)
{
    QString error;
    const std::optional<DatabaseLocation> loc = parseDatabaseLocation(text, &error);
    if (!loc)
        return isDatabaseUrl(text) ? QStringLiteral("postgresql://…") : text;
    return loc->isPostgres() ? loc->display() : QFileInfo(text).absoluteFilePath();
}

bool databaseExists(const QString &text)
{
    return isDatabaseUrl(text) || QFileInfo::exists(text);
}

} // namespace sare::storage
