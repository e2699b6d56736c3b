#include "ui/report/StoredRecordingPreview.h"

#include "core/control/ParameterSetJson.h"
#include "core/storage/StudioDatabase.h"
#include "core/storage/TrialStore.h"
#include "core/trialdb/ExternalEmg.h"
#include "core/trialdb/TrialRegistration.h"
#include "devices/replay/RecordedSessionFile.h"
#include "ui/preview/WhatIfPreview.h"
#include "ui/report/WhatIfParameterFields.h"

#include <QComboBox>
#include <QFutureWatcher>
#include <QHBoxLayout>
#include <QLabel>
#include <QThreadPool>
#include <QVBoxLayout>
#include <QtConcurrent/QtConcurrentRun>

namespace sare::ui {

namespace {
constexpr int kPathRole = Qt::UserRole + 1;
constexpr int kParameterSetRole = Qt::UserRole + 2;
} // namespace

StoredRecordingPreview::StoredRecordingPreview(storage::StudioDatabase &database, QWidget *parent)
    : QWidget(parent), m_database(database), m_runs(new QComboBox(this)), m_recording(new QLabel(this)),
      m_fields(new WhatIfParameterFields(this)), m_preview(new WhatIfPreview(this))
{
    setObjectName(QStringLiteral("storedRecordingPreview"));
    m_runs->setObjectName(QStringLiteral("whatIfRunCombo"));
    m_runs->setSizeAdjustPolicy(QComboBox::AdjustToContents);
    m_recording->setObjectName(QStringLiteral("whatIfRecording"));
    m_recording->setWordWrap(true);
    m_recording->setTextInteractionFlags(Qt::TextSelectableByMouse);
    m_preview->setSetNames(tr("recorded"), tr("edited"));
    auto *runRow = new QHBoxLayout;
    auto *runLabel = new QLabel(tr("&Run:"), this);
    runLabel->setBuddy(m_runs);
    runRow->addWidget(runLabel);
    runRow->addWidget(m_runs);
    runRow->addWidget(m_recording, 1);
    auto *layout = new QVBoxLayout(this);
    layout->addLayout(runRow);
    layout->addWidget(m_fields);
    layout->addWidget(m_preview, 1);
    connect(m_runs, &QComboBox::activated, this, &StoredRecordingPreview::loadCurrent);
    connect(m_fields, &WhatIfParameterFields::editedChanged, this,
            [this](const control::ParameterValues &edited) {
                m_preview->setParameters(m_fields->recorded(), edited);
            });
    reload();
}

void StoredRecordingPreview::setSession(qint64 sessionId)
{
    const bool same = sessionId == m_session;
    m_session = sessionId;
    const qint64 keep = same ? currentRun() : 0;
    reload();
    if (const int i = m_runs->findData(keep); i >= 0)
        m_runs->setCurrentIndex(i); // activated() only follows the user's pick: no read yet
    loadCurrent();
}

int StoredRecordingPreview::runCount() const
{
    return m_runs->itemData(0).toLongLong() == 0 ? 0 : m_runs->count();
}

void StoredRecordingPreview::setCurrentRun(qint64 runId)
{
    if (const int i = m_runs->findData(runId); i >= 0 && i != m_runs->currentIndex()) {
        m_runs->setCurrentIndex(i);
        loadCurrent();
    }
}

qint64 StoredRecordingPreview::currentRun() const
{
    return m_runs->currentData().toLongLong();
}

QString StoredRecordingPreview::recordingText() const
{
    return m_recording->text();
}

void StoredRecordingPreview::reload()
{
    const QSignalBlocker quiet(m_runs);
    m_runs->clear();
    const storage::TrialStore store(m_database);
    if (m_session != 0)
        for (const storage::StoredTrial &t : store.trials(m_session))
            for (const storage::StoredScenarioRun &run : trialdb::countingRuns(store, t)) {
                const auto suit = trialdb::suitRecordingOf(store, run);
                const QString path = suit ? suit->path : run.recording;
                if (path.isEmpty())
                    continue;
                m_runs->addItem(tr("%1 · %2, attempt %3").arg(t.subject, run.scenario).arg(run.attempt),
                                run.id);
                m_runs->setItemData(m_runs->count() - 1, path, kPathRole);
                m_runs->setItemData(m_runs->count() - 1,
                                    t.parameterSetId ? QVariant(*t.parameterSetId) : QVariant(),
                                    kParameterSetRole);
            }
    const bool any = m_runs->count() > 0;
    if (!any)
        m_runs->addItem(m_session ? tr("no scenario run with a recording") : tr("open a session first"), 0);
    m_runs->setEnabled(any);
}

StoredRecordingPreview::Loaded StoredRecordingPreview::read(const QString &path)
{
    Loaded out;
    try {
        out.session = std::make_shared<const replay::RecordedSession>(replay::readRecordedSession(path));
    } catch (const replay::ReplayInputError &e) {
        out.error = e.message();
    } catch (const std::exception &e) {
        out.error = QStringLiteral("%1: %2").arg(path, QString::fromUtf8(e.what()));
    }
    return out;
}

void StoredRecordingPreview::loadCurrent()
{
    const quint64 request = ++m_request;
    const QString path = m_runs->currentData(kPathRole).toString();
    const QVariant setId = m_runs->currentData(kParameterSetRole);
    if (path.isEmpty()) {
        m_recording->clear();
        m_preview->setRecording(nullptr, 0.0, tr("Open a stored session with a recorded run to preview it."));
        return;
    }
    m_recording->setText(tr("Reading %1…").arg(path));
    auto *watcher = new QFutureWatcher<Loaded>(this);
    connect(watcher, &QFutureWatcher<Loaded>::finished, this, [this, watcher, request, setId] {
        watcher->deleteLater();
        if (request == m_request) // not overtaken by another pick
            loaded(watcher->future().result(), setId);
    });
    QThreadPool *pool = m_pool ? m_pool : QThreadPool::globalInstance();
    watcher->setFuture(QtConcurrent::run(pool, &StoredRecordingPreview::read, path));
}

void StoredRecordingPreview::loaded(const Loaded &result, const QVariant &parameterSetId)
{
    if (!result.session) {
        m_recording->setText(result.error);
        m_recording->setStyleSheet(QStringLiteral("color: #c62828;"));
        m_preview->setRecording(nullptr, 0.0, tr("Nothing to preview: the recording cannot be read."));
        Q_EMIT recordingLoaded(false);
        return;
    }
    m_recording->setStyleSheet(QString());
    const replay::RecordedSession &s = *result.session;
    // The recorded set: every parameter's default, what the file states, then the trial's own
    // parameter set from the database (what the trial was run with, docs/trials.md).
    const control::ControllerParameters metadata = control::ControllerParameters::loadBuiltIn();
    control::ParameterValues recorded = metadata.defaults();
    for (auto it = s.parameters.begin(); it != s.parameters.end(); ++it)
        recorded[it.key()] = it.value();
    QString source = s.parametersSource;
    if (parameterSetId.isValid())
        if (const auto row = m_database.parameterSet(parameterSetId.toLongLong())) {
            QString error;
            if (const auto set = control::parseParameterSetJson(row->json, metadata, &error)) {
                for (auto it = set->values.begin(); it != set->values.end(); ++it)
                    recorded[it.key()] = it.value();
                source = tr("the trial's parameter set \"%1\"").arg(set->name);
            } else {
                source += tr(" (the trial's parameter set %1 cannot be read: %2)").arg(row->id).arg(error);
            }
        }
    m_recording->setText(
        tr("%1 (%2), %3 s; recorded parameters: %4")
            .arg(s.path, s.kind)
            .arg(s.pressure.empty() ? 0.0 : double(s.pressure.back().timeUs) / 1e6, 0, 'f', 1)
            .arg(source));
    m_fields->setRecorded(recorded, control::SubjectContext{s.baselinePressureKpa});
    m_preview->setRecording(result.session, 0.0);
    m_preview->setParameters(recorded, m_fields->error().isEmpty() ? m_fields->edited() : recorded);
    Q_EMIT recordingLoaded(true);
}

} // namespace sare::ui
