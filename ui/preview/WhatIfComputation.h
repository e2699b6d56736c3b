#pragma once
// The what-if preview's computation, without widgets (docs/replay.md): one recording replayed
// through the active and the staged parameters (replay::replaySession), the last N lifts of each
// paired by index (the engine cuts lifts from the recorded strain, so both have the same lifts),
// and the pressure over those lifts for the plot. Runs on a pool thread; pure.

#include "core/control/ControllerParameters.h"
#include "devices/replay/SessionReplay.h"

#include <QPointF>
#include <QString>
#include <QVector>
#include <memory>
#include <optional>
#include <vector>

namespace sare::ui {

struct WhatIfInput {
    std::shared_ptr<const replay::RecordedSession> session;
    double offsetS = 0.0; // added to every time shown (the live history's time of the session's zero)
    control::ParameterValues active;
    control::ParameterValues staged;
    int lifts = 5;
};

struct WhatIfThresholds {
    double activationKpa = 0.0;
    double releaseKpa = 0.0; // activation + hysteresis: upright again above it
};

struct WhatIfLift {
    int index = 0; // the engine's, 1-based over the recording
    double startS = 0.0, endS = 0.0;
    replay::ReplayLift active;
    std::optional<replay::ReplayLift> staged; // none when the staged set does not validate
};

struct WhatIfOutcome {
    QVector<QPointF> pressure; // (time s, kPa) over the lifts shown, one point per trace step
    double fromS = 0.0, toS = 0.0;
    WhatIfThresholds active;
    std::optional<WhatIfThresholds> staged;
    std::vector<WhatIfLift> lifts; // oldest first, times with the offset
    QString error;                 // why nothing could be replayed (the active set refused)
    QString stagedError;           // why the staged set was not replayed
    QStringList notes;
};

WhatIfOutcome computeWhatIf(const WhatIfInput &input);

} // namespace sare::ui
