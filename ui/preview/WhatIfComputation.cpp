#include "ui/preview/WhatIfComputation.h"

#include <QObject>
#include <algorithm>

namespace sare::ui {

namespace {

constexpr double kMarginS = 1.0; // upright time shown before the first lift and after the last

WhatIfThresholds thresholdsOf(const control::ControllerSettings &s)
{
    return {s.activationPressureKpa, s.activationPressureKpa + s.activationHysteresisKpa};
}

void shift(replay::ReplayLift &lift, double offsetS)
{
    lift.startS += offsetS;
    lift.endS += offsetS;
    if (lift.activationS)
        *lift.activationS += offsetS;
    if (lift.releaseS)
        *lift.releaseS += offsetS;
}

} // namespace

WhatIfOutcome computeWhatIf(const WhatIfInput &input)
{
    WhatIfOutcome out;
    if (!input.session || input.session->pressure.empty()) {
        out.error = QObject::tr("no recording to replay");
        return out;
    }
    const replay::RecordedSession &session = *input.session;
    replay::ReplayResult active;
    try {
        const control::ControllerSettings settings = control::ControllerParameters::toSettings(input.active);
        active = replay::replaySession(session, settings);
        out.active = thresholdsOf(settings);
    } catch (const control::ParameterError &e) {
        out.error = QObject::tr("the recorded parameters cannot be replayed: %1").arg(e.message());
        return out;
    }
    out.notes = active.notes;
    std::optional<replay::ReplayResult> staged;
    // The staged set may fail a cross-check (staging allows it, Apply refuses it): not replayed,
    // and said why, in the controller's words. The subject is the recording's upright baseline.
    static const control::ControllerParameters metadata = control::ControllerParameters::loadBuiltIn();
    const QStringList problems = metadata.validate(input.staged, {session.baselinePressureKpa});
    if (!problems.isEmpty()) {
        out.stagedError = problems.join(QStringLiteral("; "));
    } else {
        try {
            const control::ControllerSettings settings =
                control::ControllerParameters::toSettings(input.staged);
            staged = replay::replaySession(session, settings);
            out.staged = thresholdsOf(settings);
        } catch (const control::ParameterError &e) {
            out.stagedError = e.message();
        }
    }

    const std::size_t n = active.lifts.size();
    const std::size_t first = n > std::size_t(std::max(1, input.lifts)) ? n - std::size_t(input.lifts) : 0;
    for (std::size_t i = first; i < n; ++i) {
        WhatIfLift lift;
        lift.active = active.lifts[i];
        lift.index = lift.active.index;
        if (staged) {
            const auto same =
                std::find_if(staged->lifts.begin(), staged->lifts.end(),
                             [&](const replay::ReplayLift &l) { return l.index == lift.index; });
            if (same != staged->lifts.end()) {
                lift.staged = *same;
                shift(*lift.staged, input.offsetS);
            }
        }
        shift(lift.active, input.offsetS);
        lift.startS = lift.active.startS;
        lift.endS = lift.active.endS;
        out.lifts.push_back(lift);
    }
    if (out.lifts.empty())
        return out;
    out.fromS = out.lifts.front().startS - kMarginS;
    out.toS = out.lifts.back().endS + kMarginS;
    for (const replay::ReplayTracePoint &p : active.trace) {
        const double t = p.timeS + input.offsetS;
        if (t >= out.fromS && t <= out.toS)
            out.pressure.append(QPointF(t, p.pressureKpa));
    }
    return out;
}

} // namespace sare::ui
