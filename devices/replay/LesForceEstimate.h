#pragma once
// The LES force a replayed session implies (docs/replay.md, "LES force and E"): the recorded
// strain gives the lumbar flexion (DESIGN §4, κ = ε/h, θ = κ L); the subject model's stoop (the
// hip takes the rest of the trunk's inclination, as the virtual subject lifts) gives the hip
// angle; both are low-passed at 6 Hz and differentiated for eq. 1's inverse dynamics
// (LinkedSegmentModel), with the load in the hands and the replayed MSAM force as the assist.

#include "devices/replay/ReplayLifts.h"
#include "devices/sim/SubjectModel.h"

#include <vector>

namespace sare::replay {

struct WorkerBody {
    double bodyMassKg = 0.0;
    double heightM = 0.0;
    double handLoadKg = 0.0;
};

class LesForceEstimate {
public:
    // Throws std::invalid_argument for a body or geometry out of the models' range.
    LesForceEstimate(const sim::SubjectModel &model, const WorkerBody &body, double sensorHeightMm,
                     double sensorLengthMm);

    // One entry per lift; assist false: the MSAM is not worn (an unassisted run).
    std::vector<LiftLesForce> perLift(const std::vector<FineSample> &fine,
                                      const std::vector<ReplayLift> &lifts, bool assist) const;

private:
    sim::SubjectModel m_model;
    WorkerBody m_body;
    double m_sensorHeightMm, m_sensorLengthMm;
};

} // namespace sare::replay
