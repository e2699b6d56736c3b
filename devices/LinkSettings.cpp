#include "devices/LinkSettings.h"

#include "devices/InProcessCanBus.h"

#include <QCanBus>
#include <QUrl>
#include <stdexcept>

namespace sare::devices {

namespace {

[[noreturn]] void fail(const QString &message)
{
    throw std::invalid_argument(message.toStdString());
}

int parsePort(const QString &text, const QString &connection)
{
    bool ok = false;
    const int port = text.toInt(&ok);
    if (!ok || port < 1 || port > 65535)
        fail(QStringLiteral("connection '%1': port '%2' is not a number in 1..65535").arg(connection, text));
    return port;
}

} // namespace

LinkSettings LinkSettings::fromConnectionString(const QString &connection)
{
    LinkSettings s;
    s.connectionString = connection.trimmed();
    const QString text = s.connectionString;
    if (text == QLatin1String("sim")) {
        // A private bus: nothing outside this session can join it (docs/architecture.md).
        s.plugin = QLatin1String(InProcessCanBus::kPluginName);
        s.interfaceName = InProcessCanBus::uniqueName();
        s.simulated = true;
        s.frameTimestamps = true;
    } else if (text.startsWith(QLatin1String("sim:"))) {
        // The simulated suit on a virtualcan port that other tools (SavvyCAN) can watch; the
        // session refuses a port another process already serves (SuitSession::connect).
        const int port = parsePort(text.mid(4), text);
        s.plugin = QStringLiteral("virtualcan");
        s.interfaceName = QStringLiteral("tcp://127.0.0.1:%1/can0").arg(port);
        s.simulated = true;
        s.frameTimestamps = false; // virtualcan re-stamps frames on receipt: judged on the host clock
        s.exclusivePort = port;
    } else if (text.startsWith(QLatin1String("inprocess:"))) {
        s.plugin = QLatin1String(InProcessCanBus::kPluginName);
        s.interfaceName = text.mid(10);
        if (s.interfaceName.isEmpty())
            fail(QStringLiteral("connection '%1': no bus name after 'inprocess:'").arg(text));
    } else {
        const qsizetype colon = text.indexOf(QLatin1Char(':'));
        if (colon <= 0)
            fail(QStringLiteral("connection '%1': expected PLUGIN:INTERFACE (e.g. socketcan:can0, "
                                "virtualcan:tcp://127.0.0.1:35468/can0) or sim")
                     .arg(text));
        s.plugin = text.left(colon);
        s.interfaceName = text.mid(colon + 1);
        if (s.interfaceName.isEmpty())
            fail(QStringLiteral("connection '%1': no interface after '%2:'").arg(text, s.plugin));
        if (s.plugin == QLatin1String("virtualcan") && s.interfaceName.contains(QLatin1String("://"))) {
            const QUrl url(s.interfaceName);
            if (!url.isValid() || url.scheme() != QLatin1String("tcp") || !url.fileName().startsWith("can"))
                fail(
                    QStringLiteral("connection '%1': virtualcan URL must look like tcp://127.0.0.1:PORT/can0")
                        .arg(text));
            if (url.port() != -1)
                parsePort(QString::number(url.port()), text);
        }
    }
    QStringList plugins = QCanBus::instance()->plugins();
    plugins << QLatin1String(InProcessCanBus::kPluginName);
    if (!plugins.contains(s.plugin))
        fail(QStringLiteral("connection '%1': no CAN bus plugin '%2' (installed: %3)")
                 .arg(text, s.plugin, plugins.join(QStringLiteral(", "))));
    s.localIdentity.node = s.localNode;
    return s;
}

} // namespace sare::devices
