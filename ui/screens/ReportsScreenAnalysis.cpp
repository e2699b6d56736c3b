// ReportsScreen's stored sessions, analysed off the GUI thread. Reading every recording and
// filtering its EMG takes seconds for a long session, and the GUI thread is the one that serves
// the E-stop (EmergencyStopFilter): the analysis runs on a pool thread with a studio database
// connection of its own (a connection is used only by the thread that opened it), and its answer
// comes back through a QFutureWatcher, i.e. as a queued signal on the GUI thread. Cancel drops
// the answer of the build under way; the result shown stays.

#include "ui/screens/ReportsScreen.h"

#include "core/report/TrialResultJson.h"
#include "core/storage/StudioDatabase.h"
#include "core/storage/TrialStore.h"
#include "core/trialdb/SessionReanalysis.h"
#include "ui/report/StoredLiftExclusionPanel.h"
#include "ui/report/StoredRecordingPreview.h"
#include "ui/report/StoredRunEmgPanel.h"
#include "ui/report/StoredSessionPicker.h"

#include <QFutureWatcher>
#include <QJsonDocument>
#include <QLabel>
#include <QPromise>
#include <QTabWidget>
#include <QThreadPool>

#include <memory>
#include <stdexcept>

namespace sare::ui {

struct StoredSessionBuild {
    std::optional<report::TrialResult> result;
    QString error;       // why there is no result
    qint64 storedId = 0; // the results row written, when asked to store
};

namespace {

StoredSessionBuild buildWith(storage::StudioDatabase &database, qint64 sessionId, bool storeResult)
{
    StoredSessionBuild out;
    if (!storeResult) {
        out.result = buildStoredResult(database, sessionId, &out.error);
        return out;
    }
    try {
        storage::TrialStore store(database);
        const trialdb::SessionReanalysis again = trialdb::reanalyseSession(store, sessionId);
        out.result = again.result;
        out.storedId = again.resultId;
    } catch (const std::exception &e) {
        out.error = QString::fromUtf8(e.what());
    }
    return out;
}

StoredSessionBuild buildOnOwnConnection(const QString &path, qint64 sessionId, bool storeResult)
{
    QString error;
    // A build that only reads opens the file read-only; a rebuild stores its result.
    const auto database = storeResult ? storage::StudioDatabase::open(path, &error)
                                      : storage::StudioDatabase::openReadOnly(path, &error);
    if (!database) {
        StoredSessionBuild out;
        out.error = error;
        return out;
    }
    return buildWith(*database, sessionId, storeResult);
}

} // namespace

bool ReportsScreen::openStoredSession(qint64 sessionId)
{
    if (!m_database)
        return false;
    const std::optional<storage::TrialSessionRecord> session =
        storage::TrialStore(*m_database).session(sessionId);
    if (!session) {
        fail(tr("The studio database has no session %1.").arg(sessionId));
        return false;
    }
    startAnalysis(sessionId, false);
    return true;
}

void ReportsScreen::startAnalysis(qint64 sessionId, bool storeResult)
{
    if (m_runEmg)
        m_runEmg->setSession(sessionId); // even when the result fails: an attachment may be the fix
    if (m_liftExclusion)
        m_liftExclusion->setSession(sessionId);
    if (m_whatIf)
        m_whatIf->setSession(sessionId); // read on the same one-thread pool, never beside the build
    const quint64 job = ++m_lastJob;
    m_job = job;
    m_busyText->setText(storeResult ? tr("Building session %1's result again…").arg(sessionId)
                                    : tr("Building session %1's result from its recordings…").arg(sessionId));
    m_busy->setVisible(true);
    const QString path = m_database->path();
    if (path.isEmpty() || path == QLatin1String(":memory:")) {
        // A database without a file cannot be opened twice: built here, as before.
        analysisDone(sessionId, buildWith(*m_database, sessionId, storeResult));
        return;
    }
    auto *watcher = new QFutureWatcher<StoredSessionBuild>(this);
    connect(watcher, &QFutureWatcher<StoredSessionBuild>::finished, this, [this, watcher, job, sessionId] {
        watcher->deleteLater();
        if (job == m_job) // not cancelled, not overtaken by a later build
            analysisDone(sessionId, watcher->future().result());
    });
    // QThreadPool takes a copyable function; the promise is not.
    auto promise = std::make_shared<QPromise<StoredSessionBuild>>();
    watcher->setFuture(promise->future());
    m_cancelled = std::make_shared<std::atomic_bool>(false);
    m_analysisPool->start([promise, path, sessionId, storeResult, cancelled = m_cancelled] {
        promise->start();
        // Cancelled while queued behind another build: nothing is read. An exclusion's rebuild
        // (storeResult) always runs, so the result stored matches the lifts stored.
        promise->addResult(cancelled->load() && !storeResult
                               ? StoredSessionBuild{}
                               : buildOnOwnConnection(path, sessionId, storeResult));
        promise->finish();
    });
}

void ReportsScreen::cancelAnalysis()
{
    if (m_job == 0)
        return;
    m_job = 0;
    if (m_cancelled)
        m_cancelled->store(true);
    m_busy->setVisible(false);
    fail(tr("Cancelled: the result was not built."));
}

void ReportsScreen::analysisDone(qint64 sessionId, const StoredSessionBuild &built)
{
    m_job = 0;
    m_busy->setVisible(false);
    const storage::TrialStore store(*m_database);
    const std::optional<storage::TrialSessionRecord> session = store.session(sessionId);
    std::optional<report::TrialResult> result = built.result;
    QString why = built.error;
    QString source =
        tr("studio database, session %1 (%2)").arg(sessionId).arg(session ? session->outDir : QString());
    if (built.storedId)
        source += tr(", result %1 stored").arg(built.storedId);
    const QList<storage::StoredResult> stored = store.results(sessionId);
    if (!result && !stored.isEmpty()) {
        // The recordings moved or lack EMG: the result stored when the trial ended still stands.
        try {
            result = report::trialResultFromJson(QJsonDocument::fromJson(stored.last().json).object());
            source = tr("studio database, session %1, result %2 as stored (%3)")
                         .arg(sessionId)
                         .arg(stored.last().id)
                         .arg(why);
        } catch (const std::invalid_argument &e) {
            why += QStringLiteral("; ") + QString::fromUtf8(e.what());
        }
    }
    if (!result || !session) {
        fail(tr("Session %1: %2").arg(sessionId).arg(why));
        Q_EMIT storedSessionOpened(sessionId, false);
        return;
    }
    m_source = source;
    m_exportDir = session->outDir;
    m_storedSession = sessionId;
    showResult(*result);
    if (m_whatIf)
        m_tabs->setTabVisible(m_whatIfTab, true);
    if (m_picker)
        m_picker->setCurrentSession(sessionId);
    Q_EMIT storedSessionOpened(sessionId, true);
}

} // namespace sare::ui
