#include "ui/screens/ReportsScreen.h"

#include "core/report/PooledTrialResultWriters.h"
#include "core/report/TrialResultCsv.h"
#include "core/report/TrialResultJson.h"
#include "core/trialdb/SessionProvenance.h"
#include "ui/report/EfficiencyBarPlot.h"
#include "ui/report/EfficiencyReportPdf.h"
#include "ui/report/FatiguePanel.h"
#include "ui/report/LiftDetailPanel.h"
#include "ui/report/ReportTableModel.h"
#include "ui/report/StoredLiftExclusionPanel.h"
#include "ui/report/StoredRecordingPreview.h"
#include "ui/report/StoredRunEmgPanel.h"
#include "ui/report/StoredSessionPicker.h"

#include "core/storage/StudioDatabase.h"
#include "core/storage/TrialStore.h"

#include <QCoreApplication>
#include <QDir>
#include <QFile>
#include <QFileDialog>
#include <QFileInfo>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QJsonDocument>
#include <QLabel>
#include <QProgressBar>
#include <QPushButton>
#include <QSaveFile>
#include <QTabWidget>
#include <QTableView>
#include <QVBoxLayout>

#include <stdexcept>

namespace sare::ui {

ReportsScreen::ReportsScreen(QWidget *parent) : QWidget(parent)
{
    m_pool.setMaxThreadCount(1);
    setObjectName(QStringLiteral("reportsScreen"));
    auto *layout = new QVBoxLayout(this);
    auto *top = new QHBoxLayout;
    auto *open = new QPushButton(tr("Open results…"), this);
    open->setObjectName(QStringLiteral("reportsOpenButton"));
    m_sourceLabel = new QLabel(tr("No results open"), this);
    m_sourceLabel->setObjectName(QStringLiteral("reportsSourceLabel"));
    m_sourceLabel->setTextInteractionFlags(Qt::TextSelectableByMouse);
    m_exportPdf = new QPushButton(tr("Export PDF…"), this);
    m_exportPdf->setObjectName(QStringLiteral("reportsExportPdfButton"));
    m_exportCsv = new QPushButton(tr("Export CSV…"), this);
    m_exportCsv->setObjectName(QStringLiteral("reportsExportCsvButton"));
    m_exportJson = new QPushButton(tr("Export JSON…"), this);
    m_exportJson->setObjectName(QStringLiteral("reportsExportJsonButton"));
    top->addWidget(open);
    top->addWidget(m_sourceLabel, 1);
    for (QPushButton *b : {m_exportPdf, m_exportCsv, m_exportJson}) {
        b->setEnabled(false);
        top->addWidget(b);
    }
    layout->addLayout(top);
    m_status = new QLabel(
        tr("Open a trial's results.json, or the directory that \"sare trial run\" wrote, to see its "
           "assist efficiency."),
        this);
    m_status->setObjectName(QStringLiteral("reportsStatus"));
    m_status->setWordWrap(true);
    layout->addWidget(m_status);
    m_busy = new QWidget(this);
    m_busy->setObjectName(QStringLiteral("reportsBusy"));
    auto *busyRow = new QHBoxLayout(m_busy);
    busyRow->setContentsMargins(0, 0, 0, 0);
    m_busyText = new QLabel(m_busy);
    m_progress = new QProgressBar(m_busy);
    m_progress->setObjectName(QStringLiteral("reportsProgress"));
    m_progress->setRange(0, 0); // the analysis says nothing of how far it is: a busy bar
    auto *cancel = new QPushButton(tr("&Cancel"), m_busy);
    cancel->setObjectName(QStringLiteral("reportsCancelButton"));
    connect(cancel, &QPushButton::clicked, this, &ReportsScreen::cancelAnalysis);
    busyRow->addWidget(m_busyText);
    busyRow->addWidget(m_progress, 1);
    busyRow->addWidget(cancel);
    m_busy->setVisible(false);
    layout->addWidget(m_busy);

    m_group = new ReportTableModel(this);
    m_subjects = new ReportTableModel(this);
    m_scenarios = new ReportTableModel(this);
    m_exclusions = new ReportTableModel(this);
    m_settings = new ReportTableModel(this);
    m_sampleSize = new ReportTableModel(this);
    m_sham = new ReportTableModel(this);
    m_plot = new EfficiencyBarPlot(this);
    m_plot->setMinimumHeight(220);
    m_tabs = new QTabWidget(this);
    m_tabs->setObjectName(QStringLiteral("reportsTabs"));
    QLabel *note = nullptr;
    m_tabs->addTab(tablePage(m_group, QStringLiteral("reportsGroupTable"), &note, m_plot), tr("Efficiency"));
    m_notes.append(note);
    m_tabs->addTab(tablePage(m_subjects, QStringLiteral("reportsSubjectTable"), &note), tr("Subjects"));
    m_notes.append(note);
    m_tabs->addTab(tablePage(m_scenarios, QStringLiteral("reportsScenarioTable"), &note), tr("Scenarios"));
    m_notes.append(note);
    m_tabs->addTab(tablePage(m_exclusions, QStringLiteral("reportsExclusionTable"), &note), tr("Exclusions"));
    m_notes.append(note);
    m_liftDetail = new LiftDetailPanel(this);
    m_tabs->addTab(m_liftDetail, tr("Lift phases"));
    m_fatigue = new FatiguePanel(this); // docs/reports.md, "Fatigue"
    m_tabs->addTab(m_fatigue, tr("Fatigue"));
    m_tabs->addTab(tablePage(m_settings, QStringLiteral("reportsSettingsTable"), &note), tr("Settings"));
    m_notes.append(note);
    m_tabs->addTab(tablePage(m_sampleSize, QStringLiteral("reportsSampleSizeTable"), &note),
                   tr("Sample size"));
    m_notes.append(note);
    // Two-line cells (this trial over the paper): rows as tall as their lines.
    m_sampleSizeView = m_tabs->widget(m_tabs->count() - 1)->findChild<QTableView *>();
    m_sampleSizeView->verticalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
    // Shown only for a trial with sham runs (docs/reports.md, "Sham control").
    m_shamTab =
        m_tabs->addTab(tablePage(m_sham, QStringLiteral("reportsShamTable"), &note), tr("Sham control"));
    m_notes.append(note);
    m_tabs->setTabVisible(m_shamTab, false);
    setupStudyReport(top); // ReportsScreenStudy.cpp
    layout->addWidget(m_tabs, 1);
    m_tabs->setVisible(false); // empty tables and an empty chart until results are open
    layout->addStretch(0);

    connect(open, &QPushButton::clicked, this, [this] {
        const QString path = QFileDialog::getOpenFileName(this, tr("Open trial results"), m_source,
                                                          tr("Trial results (results.json *.json)"));
        if (!path.isEmpty())
            openResults(path);
    });
    connect(m_exportPdf, &QPushButton::clicked, this, [this] {
        exportWithDialog(tr("PDF (*.pdf)"), QStringLiteral("pdf"), &ReportsScreen::exportPdf);
    });
    connect(m_exportCsv, &QPushButton::clicked, this, [this] {
        exportWithDialog(tr("CSV (*.csv)"), QStringLiteral("csv"), &ReportsScreen::exportCsv);
    });
    connect(m_exportJson, &QPushButton::clicked, this, [this] {
        exportWithDialog(tr("JSON (*.json)"), QStringLiteral("json"), &ReportsScreen::exportJson);
    });
}

void ReportsScreen::setAnalysisPool(QThreadPool *pool)
{
    m_analysisPool = pool ? pool : &m_pool;
    if (m_whatIf)
        m_whatIf->setReadPool(m_analysisPool); // its recordings are read where the reports read them
}

QWidget *ReportsScreen::tablePage(ReportTableModel *model, const QString &name, QLabel **note, QWidget *below)
{
    auto *page = new QWidget(this);
    auto *layout = new QVBoxLayout(page);
    auto *view = new QTableView(page);
    view->setObjectName(name);
    view->setModel(model);
    view->verticalHeader()->hide();
    view->setAlternatingRowColors(true);
    view->setSelectionBehavior(QAbstractItemView::SelectRows);
    view->setWordWrap(true);
    view->horizontalHeader()->setSectionResizeMode(QHeaderView::Stretch);
    view->horizontalHeader()->setMinimumSectionSize(60);
    *note = new QLabel(page);
    (*note)->setWordWrap(true);
    (*note)->setObjectName(name + QStringLiteral("Note"));
    layout->addWidget(view, below ? 0 : 1);
    layout->addWidget(*note);
    if (below) {
        // The table only as tall as its rows (fitTableHeight), the chart takes the rest.
        view->setVerticalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
        m_compactTable = view;
        layout->addWidget(below, 1);
    }
    return page;
}

void ReportsScreen::setDatabase(storage::StudioDatabase *database, const QString &operatorName)
{
    m_database = database;
    delete m_picker;
    delete m_runEmg;
    m_picker = nullptr;
    m_runEmg = nullptr;
    if (m_whatIfTab >= 0)
        m_tabs->removeTab(m_whatIfTab);
    delete m_whatIf;
    m_whatIf = nullptr;
    m_whatIfTab = -1;
    if (!database)
        return;
    delete m_liftExclusion;
    m_liftExclusion = nullptr;
    // Shown with a stored session only: a results file names no recording to replay.
    m_whatIf = new StoredRecordingPreview(*database, this);
    m_whatIf->setReadPool(m_analysisPool);
    m_whatIfTab = m_tabs->addTab(m_whatIf, tr("What-if"));
    m_tabs->setTabVisible(m_whatIfTab, false);
    m_picker = new StoredSessionPicker(*database, this);
    m_runEmg = new StoredRunEmgPanel(*database, operatorName, this);
    m_liftExclusion = new StoredLiftExclusionPanel(*database, operatorName, this);
    static_cast<QVBoxLayout *>(layout())->insertWidget(1, m_picker);
    static_cast<QVBoxLayout *>(layout())->insertWidget(2, m_runEmg);
    static_cast<QVBoxLayout *>(layout())->insertWidget(3, m_liftExclusion);
    // The exclusion is stored; the result is built and stored again from the recordings.
    connect(m_liftExclusion, &StoredLiftExclusionPanel::excluded, this,
            [this](qint64 session) { startAnalysis(session, true); });
    connect(m_liftExclusion, &StoredLiftExclusionPanel::failed, this, &ReportsScreen::fail);
    connect(m_picker, &StoredSessionPicker::openRequested, this, &ReportsScreen::openStoredSession);
    // The report measures what was just attached.
    connect(m_runEmg, &StoredRunEmgPanel::attached, this,
            [this](qint64 session) { openStoredSession(session); });
}

bool ReportsScreen::openResults(const QString &path)
{
    QString file = path;
    if (QFileInfo(file).isDir())
        file = QDir(file).filePath(QStringLiteral("results.json"));
    QFile in(file);
    if (!in.open(QIODevice::ReadOnly)) {
        fail(tr("Cannot read %1: %2").arg(file, in.errorString()));
        return false;
    }
    QJsonParseError error;
    const QJsonDocument doc = QJsonDocument::fromJson(in.readAll(), &error);
    if (error.error != QJsonParseError::NoError || !doc.isObject()) {
        fail(tr("%1 is not JSON (%2 at byte %3).").arg(file, error.errorString()).arg(error.offset));
        return false;
    }
    if (doc.object().value(QStringLiteral("format")).toString() != QLatin1String("sare-trial-result")) {
        fail(tr("%1 is not a trial result (format \"sare-trial-result\").").arg(file));
        return false;
    }
    try {
        const report::TrialResult result = report::trialResultFromJson(doc.object());
        m_source = QFileInfo(file).absoluteFilePath();
        m_exportDir.clear();
        m_storedSession = 0;
        if (m_whatIfTab >= 0)
            m_tabs->setTabVisible(m_whatIfTab, false);
        showResult(result);
        return true;
    } catch (const std::invalid_argument &e) {
        fail(tr("%1: %2").arg(file, QString::fromUtf8(e.what())));
        return false;
    }
}

void ReportsScreen::showResult(const report::TrialResult &result)
{
    using report::ReportText;
    m_result = result;
    m_studyReport.reset(); // showStudyReport sets it again after this
    m_tabs->setTabVisible(m_sitesTab, false);
    m_lastError.clear();
    m_tabs->setVisible(true);
    m_sourceLabel->setText(m_source);
    const QList<report::ReportTable> tables{
        ReportText::groupTable(result),    ReportText::subjectTable(result),
        ReportText::scenarioTable(result), ReportText::exclusionTable(result),
        ReportText::settingsTable(result), ReportText::sampleSizeTable(result),
        ReportText::shamTable(result)};
    const QList<ReportTableModel *> models{m_group,    m_subjects,   m_scenarios, m_exclusions,
                                           m_settings, m_sampleSize, m_sham};
    for (int i = 0; i < models.size(); ++i) {
        models[i]->setTable(tables[i]);
        m_notes[i]->setText(tables[i].title + QStringLiteral(". ") + tables[i].note);
    }
    m_tabs->setTabVisible(m_shamTab, m_sham->rowCount() > 0);
    m_tabs->setTabText(3, tr("Exclusions (%1)").arg(result.exclusions.size()));
    {
        // The sample size line's column takes the width the two short columns leave (set once the
        // columns exist: a missing section has no mode).
        QHeaderView *header = m_sampleSizeView->horizontalHeader();
        header->setSectionResizeMode(0, QHeaderView::ResizeToContents);
        header->setSectionResizeMode(1, QHeaderView::ResizeToContents);
    }
    m_liftDetail->setResult(result);
    m_fatigue->setResult(result);
    m_compactTable->resizeRowsToContents();
    m_compactTable->setFixedHeight(m_compactTable->horizontalHeader()->sizeHint().height() +
                                   m_compactTable->verticalHeader()->length() +
                                   2 * m_compactTable->frameWidth());
    const int group = result.group ? int(result.group->subjects.size()) : 0;
    m_plot->setBars(report::efficiencyBars(result), group);
    int lifts = 0, included = 0;
    for (const report::SubjectResult &s : result.subjects)
        for (const report::ScenarioResult &r : s.scenarios) {
            lifts += int(r.lifts.size());
            included += r.includedLifts;
        }
    m_status->setStyleSheet(QString());
    m_status->setText(tr("Protocol %1 · %2, %3 in the group statistics · %4 of %5 lifts included · "
                         "normalisation %6")
                          .arg(result.protocol)
                          .arg(result.subjects.size() == 1 ? tr("1 subject")
                                                           : tr("%1 subjects").arg(result.subjects.size()))
                          .arg(group)
                          .arg(included)
                          .arg(lifts)
                          .arg(ReportText::normalisationName(result.normalisation)));
    for (QPushButton *b : {m_exportPdf, m_exportCsv, m_exportJson})
        b->setEnabled(true);
}

void ReportsScreen::fail(const QString &message)
{
    m_lastError = message;
    if (m_result)
        m_lastError += QLatin1Char(' ') + tr("Still showing %1.").arg(m_source);
    m_status->setStyleSheet(QStringLiteral("color: #b00020; font-weight: bold;"));
    m_status->setText(m_lastError);
}

QString ReportsScreen::writeAtomically(const QString &path, const QByteArray &bytes)
{
    if (!m_result)
        return tr("No results are open.");
    if (QFileInfo(path).absoluteFilePath() == m_source ||
        (QFileInfo::exists(path) &&
         QFileInfo(path).canonicalFilePath() == QFileInfo(m_source).canonicalFilePath()))
        return tr("%1 is the results file shown: choose another name.").arg(path);
    QSaveFile out(path);
    if (!out.open(QIODevice::WriteOnly) || out.write(bytes) != bytes.size() || !out.commit())
        return tr("Cannot write %1: %2").arg(path, out.errorString());
    return {};
}

QString ReportsScreen::exportPdf(const QString &path)
{
    if (!m_result)
        return tr("No results are open.");
    report::ReportContext context;
    context.softwareVersion = QCoreApplication::applicationVersion().isEmpty()
                                  ? QStringLiteral(SARE_VERSION)
                                  : QCoreApplication::applicationVersion();
    context.source = m_source;
    // A stored session's title block: trial date, operator, worker, parameter set, repeated runs.
    if (m_database && m_storedSession > 0)
        context.provenance = trialdb::sessionProvenance(*m_database, m_storedSession);
    context.pooled = m_studyReport ? &m_studyReport->pooled : nullptr; // site column, per-site table
    context.pooledSource = studyReportSource();
    return writeAtomically(path, report::renderEfficiencyReport(exportedResult(), context).pdf);
}

// A stored session's export carries the audit trail's head as the database holds it now, so a
// later truncation of the trail shows against the file (docs/architecture.md, "Audit trail"); a
// results.json opened from disk keeps the head it was written with.
report::TrialResult ReportsScreen::exportedResult() const
{
    report::TrialResult result = *m_result;
    if (m_database && m_storedSession > 0)
        result.auditHead = trialdb::currentAuditHeadMark(*m_database);
    return result;
}

QString ReportsScreen::exportCsv(const QString &path)
{
    if (m_studyReport)
        return writeAtomically(path, report::pooledToCsv(m_studyReport->pooled));
    return m_result ? writeAtomically(path, report::toCsv(*m_result)) : tr("No results are open.");
}

QString ReportsScreen::exportJson(const QString &path)
{
    if (m_studyReport)
        return writeAtomically(path, QJsonDocument(study::studyReportJson(*m_studyReport)).toJson());
    return m_result ? writeAtomically(path, QJsonDocument(report::toJson(exportedResult())).toJson())
                    : tr("No results are open.");
}

void ReportsScreen::exportWithDialog(const QString &filter, const QString &suffix,
                                     QString (ReportsScreen::*write)(const QString &))
{
    const QDir dir = m_exportDir.isEmpty() ? QFileInfo(m_source).dir() : QDir(m_exportDir);
    const QString start = dir.filePath(QStringLiteral("report.") + suffix);
    QString path = QFileDialog::getSaveFileName(this, tr("Export the report"), start, filter);
    if (path.isEmpty())
        return;
    if (QFileInfo(path).suffix().isEmpty())
        path += QLatin1Char('.') + suffix;
    const QString error = (this->*write)(path);
    if (error.isEmpty()) {
        m_status->setStyleSheet(QString());
        m_status->setText(tr("Exported %1").arg(path));
    } else {
        fail(error);
    }
}

} // namespace sare::ui
