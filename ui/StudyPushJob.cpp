#include "ui/StudyPushJob.h"

#include "core/storage/DatabaseLocation.h"

#include <QThread>

#include <exception>

namespace sare::ui {

StudyPushJob::StudyPushJob(QObject *parent) : QObject(parent) {}

StudyPushJob::~StudyPushJob()
{
    if (!m_thread)
        return;
    // Progress posted meanwhile is dropped with this object; the push stops at its next session.
    m_cancel->store(true);
    m_thread->wait();
    delete m_thread;
}

bool StudyPushJob::start(const QString &siteDatabase, const QString &studyDatabase,
                         study::StudyPushOptions options)
{
    if (m_thread)
        return false;
    m_cancel = std::make_shared<std::atomic_bool>(false);
    auto cancel = m_cancel;
    options.cancelRequested = [cancel] { return cancel->load(); };
    options.progress = [this, hook = m_hook](const study::StudyPushProgress &p) {
        // Queued to the GUI thread; this object outlives the thread (the destructor waits).
        QMetaObject::invokeMethod(
            this, [this, p] { Q_EMIT progressed(p); }, Qt::QueuedConnection);
        if (hook)
            hook(p);
    };
    auto result = std::make_shared<study::StudyPushResult>();
    m_thread = QThread::create([siteDatabase, studyDatabase, options, result] {
        try {
            *result = study::pushToStudy(siteDatabase, studyDatabase, options);
        } catch (const std::exception &e) {
            result->ok = false;
            result->error =
                tr("The push to %1 stopped: %2")
                    .arg(storage::databaseDisplayName(studyDatabase), QString::fromLocal8Bit(e.what()));
        }
    });
    m_thread->setObjectName(QStringLiteral("study-push"));
    // Queued after every progress report the push posted, so the result arrives last.
    connect(m_thread, &QThread::finished, this, [this, result] {
        m_thread->deleteLater();
        m_thread = nullptr;
        Q_EMIT finished(*result);
    });
    m_thread->start();
    return true;
}

} // namespace sare::ui
