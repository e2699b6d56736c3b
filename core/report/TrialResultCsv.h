#pragma once
// results.csv: the numbers of results.json as one long table, one number per
// row, so a spreadsheet or R can filter by level and measure:
//
//   level,subject,scenario,attempt,lift,measure,value,n,sd,ci_low,ci_high,t,df,p,included,note
//
//   level lift:       measure peak | iemg (normalised), included 0|1, note the exclusion;
//                     with the spectral stage also mdf_hz | mnf_hz (Hz), note why absent
//   level scenario:   measure peak | iemg: value the mean over included lifts, n, sd, CI;
//                     fatigue.mdf_hz_per_lift, ..._hz_per_s, ..._quarter_change_pct (and mnf):
//                     value the slope over the included lifts, n, CI, note why absent
//   level subject:    measure efficiency.peak_loaded ... (eq. 9, fraction)
//   level group:      measure efficiency.peak_loaded ...: value the mean, n, sd, CI, paired t-test;
//                     fatigue.mdf_hz_per_lift_loaded.assisted | .unassisted (mean slope, n, sd, CI)
//                     and .difference (mean difference, n, sd, paired t-test), mnf and unloaded alike
//   level exclusion:  note the reason
//   level site:       (pooled study results only) as level group, over one site's subjects
// Numbers carry all the digits of a double (17 significant), empty when absent.

#include "core/report/TrialResult.h"

#include <QByteArray>
#include <QHash>

#include <utility>

namespace sare::report {

QByteArray toCsv(const TrialResult &result);

// A pooled study result (docs/reports.md, "Pooled reports"): `site` as the first column, each
// row's subject by its own code beside it, and after the group a level `site` row per site and
// E measure with that site's own group statistics.
struct CsvSites {
    QHash<QString, std::pair<QString, QString>> subjects; // pooled label -> (site, subject code)
    std::vector<std::pair<QString, std::optional<GroupResult>>> groups; // per site, in order
};
QByteArray toCsv(const TrialResult &result, const CsvSites &sites);

} // namespace sare::report
