#pragma once
// What `sare record` and `sare trial run --connect` report of a suit session at its end: the link
// and its interface, both nodes, frames per ID, codec rejects, send failures, the controller's
// transitions and latched faults, host stalls. One JSON shape, documented in docs/cli.md.

#include "devices/runtime/SuitSession.h"

#include <QJsonObject>

namespace sare::cli {

// originUs: the session time that counts as 0 s in the report (the recording's start).
QJsonObject sessionReportJson(const runtime::SuitSession &session, control::TimeUs originUs);
QString sessionReportText(const QJsonObject &report); // a few lines for the terminal
// What a thread was granted of real-time scheduling: requested, granted, policy, priority,
// memory_locked, reason.
QJsonObject realTimeJson(const runtime::RealTimeGrant &grant);
// One controller transition: timeKey (e.g. "at_s") = its time from originUs, from, to, reason, fault.
QJsonObject transitionJson(const control::StateTransition &t, control::TimeUs originUs,
                           const QString &timeKey);

} // namespace sare::cli
