// sare can dbc: the suit's CAN frame table and its bus load (DESIGN §5). The table and the
// load come from devices/SuitProtocol; this file only formats them.

#include "app/cli/CommandLine.h"
#include "app/cli/Commands.h"
#include "app/cli/Output.h"

#include "devices/SuitProtocol.h"

#include <QJsonArray>
#include <QJsonObject>

namespace sare::cli {

namespace {

using devices::BusLoad;
using devices::CanFrameSpec;
using devices::CanSignalSpec;

const char *const kCanUsage = R"(usage: sare can dbc [--json]
       sare can decode LOG [--dbc FILE] [--json]

Subcommands:
  dbc     print the suit's CAN frame table (the source of resources/can/sare.dbc):
          ID, name, sender, DLC, cycle time, worst-case frame bits, every signal with
          start bit, length, factor, offset, range and unit, and the bus load at the
          default rates (worst-case bit stuffing, 1 Mbit/s)

  decode  print each frame of LOG, a can-utils candump -L log ("(seconds.micro) can0
          110#..."; `sare simulate --frame-log` writes one, so does `candump -L can0`),
          decoded with the DBC: time from the first frame, ID, message, every signal
          with unit and value name; out-of-range values and wrong lengths are marked
  --dbc FILE  decode with another DBC (default: the suit's own)

  --json  print one JSON object)";

QString hexId(std::uint32_t id)
{
    return QStringLiteral("0x") + QString::number(id, 16).toUpper().rightJustified(3, QLatin1Char('0'));
}

const char *roleName(devices::SignalRole role)
{
    switch (role) {
    case devices::SignalRole::Value: return "value";
    case devices::SignalRole::Counter: return "counter";
    case devices::SignalRole::Crc: return "crc";
    }
    return "value";
}

QJsonObject loadJson(const BusLoad &load)
{
    QJsonArray lines;
    for (const devices::BusLoadLine &l : load.lines)
        lines.append(QJsonObject{{"id", hexId(l.frame->id)},
                                 {"name", QLatin1String(l.frame->name)},
                                 {"rate_hz", l.ratePerSecond},
                                 {"bits_per_frame", devices::worstCaseFrameBits(l.frame->dlc)},
                                 {"bits_per_second", l.bitsPerSecond}});
    return QJsonObject{{"bits_per_second", load.bitsPerSecond},
                       {"fraction", load.fraction},
                       {"percent", 100.0 * load.fraction},
                       {"frames", lines}};
}

QJsonObject frameJson(const CanFrameSpec &f)
{
    QJsonArray signalArray;
    for (const CanSignalSpec &s : f.signalSpecs) {
        QJsonObject sig{{"name", QLatin1String(s.name)},
                        {"start_bit", s.startBit},
                        {"length", s.lengthBits},
                        {"signed", s.isSigned},
                        {"factor", s.factor},
                        {"offset", s.offset},
                        {"min", s.minimum},
                        {"max", s.maximum},
                        {"unit", QLatin1String(s.unit)},
                        {"role", QLatin1String(roleName(s.role))},
                        {"comment", QLatin1String(s.comment)}};
        if (!s.valueNames.empty()) {
            QJsonObject names;
            for (const devices::ValueName &v : s.valueNames)
                names.insert(QString::number(v.value), QLatin1String(v.name));
            sig.insert("values", names);
        }
        signalArray.append(sig);
    }
    return QJsonObject{{"id", hexId(f.id)},
                       {"id_decimal", int(f.id)},
                       {"name", QLatin1String(f.name)},
                       {"sender", QLatin1String(devices::senderName(f.sender))},
                       {"receivers", QLatin1String(f.receivers)},
                       {"dlc", f.dlc},
                       {"cycle_ms", f.cycleMs},
                       {"in_default_load", f.countsInDefaultLoad},
                       {"bits_worst_case", devices::worstCaseFrameBits(f.dlc)},
                       {"comment", QLatin1String(f.comment)},
                       {"signals", signalArray}};
}

QString loadText(const BusLoad &load)
{
    return QStringLiteral("%1 bit/s = %2 % of %3 Mbit/s")
        .arg(load.bitsPerSecond, 0, 'f', 0)
        .arg(100.0 * load.fraction, 0, 'f', 1)
        .arg(devices::kBitrateBitsPerSecond / 1e6);
}

int printDbc(bool json)
{
    const BusLoad load = devices::defaultBusLoad(false);
    const BusLoad withStop = devices::defaultBusLoad(true);
    if (json) {
        QJsonArray frames;
        for (const CanFrameSpec &f : devices::suitFrames())
            frames.append(frameJson(f));
        printJson(QJsonObject{
            {"bitrate_bps", devices::kBitrateBitsPerSecond},
            {"id_bits", 11},
            {"byte_order", "little_endian"},
            {"crc", QJsonObject{{"name", "CRC-8 SAE J1850"},
                                {"polynomial", "0x1D"},
                                {"init", "0xFF"},
                                {"final_xor", "0xFF"},
                                {"check_123456789", "0x4B"},
                                {"covers", "ID low byte, ID high byte, data bytes before the CRC byte"}}},
            {"frames", frames},
            {"bus_load", loadJson(load)},
            {"bus_load_with_estop", loadJson(withStop)},
            {"bus_load_limit_fraction", 0.5}});
        return ExitOk;
    }
    QString out =
        QStringLiteral("SARE suit CAN protocol: classic CAN %1 Mbit/s, 11-bit IDs, little-endian "
                       "(Intel) signals\nCRC-8 SAE J1850 (poly 0x1D, init 0xFF, xor 0xFF) over ID low "
                       "byte, ID high byte, data bytes before the CRC byte; 4-bit rolling counter\n\n")
            .arg(devices::kBitrateBitsPerSecond / 1e6);
    out += QStringLiteral("%1  %2  %3  %4  %5  %6\n")
               .arg("ID", -5)
               .arg("Name", -17)
               .arg("Sender", -6)
               .arg("DLC", 3)
               .arg("Cycle", 8)
               .arg("Bits", 4);
    for (const CanFrameSpec &f : devices::suitFrames()) {
        const QString cycle =
            f.cycleMs > 0 ? QStringLiteral("%1 ms").arg(f.cycleMs) : QStringLiteral("event");
        out += QStringLiteral("%1  %2  %3  %4  %5  %6%7\n")
                   .arg(hexId(f.id), -5)
                   .arg(QLatin1String(f.name), -17)
                   .arg(QLatin1String(devices::senderName(f.sender)), -6)
                   .arg(f.dlc, 3)
                   .arg(cycle, 8)
                   .arg(devices::worstCaseFrameBits(f.dlc), 4)
                   .arg(f.countsInDefaultLoad ? QString() : QStringLiteral("  (event)"));
        for (const CanSignalSpec &s : f.signalSpecs) {
            QString line = QStringLiteral("       %1 %2|%3 %4 x%5")
                               .arg(QLatin1String(s.name), -17)
                               .arg(s.startBit, 2)
                               .arg(s.lengthBits, -2)
                               .arg(s.isSigned ? QStringLiteral("signed  ") : QStringLiteral("unsigned"))
                               .arg(s.factor);
            if (s.offset != 0)
                line += QStringLiteral(" %1%2").arg(s.offset > 0 ? "+" : "").arg(s.offset);
            line += QStringLiteral(" [%1, %2]").arg(s.minimum).arg(s.maximum);
            if (*s.unit)
                line += QLatin1Char(' ') + QLatin1String(s.unit);
            for (const devices::ValueName &v : s.valueNames)
                line += QStringLiteral(" %1=%2").arg(v.value).arg(QLatin1String(v.name));
            out += line + QLatin1Char('\n');
        }
    }
    out += QStringLiteral("\nBus load at default rates (worst-case stuffing):\n");
    for (const devices::BusLoadLine &l : load.lines)
        out += QStringLiteral("  %1 %2 Hz x %3 bit = %4 bit/s\n")
                   .arg(QLatin1String(l.frame->name), -17)
                   .arg(l.ratePerSecond, 5, 'f', 0)
                   .arg(devices::worstCaseFrameBits(l.frame->dlc), 3)
                   .arg(l.bitsPerSecond, 6, 'f', 0);
    out += QStringLiteral("  total %1 (limit 50 %)\n").arg(loadText(load));
    out += QStringLiteral("  with an E-stop repeating: %1\n").arg(loadText(withStop));
    printText(out);
    return ExitOk;
}

} // namespace

int runCan(const QStringList &args)
{
    const QString usage = QString::fromUtf8(kCanUsage);
    const QString sub = args.value(0);
    if (sub == QLatin1String("--help") || sub == QLatin1String("-h")) {
        printText(usage);
        return ExitOk;
    }
    if (sub == QLatin1String("decode")) {
        if (args.mid(1).contains(QStringLiteral("--help"))) {
            printText(usage);
            return ExitOk;
        }
        return runCanDecode(args.mid(1), usage);
    }
    if (sub != QLatin1String("dbc"))
        return usageFailure(sub.isEmpty() ? QStringLiteral("can needs a subcommand")
                                          : QStringLiteral("unknown can subcommand '%1'").arg(sub),
                            usage);
    try {
        const QStringList rest = args.mid(1);
        if (rest.contains(QStringLiteral("--help"))) {
            printText(usage);
            return ExitOk;
        }
        const CommandLine cl(rest, {}, {"json"});
        if (!cl.positional().isEmpty())
            throw UsageError(QStringLiteral("unexpected argument '%1'").arg(cl.positional().first()));
        return printDbc(cl.flag("json"));
    } catch (const UsageError &e) {
        return usageFailure(e.message(), usage);
    }
}

} // namespace sare::cli
