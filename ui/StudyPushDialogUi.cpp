// StudyPushDialog's widgets and their connections (split from StudyPushDialog.cpp by size).
#include "ui/StudyPushDialog.h"

#include <QDialogButtonBox>
#include <QFontDatabase>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QPlainTextEdit>
#include <QProgressBar>
#include <QPushButton>
#include <QVBoxLayout>

namespace sare::ui {

void StudyPushDialog::buildUi()
{
    auto *layout = new QVBoxLayout(this);
    auto *intro =
        new QLabel(tr("Sends this site's audit trail, workers, fittings, parameter sets and finished "
                      "sessions with their recordings to the study's database. Pushing again sends "
                      "only what changed; a session still running is sent once it has finished."),
                   this);
    intro->setWordWrap(true);
    layout->addWidget(intro);

    auto *form = new QFormLayout;
    auto *site = new QLabel(m_siteDatabase.toHtmlEscaped(), this);
    site->setObjectName(QStringLiteral("siteDatabaseLabel"));
    site->setTextInteractionFlags(Qt::TextSelectableByMouse);
    site->setWordWrap(true);
    form->addRow(tr("This site's database:"), site);

    m_study = new QLineEdit(this);
    m_study->setObjectName(QStringLiteral("studyDatabaseEdit"));
    m_study->setPlaceholderText(tr("postgresql://user@host/dbname, or a study database file"));
    m_study->setToolTip(
        tr("The study's database: a PostgreSQL server as postgresql://USER@HOST/DBNAME, or a study "
           "database file.\nThe password never goes in the URL: put it in ~/.pgpass (mode 0600) "
           "or the PGPASSWORD environment variable."));
    m_browse = new QPushButton(tr("&Browse…"), this);
    m_browse->setObjectName(QStringLiteral("browseButton"));
    m_browse->setAutoDefault(false);
    auto *studyRow = new QHBoxLayout;
    studyRow->addWidget(m_study, 1);
    studyRow->addWidget(m_browse);
    auto *studyLabel = new QLabel(tr("&Study database:"), this);
    studyLabel->setBuddy(m_study); // a row of a layout has no buddy of its own: Alt+S needs one
    form->addRow(studyLabel, studyRow);

    m_site = new QLineEdit(this);
    m_site->setObjectName(QStringLiteral("siteNameEdit"));
    m_site->setPlaceholderText(tr("this site's name in the study: needed on the first push, fixed by it"));
    form->addRow(tr("Site &name:"), m_site);
    m_studyName = new QLineEdit(this);
    m_studyName->setObjectName(QStringLiteral("studyNameEdit"));
    m_studyName->setPlaceholderText(tr("empty: the study database's only study"));
    form->addRow(tr("S&tudy:"), m_studyName);
    layout->addLayout(form);

    m_progress = new QProgressBar(this);
    m_progress->setObjectName(QStringLiteral("pushProgress"));
    m_progress->setRange(0, 1);
    m_progress->setValue(0);
    m_progress->setFormat(tr("sessions: %v of %m"));
    m_progress->setTextVisible(false);
    m_progress->hide(); // until a push starts
    layout->addWidget(m_progress);
    m_stage = new QLabel(tr("Not pushed yet."), this);
    m_stage->setObjectName(QStringLiteral("stageLabel"));
    m_stage->setWordWrap(true);
    layout->addWidget(m_stage);

    m_log = new QPlainTextEdit(this);
    m_log->setObjectName(QStringLiteral("pushLog"));
    m_log->setReadOnly(true);
    m_log->setMaximumBlockCount(20000); // a push of thousands of sessions keeps its last lines
    m_log->setFont(QFontDatabase::systemFont(QFontDatabase::FixedFont));
    m_log->setPlaceholderText(tr("The push's progress, line by line."));
    layout->addWidget(m_log, 1);

    m_result = new QLabel(this);
    m_result->setObjectName(QStringLiteral("resultLabel"));
    m_result->setWordWrap(true);
    m_result->setTextInteractionFlags(Qt::TextSelectableByMouse);
    m_result->hide();
    layout->addWidget(m_result);

    // The dialog's own note, so the filter leaves these buttons' mnemonics as they are.
    auto *escape =
        new QLabel(tr("Esc is the suit's E-stop, in this window too: it does not close it. Cancel (Alt+C) "
                      "stops the push before its next session; Close (Alt+L) closes this window."),
                   this);
    escape->setObjectName(QStringLiteral("escapeNote"));
    escape->setWordWrap(true);
    layout->addWidget(escape);

    auto *buttons = new QDialogButtonBox(this);
    m_push = buttons->addButton(tr("&Push"), QDialogButtonBox::ActionRole);
    m_push->setObjectName(QStringLiteral("pushButton"));
    m_push->setDefault(true);
    m_cancel = buttons->addButton(tr("&Cancel"), QDialogButtonBox::ActionRole);
    m_cancel->setObjectName(QStringLiteral("cancelButton"));
    m_cancel->setAutoDefault(false);
    m_cancel->setToolTip(tr("Stops the push before its next session; what was pushed stays pushed"));
    m_close = buttons->addButton(tr("C&lose"), QDialogButtonBox::RejectRole);
    m_close->setObjectName(QStringLiteral("closeButton"));
    m_close->setAutoDefault(false);
    layout->addWidget(buttons);

    connect(m_push, &QPushButton::clicked, this, &StudyPushDialog::push);
    connect(m_cancel, &QPushButton::clicked, this, &StudyPushDialog::cancelPush);
    connect(buttons, &QDialogButtonBox::rejected, this, &StudyPushDialog::reject);
    connect(m_browse, &QPushButton::clicked, this, &StudyPushDialog::browse);
    resize(720, 520);
}

} // namespace sare::ui
