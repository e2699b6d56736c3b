#pragma once
// One push of the site's studio database to a study database (study::pushToStudy,
// docs/architecture.md "Pushing from the GUI") on a thread of its own, so the GUI never waits on the
// server: both databases are opened on that thread (a StudioDatabase connection belongs to the
// thread that opened it), and its progress and result come back to the GUI thread as signals.
// Cancel asks the push to stop between two sessions; the destructor cancels and waits.

#include "core/study/StudyPush.h"

#include <QObject>
#include <QString>

#include <atomic>
#include <functional>
#include <memory>

class QThread;

namespace sare::ui {

class StudyPushJob : public QObject {
    Q_OBJECT
public:
    explicit StudyPushJob(QObject *parent = nullptr);
    ~StudyPushJob() override;

    // False (nothing started) while a push runs. options' progress and cancelRequested are the
    // job's own: whatever they hold is replaced.
    bool start(const QString &siteDatabase, const QString &studyDatabase, study::StudyPushOptions options);
    void requestCancel() { m_cancel->store(true); }
    bool isRunning() const { return m_thread != nullptr; }
    bool isCancelRequested() const { return m_cancel->load(); }

    // Called on the push's thread after each progress report, before the push goes on: tests hold
    // a push between two sessions with it. Set before start().
    void setWorkerProgressHook(std::function<void(const study::StudyPushProgress &)> hook)
    {
        m_hook = std::move(hook);
    }

Q_SIGNALS:
    // On the GUI thread, in the order the push reported them.
    void progressed(const sare::study::StudyPushProgress &progress);
    void finished(const sare::study::StudyPushResult &result);

private:
    QThread *m_thread = nullptr;
    std::shared_ptr<std::atomic_bool> m_cancel = std::make_shared<std::atomic_bool>(false);
    std::function<void(const study::StudyPushProgress &)> m_hook;
};

} // namespace sare::ui
