#include "devices/runtime/FittingRun.h"

namespace sare::runtime {

FittingRun::FittingRun(fitting::FittingProcedure &procedure, FittingWorkerCues cues)
    : m_procedure(procedure), m_cues(std::move(cues))
{
}

void FittingRun::tellWorkerToFollowCues()
{
    // Told once: a worker told to stand still stays so until cued.
    if (m_workerFollowsCues)
        return;
    m_workerFollowsCues = true;
    if (m_cues.followCues)
        m_cues.followCues(true);
}

bool FittingRun::startBaseline(double afterS)
{
    tellWorkerToFollowCues();
    if (!m_procedure.startBaseline())
        return false;
    m_consumedUntilS = afterS;
    return true;
}

bool FittingRun::startFlexion(double afterS)
{
    tellWorkerToFollowCues();
    if (!m_procedure.startFlexion())
        return false;
    m_reference.emplace(m_procedure.baseline()->meanKpa);
    m_consumedUntilS = afterS;
    return true;
}

std::size_t FittingRun::feed(std::span<const devices::LiveSample> pressures,
                             std::vector<fitting::FittingSample> *pairs)
{
    if (!capturing())
        return 0;
    if (m_procedure.capturingFlexion() && m_cues.cueStoop)
        m_cues.cueStoop(); // one stoop after another, at the worker's own pace
    std::size_t taken = 0;
    for (const devices::LiveSample &p : pressures) {
        if (p.timeS <= m_consumedUntilS)
            continue;
        const bool flexion = m_procedure.capturingFlexion();
        if (!flexion && !m_procedure.capturingBaseline())
            break; // the capture ended inside this batch
        fitting::FittingSample s{p.timeS, p.value, 0.0};
        if (flexion)
            s.strainPct = m_reference->strainPct(p.value);
        m_procedure.addSample(s);
        m_consumedUntilS = p.timeS;
        ++taken;
        if (flexion && pairs)
            pairs->push_back(s);
    }
    return taken;
}

std::size_t FittingRun::drain(devices::LiveSignalBuffer &pressure, std::vector<fitting::FittingSample> *pairs)
{
    m_drained.clear();
    pressure.drainInto(m_drained);
    return feed(m_drained, pairs);
}

} // namespace sare::runtime
