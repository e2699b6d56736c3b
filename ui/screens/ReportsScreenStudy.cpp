// ReportsScreen's pooled study report (docs/reports.md, "Pooled reports"): Open study report…
// asks for the study database, the study and its sites (StudyReportDialog), then every session's
// stored result is read and pooled off the GUI thread (study::buildStudyReport on a connection of
// the pool thread's own: a server may take seconds), and the screen shows the pooled result with
// the site as the Subjects tab's first column and a Sites tab with the per-site breakdown.
#include "ui/screens/ReportsScreen.h"

#include "ui/report/PooledReportTables.h"
#include "ui/report/ReportTableModel.h"
#include "ui/report/StudyReportDialog.h"

#include "core/storage/StudioDatabase.h"

#include <QFutureWatcher>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QPushButton>
#include <QTabWidget>
#include <QTableView>
#include <QtConcurrent>

namespace sare::ui {

namespace {

struct StudyReportBuild {
    std::optional<study::StudyReport> report;
    QString error;
};

StudyReportBuild buildOnOwnConnection(const QString &database, const QString &studyName,
                                      const QStringList &sites)
{
    StudyReportBuild out;
    out.report = study::buildStudyReport(database, studyName, sites, &out.error);
    return out;
}

} // namespace

void ReportsScreen::setupStudyReport(QHBoxLayout *top)
{
    auto *open = new QPushButton(tr("Open study report…"), this);
    open->setObjectName(QStringLiteral("reportsOpenStudyButton"));
    open->setToolTip(tr("The report pooled across the sites of a multi-site study"));
    top->insertWidget(1, open);
    connect(open, &QPushButton::clicked, this, [this] {
        // The last study database asked for, else the studio's own (it may be a study file).
        StudyReportDialog dialog(
            !m_studyDatabase.isEmpty() || !m_database ? m_studyDatabase : m_database->path(), this);
        if (dialog.exec() == QDialog::Accepted)
            openStudyReport(dialog.database(), dialog.study(), dialog.sites());
    });
    m_siteModel = new ReportTableModel(this);
    QLabel *note = nullptr;
    // Last, so the tabs before keep their indices (Exclusions is renamed by its index).
    m_sitesTab =
        m_tabs->addTab(tablePage(m_siteModel, QStringLiteral("reportsSiteTable"), &note), tr("Sites"));
    m_siteNote = note;
    m_tabs->setTabVisible(m_sitesTab, false);
    // Two-line cells (mean ± SD over the CI): rows as tall as their lines; the site, sessions and
    // n as wide as they need, the E measures share the rest.
    auto *view = m_tabs->widget(m_sitesTab)->findChild<QTableView *>();
    view->verticalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
    m_siteView = view;
}

bool ReportsScreen::openStudyReport(const QString &database, const QString &studyName,
                                    const QStringList &sites)
{
    if (database.trimmed().isEmpty() || studyName.trimmed().isEmpty()) {
        fail(tr("A pooled report needs a study database and a study."));
        return false;
    }
    m_studyDatabase = database;
    const quint64 job = ++m_lastJob;
    m_job = job;
    m_cancelled.reset(); // nothing to stop: the answer is dropped on Cancel
    m_busyText->setText(tr("Pooling study %1's stored results…").arg(studyName));
    m_busy->setVisible(true);
    auto *watcher = new QFutureWatcher<StudyReportBuild>(this);
    connect(watcher, &QFutureWatcher<StudyReportBuild>::finished, this, [this, watcher, job] {
        watcher->deleteLater();
        if (job != m_job) // cancelled, or overtaken by a later build
            return;
        m_job = 0;
        m_busy->setVisible(false);
        StudyReportBuild built = watcher->future().result();
        if (!built.report) {
            fail(built.error);
            Q_EMIT studyReportOpened(false);
            return;
        }
        showStudyReport(std::move(*built.report));
        Q_EMIT studyReportOpened(true);
    });
    watcher->setFuture(QtConcurrent::run(&buildOnOwnConnection, database, studyName, sites));
    return true;
}

void ReportsScreen::showStudyReport(study::StudyReport built)
{
    const report::PooledTrialResult &pooled = built.pooled;
    m_source =
        tr("%1, study %2").arg(storage::databaseDisplayName(m_studyDatabase), built.sources.study.name);
    m_exportDir.clear();
    m_storedSession = 0;
    if (m_whatIfTab >= 0)
        m_tabs->setTabVisible(m_whatIfTab, false);
    showResult(pooled.pooled); // clears what a previous study report showed
    m_studyReport = std::move(built);
    const report::PooledTrialResult &shown = m_studyReport->pooled;
    const report::ReportTable subjects = report::PooledReportText::subjectTable(shown);
    m_subjects->setTable(subjects);
    const report::ReportTable sites = report::PooledReportText::siteTable(shown);
    m_siteModel->setTable(sites);
    for (int c = 0; c < 3; ++c) // set once the columns exist: a missing section has no mode
        m_siteView->horizontalHeader()->setSectionResizeMode(c, QHeaderView::ResizeToContents);
    m_tabs->setTabVisible(m_sitesTab, true);
    const QStringList skipped = studyReportSource().skippedSessions;
    m_siteNote->setText(sites.title + QStringLiteral(". ") + sites.note + QLatin1Char(' ') +
                        (skipped.isEmpty() ? tr("No session of the study was left out.")
                                           : tr("Left out: %1.").arg(skipped.join(QStringLiteral("; ")))));
    // One line, so the chart keeps its height: the study in place of the protocol (the pooled
    // protocols are in the PDF's title block), the sessions left out named in the Sites tab.
    m_status->setText(
        tr("Study %1 · %2 sessions of %3 sites pooled%4 · %5")
            .arg(m_studyReport->sources.study.name)
            .arg(shown.sessions.size())
            .arg(shown.sites.size())
            .arg(skipped.isEmpty() ? QString() : tr(", %1 left out (Sites tab)").arg(skipped.size()))
            .arg(m_status->text().section(QStringLiteral(" · "), 1)));
}

report::PooledReportSource ReportsScreen::studyReportSource() const
{
    if (!m_studyReport)
        return {};
    QStringList skipped;
    for (const study::SkippedStudySession &s : m_studyReport->sources.skipped)
        skipped << study::skippedSessionText(s);
    return {m_studyReport->sources.study.name, m_studyReport->sources.sites, skipped};
}

} // namespace sare::ui
