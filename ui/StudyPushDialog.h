#pragma once
// File ▸ Push to study database… (docs/architecture.md, "Pushing from the GUI"; issue 22): sends this
// site's studio database (its audit trail, workers, fittings, parameter sets and finished
// sessions with their recordings) to the study's database, a postgresql:// URL or a study file,
// through study::pushToStudy on a thread of its own (StudyPushJob). The study database, the site
// name and the study are remembered (QSettings); a URL holding a password is refused in
// parseDatabaseLocation's words before anything runs, and never remembered. A progress bar
// counts the sessions, a log keeps the push's lines, Cancel asks the push to stop between two
// sessions; at the end the summary, or the error in words (a refused audit chain with its first
// bad entry, prominently). Esc stays the suit's E-stop here, as everywhere (EmergencyStopFilter).

#include "core/study/StudyPush.h"

#include <QDialog>
#include <QString>

class QLabel;
class QLineEdit;
class QPlainTextEdit;
class QProgressBar;
class QPushButton;

namespace sare::ui {

class StudyPushJob;

class StudyPushDialog : public QDialog {
    Q_OBJECT
public:
    // siteDatabase: the studio's own database file; pushedBy: the operator, for the push log.
    StudyPushDialog(QString siteDatabase, QString pushedBy, QWidget *parent = nullptr);
    ~StudyPushDialog() override;

    // Checks the fields and starts the push (what Push does); false, with the reason shown,
    // when a field is refused or a push already runs.
    bool push();
    // Cancel: the push stops before its next session.
    void cancelPush();
    bool isPushing() const;
    StudyPushJob &job() { return *m_job; }

    // While a push runs, closing asks it to stop and closes once it has.
    void reject() override;

    // The end of a push in words: counts, bytes and seconds, or why it stopped.
    static QString summaryText(const study::StudyPushResult &result, bool cancelled);

    static QString settingsKeyStudyDatabase() { return QStringLiteral("studyPush/studyDatabase"); }
    static QString settingsKeySiteName() { return QStringLiteral("studyPush/siteName"); }
    static QString settingsKeyStudyName() { return QStringLiteral("studyPush/studyName"); }

Q_SIGNALS:
    void pushFinished(const sare::study::StudyPushResult &result);

private:
    void buildUi();
    void browse();
    void progressed(const study::StudyPushProgress &progress);
    void finished(const study::StudyPushResult &result);
    void showRefusal(const QString &text);
    void setRunning(bool running);
    // The study database as typed, checked; empty with *error when refused.
    QString checkedStudyDatabase(QString *error) const;

    QString m_siteDatabase;
    QString m_pushedBy;
    StudyPushJob *m_job = nullptr;
    bool m_closeWhenDone = false;

    QLineEdit *m_study = nullptr;
    QPushButton *m_browse = nullptr;
    QLineEdit *m_site = nullptr;
    QLineEdit *m_studyName = nullptr;
    QProgressBar *m_progress = nullptr;
    QLabel *m_stage = nullptr;
    QPlainTextEdit *m_log = nullptr;
    QLabel *m_result = nullptr;
    QPushButton *m_push = nullptr;
    QPushButton *m_cancel = nullptr;
    QPushButton *m_close = nullptr;
};

} // namespace sare::ui
