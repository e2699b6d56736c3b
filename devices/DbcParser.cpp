#include "devices/DbcParser.h"

#include <QRegularExpression>

namespace sare::devices {

namespace {

// BO_ 272 SksPressure: 5 SKS
const QRegularExpression kMessage(QStringLiteral(R"(^BO_\s+(\d+)\s+(\w+)\s*:\s*(\d+)\s+(\w+)\s*$)"));
// SG_ Pressure : 0|16@1+ (0.01,0) [0|600] "kPa" HOST,ACT
const QRegularExpression kSignal(QStringLiteral(
    R"re(^SG_\s+(\w+)\s*:\s*(\d+)\|(\d+)@([01])([+-])\s*\(([^,]+),([^)]+)\)\s*\[([^|]+)\|([^\]]+)\]\s*"([^"]*)"\s*(.*)$)re"));
const QRegularExpression kTxSenders(QStringLiteral(R"(^BO_TX_BU_\s+(\d+)\s*:\s*([\w,\s]+);\s*$)"));
const QRegularExpression
    kCycleTime(QStringLiteral(R"(^BA_\s+"GenMsgCycleTime"\s+BO_\s+(\d+)\s+(\d+)\s*;\s*$)"));
const QRegularExpression kValueTable(QStringLiteral(R"(^VAL_\s+(\d+)\s+(\w+)\s+(.*);\s*$)"));
const QRegularExpression kValuePair(QStringLiteral(R"re((-?\d+)\s+"([^"]*)")re"));

double number(const QString &text, const QString &source, int line, const char *field)
{
    bool ok = false;
    const double v = text.trimmed().toDouble(&ok);
    if (!ok)
        throw DbcParseError(source, line,
                            QStringLiteral("%1 '%2' is not a number").arg(QLatin1String(field), text));
    return v;
}

QStringList splitList(const QString &text)
{
    QStringList out;
    for (const QString &part : text.split(QLatin1Char(','), Qt::SkipEmptyParts))
        if (!part.trimmed().isEmpty())
            out << part.trimmed();
    return out;
}

} // namespace

DbcParseError::DbcParseError(const QString &source, int line, const QString &message)
    : std::runtime_error(QStringLiteral("%1:%2: %3").arg(source).arg(line).arg(message).toStdString())
{
}

const DbcSignal *DbcMessage::signal(const QString &signalName) const
{
    for (const DbcSignal &s : signalList)
        if (s.name == signalName)
            return &s;
    return nullptr;
}

const DbcMessage *DbcFile::message(std::uint32_t id) const
{
    for (const DbcMessage &m : messages)
        if (m.id == id)
            return &m;
    return nullptr;
}

DbcFile parseDbc(const QByteArray &text, const QString &source)
{
    DbcFile dbc;
    DbcMessage *current = nullptr;
    const QStringList lines = QString::fromUtf8(text).split(QLatin1Char('\n'));
    auto findMessage = [&](std::uint32_t id, int lineNo) -> DbcMessage & {
        for (DbcMessage &m : dbc.messages)
            if (m.id == id)
                return m;
        throw DbcParseError(source, lineNo,
                            QStringLiteral("refers to message %1, which no BO_ defines").arg(id));
    };
    bool inSymbolList = false; // the indented keyword list after "NS_ :"
    for (int i = 0; i < lines.size(); ++i) {
        const int lineNo = i + 1;
        const QString line = lines[i].trimmed();
        if (line.isEmpty()) {
            current = nullptr; // a message's SG_ block ends at a blank line
            continue;
        }
        if (inSymbolList && lines[i].front().isSpace())
            continue;
        inSymbolList = false;
        if (line.startsWith(QLatin1String("NS_ ")) || line == QLatin1String("NS_:")) {
            inSymbolList = true;
        } else if (line.startsWith(QLatin1String("VERSION"))) {
            dbc.version = line.mid(7).trimmed().remove(QLatin1Char('"'));
        } else if (line.startsWith(QLatin1String("BU_:")) || line.startsWith(QLatin1String("BU_ :"))) {
            dbc.nodes = line.section(QLatin1Char(':'), 1).split(QLatin1Char(' '), Qt::SkipEmptyParts);
        } else if (line.startsWith(QLatin1String("BO_TX_BU_"))) {
            const auto m = kTxSenders.match(line);
            if (!m.hasMatch())
                throw DbcParseError(source, lineNo, QStringLiteral("malformed BO_TX_BU_ line"));
            findMessage(m.captured(1).toUInt(), lineNo).extraSenders = splitList(m.captured(2));
        } else if (line.startsWith(QLatin1String("BO_ "))) {
            const auto m = kMessage.match(line);
            if (!m.hasMatch())
                throw DbcParseError(source, lineNo, QStringLiteral("malformed BO_ line '%1'").arg(line));
            DbcMessage msg;
            msg.id = m.captured(1).toUInt();
            msg.name = m.captured(2);
            msg.dlc = m.captured(3).toInt();
            msg.sender = m.captured(4);
            if (dbc.message(msg.id))
                throw DbcParseError(source, lineNo,
                                    QStringLiteral("message ID %1 defined twice").arg(msg.id));
            dbc.messages.push_back(msg);
            current = &dbc.messages.back();
        } else if (line.startsWith(QLatin1String("SG_ "))) {
            if (!current)
                throw DbcParseError(source, lineNo, QStringLiteral("SG_ outside a BO_ block"));
            const auto m = kSignal.match(line);
            if (!m.hasMatch())
                throw DbcParseError(source, lineNo, QStringLiteral("malformed SG_ line '%1'").arg(line));
            DbcSignal s;
            s.name = m.captured(1);
            s.startBit = m.captured(2).toInt();
            s.lengthBits = m.captured(3).toInt();
            s.littleEndian = m.captured(4) == QLatin1String("1");
            s.isSigned = m.captured(5) == QLatin1String("-");
            s.factor = number(m.captured(6), source, lineNo, "factor");
            s.offset = number(m.captured(7), source, lineNo, "offset");
            s.minimum = number(m.captured(8), source, lineNo, "minimum");
            s.maximum = number(m.captured(9), source, lineNo, "maximum");
            s.unit = m.captured(10);
            s.receivers = splitList(m.captured(11));
            current->signalList.push_back(s);
        } else if (line.startsWith(QLatin1String("BA_ \"GenMsgCycleTime\""))) {
            const auto m = kCycleTime.match(line);
            if (!m.hasMatch())
                throw DbcParseError(source, lineNo, QStringLiteral("malformed GenMsgCycleTime line"));
            findMessage(m.captured(1).toUInt(), lineNo).cycleTimeMs = m.captured(2).toInt();
        } else if (line.startsWith(QLatin1String("VAL_ "))) {
            const auto m = kValueTable.match(line);
            if (!m.hasMatch())
                throw DbcParseError(source, lineNo, QStringLiteral("malformed VAL_ line"));
            DbcMessage &msg = findMessage(m.captured(1).toUInt(), lineNo);
            DbcSignal *sig = nullptr;
            for (DbcSignal &s : msg.signalList)
                if (s.name == m.captured(2))
                    sig = &s;
            if (!sig)
                throw DbcParseError(
                    source, lineNo,
                    QStringLiteral("VAL_ for unknown signal %1.%2").arg(msg.name, m.captured(2)));
            auto pairs = kValuePair.globalMatch(m.captured(3));
            while (pairs.hasNext()) {
                const auto p = pairs.next();
                sig->valueNames[p.captured(1).toInt()] = p.captured(2);
            }
        }
        // Everything else (NS_, BS_, CM_, BA_DEF_, ...) is accepted as is.
    }
    return dbc;
}

} // namespace sare::devices
