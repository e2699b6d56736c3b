#include "ui/StudyPushDialog.h"

#include "core/storage/DatabaseLocation.h"
#include "ui/StudyPushJob.h"

#include <QFileDialog>
#include <QFileInfo>
#include <QLabel>
#include <QLineEdit>
#include <QLocale>
#include <QPlainTextEdit>
#include <QProgressBar>
#include <QPushButton>
#include <QSettings>

#include <algorithm>

namespace sare::ui {

namespace {

QString counted(int n, const QString &one, const QString &many)
{
    return n == 1 ? one : many.arg(n);
}

QString countsText(const study::StudyPushResult &r)
{
    return StudyPushDialog::tr("%1 pushed, %2 unchanged, %3 skipped; %4 copied (%5), %6 already stored; "
                               "%7; %8 s.")
        .arg(counted(r.sessionsPushed, StudyPushDialog::tr("1 session"), StudyPushDialog::tr("%1 sessions")))
        .arg(r.sessionsUnchanged)
        .arg(r.sessionsSkipped)
        .arg(counted(r.filesCopied, StudyPushDialog::tr("1 file"), StudyPushDialog::tr("%1 files")),
             QLocale().formattedDataSize(r.bytesCopied))
        .arg(r.filesAlreadyStored)
        .arg(counted(r.auditEntriesNew, StudyPushDialog::tr("1 new audit entry"),
                     StudyPushDialog::tr("%1 new audit entries")))
        .arg(r.seconds, 0, 'f', 1);
}

const QString kErrorStyle = QStringLiteral("color: #b00020;");
const QString kDoneStyle = QStringLiteral("color: #1b7f3b; font-weight: bold;"); // the status bar's green
// A refused audit chain is the one failure that says the site's records cannot be trusted.
const QString kChainStyle = QStringLiteral("color: #b00020; font-weight: bold; font-size: 120%; "
                                           "border: 2px solid #b00020; padding: 6px;");

} // namespace

StudyPushDialog::StudyPushDialog(QString siteDatabase, QString pushedBy, QWidget *parent)
    : QDialog(parent), m_siteDatabase(std::move(siteDatabase)), m_pushedBy(std::move(pushedBy))
{
    setObjectName(QStringLiteral("studyPushDialog"));
    setWindowTitle(tr("Push to study database"));
    m_job = new StudyPushJob(this);
    connect(m_job, &StudyPushJob::progressed, this, &StudyPushDialog::progressed);
    connect(m_job, &StudyPushJob::finished, this, &StudyPushDialog::finished);
    buildUi();
    const QSettings settings;
    m_study->setText(settings.value(settingsKeyStudyDatabase()).toString());
    m_site->setText(settings.value(settingsKeySiteName()).toString());
    m_studyName->setText(settings.value(settingsKeyStudyName()).toString());
    setRunning(false);
}

StudyPushDialog::~StudyPushDialog() = default; // the job cancels and waits for its thread

bool StudyPushDialog::isPushing() const
{
    return m_job->isRunning();
}

QString StudyPushDialog::checkedStudyDatabase(QString *error) const
{
    const QString text = m_study->text().trimmed();
    if (text.isEmpty()) {
        *error = tr("Study database: give a postgresql:// URL or a study database file.");
        return {};
    }
    QString why;
    const std::optional<storage::DatabaseLocation> location = storage::parseDatabaseLocation(text, &why);
    if (!location) {
        *error = tr("Study database: %1.").arg(why);
        return {};
    }
    if (location->isPostgres())
        return text;
    // Opening a file that is not there would make an empty database holding no study.
    const QFileInfo file(text);
    if (!file.isFile()) {
        *error = tr("Study database: the file %1 does not exist.").arg(file.absoluteFilePath());
        return {};
    }
    if (file.canonicalFilePath() == QFileInfo(m_siteDatabase).canonicalFilePath()) {
        *error = tr("Study database: %1 is this site's own database; give the study's.")
                     .arg(file.absoluteFilePath());
        return {};
    }
    return file.absoluteFilePath();
}

bool StudyPushDialog::push()
{
    if (isPushing())
        return false;
    QString error;
    const QString studyDatabase = checkedStudyDatabase(&error);
    if (studyDatabase.isEmpty()) {
        showRefusal(error);
        return false;
    }
    study::StudyPushOptions options;
    options.siteName = m_site->text().trimmed();
    options.studyName = m_studyName->text().trimmed();
    options.pushedBy = m_pushedBy;
    // Remembered once accepted: a refused URL (a password in it) is never written to disk.
    QSettings settings;
    settings.setValue(settingsKeyStudyDatabase(), m_study->text().trimmed());
    settings.setValue(settingsKeySiteName(), options.siteName);
    settings.setValue(settingsKeyStudyName(), options.studyName);

    m_log->clear();
    m_result->hide();
    m_progress->setRange(0, 0); // busy until the push knows how many sessions it has
    m_progress->show();
    m_progress->setTextVisible(false);
    m_stage->setText(tr("Connecting to %1…").arg(storage::databaseDisplayName(studyDatabase)));
    m_log->appendPlainText(m_stage->text());
    if (!m_job->start(m_siteDatabase, studyDatabase, options))
        return false;
    setRunning(true);
    return true;
}

void StudyPushDialog::cancelPush()
{
    if (!isPushing() || m_job->isCancelRequested())
        return;
    m_job->requestCancel();
    m_cancel->setEnabled(false);
    m_stage->setText(tr("Stopping before the next session…"));
    m_log->appendPlainText(m_stage->text());
}

void StudyPushDialog::reject()
{
    if (!isPushing()) {
        QDialog::reject();
        return;
    }
    m_closeWhenDone = true;
    cancelPush();
}

void StudyPushDialog::progressed(const study::StudyPushProgress &p)
{
    if (!p.text.isEmpty()) {
        m_stage->setText(p.text);
        m_log->appendPlainText(p.text);
    }
    if (p.stage == study::StudyPushProgress::Stage::Done || p.total > 0) {
        m_progress->setRange(0, std::max(p.total, 1));
        m_progress->setValue(p.stage == study::StudyPushProgress::Stage::Done
                                 ? m_progress->maximum()
                                 : std::clamp(p.done, 0, p.total));
        m_progress->setFormat(p.total > 0 ? tr("sessions: %v of %m") : tr("no session to push"));
        m_progress->setTextVisible(true);
    }
}

void StudyPushDialog::finished(const study::StudyPushResult &result)
{
    const bool cancelled = m_job->isCancelRequested() && !result.ok; // a push that ended anyway is done
    setRunning(false);
    for (const QString &why : result.skipped)
        m_log->appendPlainText(tr("skipped: %1").arg(why));
    const bool done = result.ok && !cancelled;
    if (m_progress->maximum() == 0) {
        // Stopped before it counted any session: an empty bar would only look like a field.
        m_progress->setRange(0, 1);
        m_progress->setValue(0);
        m_progress->setVisible(done);
    }
    if (done)
        m_progress->setValue(m_progress->maximum());
    m_stage->setText(done ? tr("Pushed.") : (cancelled ? tr("Cancelled.") : tr("Not pushed.")));
    m_result->setText(summaryText(result, cancelled));
    if (result.firstBadAuditSeq >= 0)
        m_result->setStyleSheet(kChainStyle);
    else if (cancelled)
        m_result->setStyleSheet(QString()); // asked for: not an error
    else
        m_result->setStyleSheet(result.ok ? kDoneStyle : kErrorStyle);
    m_result->show();
    m_log->appendPlainText(m_result->text());
    Q_EMIT pushFinished(result);
    if (m_closeWhenDone) {
        m_closeWhenDone = false;
        QDialog::reject();
    }
}

QString StudyPushDialog::summaryText(const study::StudyPushResult &result, bool cancelled)
{
    // The push's own words start in lower case, to follow a colon.
    QString error = result.error;
    if (!error.isEmpty())
        error[0] = error[0].toUpper();
    if (!error.isEmpty() && !error.endsWith(QLatin1Char('.')))
        error += QLatin1Char('.');
    if (result.firstBadAuditSeq >= 0)
        return tr("This site's audit trail was refused at %1, its first bad entry: nothing of this push was "
                  "stored.\n%2")
            .arg(result.firstBadAuditSeq == 0 ? tr("the head") : tr("entry %1").arg(result.firstBadAuditSeq),
                 error);
    if (result.ok)
        return tr("Pushed to study “%1” as site “%2”: %3")
            .arg(result.studyName, result.siteName, countsText(result));
    if (cancelled) // the push's own words say how far it got and that pushing again finishes it
        return tr("%1\n%2").arg(error, countsText(result));
    if (result.sessionsPushed + result.sessionsUnchanged + result.sessionsSkipped > 0)
        return tr("The push stopped: %1\nBefore it stopped: %2").arg(error, countsText(result));
    return tr("The push failed: %1").arg(result.error);
}

void StudyPushDialog::showRefusal(const QString &text)
{
    m_stage->setText(tr("Not pushed."));
    m_result->setText(text);
    m_result->setStyleSheet(kErrorStyle);
    m_result->show();
}

void StudyPushDialog::setRunning(bool running)
{
    m_push->setEnabled(!running);
    m_cancel->setEnabled(running);
    m_close->setEnabled(!running);
    for (QWidget *w : {static_cast<QWidget *>(m_study), static_cast<QWidget *>(m_browse),
                       static_cast<QWidget *>(m_site), static_cast<QWidget *>(m_studyName)})
        w->setEnabled(!running);
    if (running)
        m_cancel->setFocus(); // Close is disabled meanwhile: the way out is at hand
    else
        m_push->setFocus();
}

void StudyPushDialog::browse()
{
    const QString start = m_study->text().trimmed();
    const QString path = QFileDialog::getOpenFileName(
        this, tr("Study database file"),
        storage::isDatabaseUrl(start) || start.isEmpty() ? QFileInfo(m_siteDatabase).absolutePath() : start,
        tr("Studio databases (*.sqlite *.db);;All files (*)"));
    if (!path.isEmpty())
        m_study->setText(path);
}

} // namespace sare::ui
