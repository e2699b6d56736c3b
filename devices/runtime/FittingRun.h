#pragma once
// Feeds a suit's live SKS pressure into a fitting (core/fitting/FittingProcedure) while its baseline
// or its stoops are captured, for any front end that has the samples as (time, value) pairs: the
// session's live ring (`sare fit`, drain()) or a window of a history kept elsewhere (feed()). Each
// pressure of the stoops is paired with the SKS model's strain at the worker's own baseline
// (core/fitting/SksReferenceStrain.h says why not the suit's decoded strain). While the stoops are
// captured the worker is cued to stoop again and again, at its own pace: a simulated worker hears
// the cue, a real one hears the operator (the cue callbacks then do nothing).

#include "core/fitting/FittingProcedure.h"
#include "core/fitting/SksReferenceStrain.h"
#include "devices/LiveSignalBuffer.h"

#include <functional>
#include <optional>
#include <span>
#include <vector>

namespace sare::runtime {

// What the fitting tells the worker; empty callbacks are skipped.
struct FittingWorkerCues {
    // true: stand still unless cued (from the baseline on); false: back to the worker's own pace.
    std::function<void(bool)> followCues;
    std::function<void()> cueStoop; // one "stoop now"; repeated while one is waiting, it is the same stoop
};

class FittingRun {
public:
    explicit FittingRun(fitting::FittingProcedure &procedure, FittingWorkerCues cues = {});

    // Arm the procedure's capture on the samples after afterS (the newest one already seen), and
    // tell the worker to stand still. False with the procedure's lastRefusal() when it refuses.
    bool startBaseline(double afterS);
    bool startFlexion(double afterS);

    // The pressures after the last one consumed, in time order, to the capture under way; stops
    // where the capture ends (the rest belongs to no capture). Cues the next stoop first while the
    // stoops are captured. Returns how many samples the procedure took; pairs, when given, gets
    // the (pressure, strain) pairs of the stoops fed now (what a plot shows).
    std::size_t feed(std::span<const devices::LiveSample> pressures,
                     std::vector<fitting::FittingSample> *pairs = nullptr);
    // feed() with everything the ring holds since its last drain.
    std::size_t drain(devices::LiveSignalBuffer &pressure,
                      std::vector<fitting::FittingSample> *pairs = nullptr);

    bool capturing() const { return m_procedure.capturingBaseline() || m_procedure.capturingFlexion(); }
    // The time of the newest sample consumed (or the start of the capture).
    double consumedUntilS() const { return m_consumedUntilS; }
    const std::optional<fitting::SksReferenceStrain> &reference() const { return m_reference; }
    fitting::FittingProcedure &procedure() { return m_procedure; }
    const fitting::FittingProcedure &procedure() const { return m_procedure; }

private:
    void tellWorkerToFollowCues();

    fitting::FittingProcedure &m_procedure;
    FittingWorkerCues m_cues;
    std::optional<fitting::SksReferenceStrain> m_reference;
    double m_consumedUntilS = 0.0;
    bool m_workerFollowsCues = false;
    std::vector<devices::LiveSample> m_drained; // drain()'s buffer, kept to reuse its memory
};

} // namespace sare::runtime
