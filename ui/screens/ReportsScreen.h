#pragma once
// Screen "reports": opens a trial's results.json (or the trial's output
// directory), shows the report's tables (the same ReportText tables the PDF
// prints), the E bar chart and the fatigue figure, and exports the report as PDF, CSV or JSON.
// Exports are atomic (QSaveFile) and never replace the results file shown.
// With the studio database it lists the stored trial sessions and opens one,
// its result built from the recordings the database lists, on a worker thread
// (ReportsScreenAnalysis.cpp) with progress and Cancel: the GUI thread serves the
// E-stop. A stored run's lift is excluded here after the trial, with who, why and
// when, and the session's result is built and stored again. A multi-site study's report,
// pooled across its sites, opens here too, with the site column and a per-site breakdown.

#include "core/report/TrialResult.h"
#include "core/study/StudyReportSource.h"
#include "ui/report/PooledReportTables.h"

#include <QThreadPool>
#include <QWidget>

#include <atomic>
#include <memory>
#include <optional>

class QHBoxLayout;
class QLabel;
class QProgressBar;
class QPushButton;
class QTabWidget;
class QTableView;

namespace sare::storage {
class StudioDatabase;
}

namespace sare::ui {

class EfficiencyBarPlot;
class ReportTableModel;
class FatiguePanel;
class LiftDetailPanel;
class StoredLiftExclusionPanel;
class StoredRunEmgPanel;
struct StoredSessionBuild;
class StoredSessionPicker;
class StoredRecordingPreview;

class ReportsScreen : public QWidget {
    Q_OBJECT
public:
    explicit ReportsScreen(QWidget *parent = nullptr);

    static QString screenId() { return QStringLiteral("reports"); }

    // A results.json or a directory holding one. False (and the reason on the
    // screen and in lastError()) when it cannot be read; the shown result stays.
    bool openResults(const QString &path);
    // Lists the database's trial sessions (null: none, as before), and under them the opened
    // session's runs with Attach EMG… (operatorName is recorded with an attachment).
    void setDatabase(storage::StudioDatabase *database, const QString &operatorName = {});
    // Starts building a stored session's result from its recordings off the GUI thread; the stored
    // result is shown when they cannot be read (said so). storedSessionOpened() says how it went.
    // False (with the reason) only when it cannot start: no database, no such session.
    bool openStoredSession(qint64 sessionId);
    bool isAnalysing() const { return m_job != 0; }
    // Where results are built: one thread, shared with the trial service by app/studio, because
    // EDFlib refuses a recording opened twice at once; the screen's own when never set.
    void setAnalysisPool(QThreadPool *pool);
    void cancelAnalysis(); // the result being built is dropped; the shown one stays
    StoredSessionPicker *sessionPicker() const { return m_picker; }
    StoredRunEmgPanel *runEmgPanel() const { return m_runEmg; }
    StoredLiftExclusionPanel *liftExclusionPanel() const { return m_liftExclusion; }
    // The "What-if" tab: a stored run's recording replayed with edited parameters (null without a database).
    StoredRecordingPreview *whatIfPreview() const { return m_whatIf; }
    // The report pooled across a study's sites (ReportsScreenStudy.cpp), built off the GUI thread;
    // studyReportOpened() says how it went. False (with the reason) when it cannot start.
    bool openStudyReport(const QString &database, const QString &studyName, const QStringList &sites);
    const std::optional<study::StudyReport> &studyReport() const { return m_studyReport; }
    ReportTableModel *siteModel() const { return m_siteModel; } // the Sites tab: per-site breakdown
    int sitesTabIndex() const { return m_sitesTab; }
    // Each returns an error text, empty on success.
    QString exportPdf(const QString &path);
    QString exportCsv(const QString &path);
    QString exportJson(const QString &path);

