// TrialService's operator commands (proceed, skip, pause, resume, repeat,
// mark a lift invalid, abort): each goes to the TrialRunner and what it asks
// for is carried out at once. The service's loop is in TrialService.cpp.

#include "devices/runtime/TrialService.h"

namespace sare::runtime {

template <typename Command> bool TrialService::command(QString *error, Command &&c)
{
    if (!m_runner) {
        if (error)
            *error = tr("no trial has been started");
        return false;
    }
    try {
        carryOut(c(*m_runner));
    } catch (const trial::TrialCommandError &e) {
        if (error)
            *error = QString::fromUtf8(e.what());
        return false;
    }
    if (m_runner->done()) {
        stopRecording(); // the runner has stopped it already; this only makes sure
        m_timer.stop();
    }
    Q_EMIT changed();
    return true;
}

bool TrialService::proceed(QString *error)
{
    if (waitingForArm()) {
        if (error)
            *error = tr("the suit is not assisting yet: the subject stands upright and still while it arms");
        return false;
    }
    return command(error, [](trial::TrialRunner &r) { return r.proceed(); });
}

bool TrialService::skip(QString *error)
{
    return command(error, [](trial::TrialRunner &r) { return r.skip(); });
}

bool TrialService::pause(QString *error)
{
    return command(error, [](trial::TrialRunner &r) { return r.pause(); });
}

bool TrialService::resume(QString *error)
{
    return command(error, [](trial::TrialRunner &r) { return r.resume(); });
}

bool TrialService::repeatScenario(const QString &reason, QString *error)
{
    return command(error, [&reason](trial::TrialRunner &r) { return r.repeatScenario(reason); });
}

int TrialService::lastValidLift() const
{
    if (!m_runner || m_runner->record().runs.empty())
        return 0;
    const auto &lifts = m_runner->record().runs.back().lifts;
    for (auto it = lifts.rbegin(); it != lifts.rend(); ++it)
        if (it->valid)
            return it->index;
    return 0;
}

TrialService::LiftRef TrialService::lastValidLiftRef() const
{
    if (!m_runner || m_runner->record().runs.empty())
        return {};
    return {int(m_runner->record().runs.size()) - 1, lastValidLift()};
}

bool TrialService::markLastLiftInvalid(const QString &reason, QString *error)
{
    const LiftRef lift = lastValidLiftRef();
    if (lift.lift == 0) {
        if (error)
            *error = tr("no valid lift to mark in this scenario run");
        return false;
    }
    return markLiftInvalid(lift, reason, error);
}

bool TrialService::markLiftInvalid(LiftRef lift, const QString &reason, QString *error)
{
    if (m_runner && !isRunning()) {
        if (error)
            *error = tr("the trial has ended: exclude a lift of a finished trial on the Reports screen");
        return false;
    }
    return command(error,
                   [&](trial::TrialRunner &r) { return r.markLiftInvalid(lift.run, lift.lift, reason); });
}

bool TrialService::repeatRun(int runIndex, const QString &reason, QString *error)
{
    return command(error, [&](trial::TrialRunner &r) { return r.repeatRun(runIndex, reason); });
}

bool TrialService::abort(const QString &reason, QString *error)
{
    if (!isRunning()) {
        if (error)
            *error = tr("no trial is running");
        return false;
    }
    return command(error, [&reason](trial::TrialRunner &r) { return r.abort(reason); });
}

} // namespace sare::runtime
