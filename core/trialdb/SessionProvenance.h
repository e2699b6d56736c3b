#pragma once
// A stored session's report provenance (core/report/ReportProvenance.h) from the studio
// database: each trial's subject, worker code, parameter set (id and name), audit trail head,
// operator and start, and every repeated scenario run with its reason.

#include "core/report/ReportProvenance.h"
#include "core/storage/StudioDatabase.h"

namespace sare::trialdb {

report::ReportProvenance sessionProvenance(storage::StudioDatabase &db, qint64 sessionId);

} // namespace sare::trialdb
