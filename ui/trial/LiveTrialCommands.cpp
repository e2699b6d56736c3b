// LiveTrialDriver's operator commands (proceed, skip, pause, resume, repeat,
// mark a lift invalid, abort): each goes to the TrialRunner and what it asks
// for is carried out at once. The driver's loop is in LiveTrialDriver.cpp.

#include "ui/trial/LiveTrialDriver.h"

namespace sare::ui {

template <typename Command> bool LiveTrialDriver::command(QString *error, Command &&c)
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
    blockManualArming();
    Q_EMIT changed();
    return true;
}

bool LiveTrialDriver::proceed(QString *error)
{
    return command(error, [](trial::TrialRunner &r) { return r.proceed(); });
}

bool LiveTrialDriver::skip(QString *error)
{
    return command(error, [](trial::TrialRunner &r) { return r.skip(); });
}

bool LiveTrialDriver::pause(QString *error)
{
    return command(error, [](trial::TrialRunner &r) { return r.pause(); });
}

bool LiveTrialDriver::resume(QString *error)
{
    return command(error, [](trial::TrialRunner &r) { return r.resume(); });
}

bool LiveTrialDriver::repeatScenario(const QString &reason, QString *error)
{
    return command(error, [&reason](trial::TrialRunner &r) { return r.repeatScenario(reason); });
}

int LiveTrialDriver::lastValidLift() const
{
    if (!m_runner || m_runner->record().runs.empty())
        return 0;
    const auto &lifts = m_runner->record().runs.back().lifts;
    for (auto it = lifts.rbegin(); it != lifts.rend(); ++it)
        if (it->valid)
            return it->index;
    return 0;
}

bool LiveTrialDriver::markLastLiftInvalid(const QString &reason, QString *error)
{
    const int lift = lastValidLift();
    if (lift == 0) {
        if (error)
            *error = tr("no valid lift to mark in this scenario run");
        return false;
    }
    return command(error, [&](trial::TrialRunner &r) { return r.markLiftInvalid(lift, reason); });
}

bool LiveTrialDriver::abort(const QString &reason, QString *error)
{
    if (!isRunning()) {
        if (error)
            *error = tr("no trial is running");
        return false;
    }
    return command(error, [&reason](trial::TrialRunner &r) { return r.abort(reason); });
}

} // namespace sare::ui
