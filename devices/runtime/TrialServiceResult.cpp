// TrialService's session result built off the caller's thread (setResultOffThread): the EMG of
// every recording is read and analysed on a pool thread with a database connection of its own,
// and the result is stored on the service's thread when the watcher says it is ready.

#include "devices/runtime/TrialService.h"

#include <QPromise>
#include <QThreadPool>
#include <memory>
#include <utility>

namespace sare::runtime {

bool TrialService::startResultJob()
{
    waitForResult(); // one result at a time, in the order the trials ended
    const std::optional<trialdb::SessionResultJob> job =
        m_resultOffThread && m_link ? m_link->resultJob() : std::nullopt;
    if (!job)
        return false;
    // QThreadPool takes a copyable function; the promise is not.
    auto promise = std::make_shared<QPromise<trialdb::BuiltSessionResult>>();
    m_resultPending = true;
    m_resultWatcher.setFuture(promise->future());
    m_pool->start([promise, job = *job] {
        promise->start();
        promise->addResult(trialdb::buildSessionResult(job));
        promise->finish();
    });
    return true;
}

void TrialService::waitForResult()
{
    if (!m_resultPending)
        return;
    m_resultWatcher.waitForFinished();
    resultBuilt();
}

void TrialService::resultBuilt()
{
    // Once: waitForResult() may have stored it before the watcher's queued signal arrives.
    if (!std::exchange(m_resultPending, false))
        return;
    const trialdb::BuiltSessionResult built = m_resultWatcher.future().result();
    if (!m_link)
        return;
    // The trial has ended: a failure to store the result is said, never a reason to stop anything.
    try {
        const QString note = m_link->storeBuiltResult(built);
        if (!note.isEmpty())
            Q_EMIT databaseNote(note, false);
    } catch (const std::exception &e) {
        Q_EMIT databaseNote(QString::fromUtf8(e.what()), true);
    }
}

} // namespace sare::runtime
