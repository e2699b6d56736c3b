#pragma once
// The Fitting screen's captures without the screen, for `sare fit`: connects a composed suit session,
// waits until both nodes answer, then runs the procedure's upright baseline and its stoops on the
// session's live pressure (devices/runtime/FittingRun), telling the simulated worker what an operator
// tells a worker. In lockstep (`--simulate`) the suit is advanced 20 ms at a time on this thread, so a
// fitting takes well under a second; otherwise the event loop runs in 20 ms slices at the worker's
// pace. The controller is never armed here, and a capture stops when it is (someone armed it), when
// a fault latches (an E-stop included), when the link or the SKS falls silent, or when asked to stop.

#include "app/session/ComposedSuitSession.h"
#include "core/fitting/FittingProcedure.h"
#include "devices/runtime/FittingRun.h"

#include <QString>
#include <cstdint>
#include <functional>

namespace sare::cli {

struct HeadlessFittingOptions {
    double connectTimeoutS = 5.0;   // until both nodes answer
    double flexionTimeoutS = 120.0; // for the required full stoops, on the session's clock
    double silenceLimitS = 2.0;     // no pressure this long during a capture: the SKS stopped answering
    std::function<void(const QString &)> progress; // a line for the operator; none: silent
    std::function<QString()> stopRequested;        // non-empty: stop now, for this reason
};

class HeadlessFitting {
public:
    HeadlessFitting(composition::ComposedSuitSession &composed, devices::LiveSignals &live,
                    fitting::FittingProcedure &procedure, HeadlessFittingOptions options);
    ~HeadlessFitting();
    HeadlessFitting(const HeadlessFitting &) = delete;
    HeadlessFitting &operator=(const HeadlessFitting &) = delete;

    // Connects and waits for both nodes; false with *why (cannot open, nobody answering, armed).
    bool connect(QString *why);
    // From the procedure's Baseline step to Review with valid thresholds; false with *why: the
    // procedure's own refusal, or what stopped the capture.
    bool capture(QString *why);
    void disconnect();

    double sessionS() const; // on the session's clock since connect()
    std::int64_t stalls() const { return m_stalls; }

private:
    void step();
    double nowS() const;
    QString stopReason() const;
    QString sessionProblem() const;
    bool runCapture(bool flexion, double timeoutS, QString *why);
    void reportProgress(bool flexion, double &nextReportS, int &stoopsSeen);

    composition::ComposedSuitSession &m_composed;
    devices::LiveSignals &m_live;
    fitting::FittingProcedure &m_procedure;
    HeadlessFittingOptions m_options;
    runtime::FittingRun m_run;
    double m_originS = 0.0;
    std::int64_t m_stalls = 0;
    bool m_connected = false;
};

} // namespace sare::cli
