#pragma once
// Who and what a report's trials ran with (docs/reports.md, the title block): per trial its
// subject, the stored worker and parameter set, the audit trail's head at its start, the
// operator and when it started, and every scenario run repeated, with why. Plain values beside
// the TrialResult (whose numbers they do not change), filled from the studio database
// (trialdb::sessionProvenance) or, without one, from the trial records of the run.

#include <QDateTime>
#include <QString>

#include <optional>
#include <vector>

namespace sare::report {

struct TrialProvenance {
    QString subject;
    QString workerCode; // empty: an anonymous subject
    std::optional<qint64> parameterSetId;
    QString parameterSetName;
    std::optional<qint64> auditSeq;
    QString operatorName; // empty: not known
    QDateTime started;
};

struct RepeatedRun {
    QString subject;
    QString scenario; // its name, e.g. "loaded-assisted"
    int attempt = 1;
    QString reason;
};

struct ReportProvenance {
    std::vector<TrialProvenance> trials;
    std::vector<RepeatedRun> repeated;
    bool known = false; // false: nothing to print (a results.json alone)
};

} // namespace sare::report
