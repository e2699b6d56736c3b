#pragma once
// `sare replay`'s computation apart from its parsing and printing (ReplayCommand.cpp,
// ReplayOutput.cpp): one recording, one or two parameter sets, and the check that the recorded
// parameters reproduce the recorded transitions.

#include "devices/replay/RecordedSession.h"
#include "devices/replay/SessionReplay.h"
#include "devices/replay/TransitionComparison.h"

#include <QJsonObject>

#include <optional>
#include <vector>

namespace sare::cli {

struct ReplaySet {
    QString name;   // "recorded", or the file's name
    QString source; // where its values came from
    control::ParameterValues values;
    QStringList changedKeys; // against the recorded parameters
    replay::ReplayResult result;
};

// The session's unassisted runs, for the what-if E (eq. 9 with LES force for EMG).
struct UnassistedBaseline {
    QStringList files;
    int lifts = 0;
    double meanPeakN = 0.0;
    double meanImpulseNs = 0.0;
};

struct ReplayRun {
    replay::RecordedSession session;
    std::vector<ReplaySet> sets;                       // one, or two with --against
    std::optional<replay::TransitionComparison> check; // the recorded set against the recording
    std::optional<replay::CommandComparison> commands; // a frame log's, with the recorded set
    bool lesForce = false;                             // --subject-model: lifts carry LES force
    std::optional<UnassistedBaseline> unassisted;
};

// Text and JSON of a run (ReplayOutput.cpp).
QString replayText(const ReplayRun &run);
QJsonObject replayJson(const ReplayRun &run);

} // namespace sare::cli
