#pragma once
// A pooled study result's results.json and results.csv (docs/reports.md, "Pooled reports"):
// the trial result's own writers (TrialResultJson.h, TrialResultCsv.h) on the pooled result, plus
// in JSON "sites" (each site's sessions, subjects and own group) and "sessions" (the sources with
// their site and uid), and in CSV the site as the first column and level `site` rows.

#include "core/report/PooledTrialResult.h"

#include <QByteArray>
#include <QJsonObject>

namespace sare::report {

QJsonObject pooledToJson(const PooledTrialResult &pooled);
QByteArray pooledToCsv(const PooledTrialResult &pooled);

} // namespace sare::report
