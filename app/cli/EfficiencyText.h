#pragma once
// What `sare report` prints of a result on the terminal (docs/reports.md): the group E beside the
// paper's, per E measure the subjects a paired t test needs for 80 % power, and the sham control
// when the trial ran it. One text for the single-trial and the pooled study report.

#include "core/report/TrialResult.h"

#include <QString>

namespace sare::cli {

QString efficiencyText(const report::TrialResult &result);

} // namespace sare::cli