    const std::optional<report::TrialResult> &result() const { return m_result; }
    QString lastError() const { return m_lastError; }
    ReportTableModel *groupModel() const { return m_group; }
    ReportTableModel *subjectModel() const { return m_subjects; }
    ReportTableModel *scenarioModel() const { return m_scenarios; }
    ReportTableModel *exclusionModel() const { return m_exclusions; }
    ReportTableModel *sampleSizeModel() const { return m_sampleSize; }
    ReportTableModel *shamModel() const { return m_sham; } // no rows without sham runs
    int shamTabIndex() const { return m_shamTab; }
    EfficiencyBarPlot *barPlot() const { return m_plot; }
    QTabWidget *tabs() const { return m_tabs; }
    LiftDetailPanel *liftDetail() const { return m_liftDetail; }
    FatiguePanel *fatigue() const { return m_fatigue; } // the "Fatigue" tab

Q_SIGNALS:
    // A stored session's result is shown (ok), or could not be had (lastError() says why).
    void storedSessionOpened(qint64 sessionId, bool ok);
    // A pooled study report is shown (ok), or could not be had (lastError() says why).
    void studyReportOpened(bool ok);

private:
    report::TrialResult exportedResult() const; // *m_result, stamped with the audit head
    // storeResult: analyse again and store the result as a new row (after an exclusion).
    void startAnalysis(qint64 sessionId, bool storeResult);
    void analysisDone(qint64 sessionId, const StoredSessionBuild &built);
    QWidget *tablePage(ReportTableModel *model, const QString &name, QLabel **note, QWidget *below = nullptr);
    QString writeAtomically(const QString &path, const QByteArray &bytes);
    void showResult(const report::TrialResult &result);
    void fail(const QString &message);
    void setupStudyReport(QHBoxLayout *top);
    void showStudyReport(study::StudyReport built);
    report::PooledReportSource studyReportSource() const;
    void exportWithDialog(const QString &filter, const QString &suffix,
                          QString (ReportsScreen::*write)(const QString &));

    std::optional<report::TrialResult> m_result;
    QString m_source;
    QString m_exportDir; // where exports are offered; the source's directory when empty
    storage::StudioDatabase *m_database = nullptr;
    qint64 m_storedSession = 0; // the stored session shown (its title block); 0 for a results file
    StoredSessionPicker *m_picker = nullptr;
    StoredRunEmgPanel *m_runEmg = nullptr;
    StoredLiftExclusionPanel *m_liftExclusion = nullptr;
    StoredRecordingPreview *m_whatIf = nullptr;
    int m_whatIfTab = -1;
    QWidget *m_busy = nullptr; // progress and Cancel while a result is built
    QProgressBar *m_progress = nullptr;
    QLabel *m_busyText = nullptr;
    // One build at a time: EDFlib refuses a file that is open already, so a cancelled build still
    // reading must finish before the next one opens the same recordings.
    QThreadPool m_pool;
    QThreadPool *m_analysisPool = &m_pool;
    std::shared_ptr<std::atomic_bool> m_cancelled; // the current build's; a queued one then never starts
    quint64 m_job = 0;                             // the build whose answer is awaited; 0 when none
    quint64 m_lastJob = 0; // numbers each build, so a cancelled one's answer is dropped
    QString m_lastError;
    QLabel *m_sourceLabel = nullptr;
    QLabel *m_status = nullptr;
    QPushButton *m_exportPdf = nullptr;
    QPushButton *m_exportCsv = nullptr;
    QPushButton *m_exportJson = nullptr;
    QTabWidget *m_tabs = nullptr;
    ReportTableModel *m_group = nullptr;
    ReportTableModel *m_subjects = nullptr;
    ReportTableModel *m_scenarios = nullptr;
    ReportTableModel *m_exclusions = nullptr;
    ReportTableModel *m_settings = nullptr;
    ReportTableModel *m_sampleSize = nullptr;
    QTableView *m_sampleSizeView = nullptr;
    ReportTableModel *m_sham = nullptr; // E_sham, its tab hidden without sham runs
    int m_shamTab = -1;
    LiftDetailPanel *m_liftDetail = nullptr; // the "Lift phases" tab
    FatiguePanel *m_fatigue = nullptr;       // the "Fatigue" tab
    QList<QLabel *> m_notes;                 // one per table page, in the order of the models
    EfficiencyBarPlot *m_plot = nullptr;
    QTableView *m_compactTable = nullptr;            // the group table above the chart
    std::optional<study::StudyReport> m_studyReport; // a pooled study report shown
    QString m_studyDatabase;                         // the last one asked for
    ReportTableModel *m_siteModel = nullptr;
    QLabel *m_siteNote = nullptr;
    QTableView *m_siteView = nullptr;
    int m_sitesTab = -1; // shown with a study report only
};

} // namespace sare::ui
