#include "devices/sim/FaultInjection.h"

#include <cmath>
#include <stdexcept>

namespace sare::sim {

namespace {
constexpr const char *kNames[kFaultKindCount] = {
    "sensor-silence", "sensor-frozen",  "bit-flips", "sensor-out-of-range", "actuator-fault", "over-pressure",
    "status-lost",    "heartbeat-lost", "estop",
};
}

const char *toString(FaultKind kind)
{
    return kNames[static_cast<int>(kind)];
}

bool faultKindFromString(const QString &name, FaultKind &kind)
{
    for (int i = 0; i < kFaultKindCount; ++i) {
        if (name == QLatin1String(kNames[i])) {
            kind = static_cast<FaultKind>(i);
            return true;
        }
    }
    return false;
}

QStringList faultKindNames()
{
    QStringList names;
    for (const char *n : kNames)
        names << QString::fromLatin1(n);
    return names;
}

ScheduledFault parseScheduledFault(const QString &text)
{
    const qsizetype at = text.indexOf(QLatin1Char('@'));
    if (at <= 0 || at == text.size() - 1)
        throw std::invalid_argument(
            QStringLiteral("'%1' is not FAULT@SECONDS (e.g. sensor-silence@12.5)").arg(text).toStdString());
    ScheduledFault fault;
    const QString name = text.left(at);
    if (!faultKindFromString(name, fault.kind))
        throw std::invalid_argument(QStringLiteral("unknown fault '%1' (known: %2)")
                                        .arg(name, faultKindNames().join(QStringLiteral(", ")))
                                        .toStdString());
    bool ok = false;
    fault.atS = text.mid(at + 1).toDouble(&ok);
    if (!ok || !std::isfinite(fault.atS) || fault.atS < 0)
        throw std::invalid_argument(QStringLiteral("'%1': time '%2' is not a non-negative number of seconds")
                                        .arg(text, text.mid(at + 1))
                                        .toStdString());
    return fault;
}

} // namespace sare::sim
