#pragma once
// The Reports screen's what-if tab (docs/reports.md, "What-if preview"): for the opened stored
// session, one of its scenario runs' recordings (a combo) replayed with the recorded parameters
// (the trial's parameter set from the database, else what the recording states) against an edited
// set of the four assist parameters (WhatIfParameterFields), in the same WhatIfPreview as the
// Thresholds screen. The recording is read on the analysis pool the screen shares with the trial
// service (EDFlib refuses a file opened twice at once); an answer a later pick overtook is dropped.

#include "devices/replay/RecordedSession.h"

#include <QWidget>
#include <memory>

class QComboBox;
class QLabel;
class QThreadPool;

namespace sare::storage {
class StudioDatabase;
}

namespace sare::ui {

class WhatIfParameterFields;
class WhatIfPreview;

class StoredRecordingPreview : public QWidget {
    Q_OBJECT
public:
    explicit StoredRecordingPreview(storage::StudioDatabase &database, QWidget *parent = nullptr);

    void setReadPool(QThreadPool *pool) { m_pool = pool; }
    void setSession(qint64 sessionId); // 0: none
    int runCount() const;
    void setCurrentRun(qint64 runId);
    qint64 currentRun() const; // 0 when there is none
    QString recordingText() const;
    WhatIfPreview &preview() const { return *m_preview; }
    WhatIfParameterFields &fields() const { return *m_fields; }

Q_SIGNALS:
    void recordingLoaded(bool ok); // the picked run's recording is read (or why not is shown)

private:
    struct Loaded {
        std::shared_ptr<const replay::RecordedSession> session;
        QString error;
    };
    static Loaded read(const QString &path);
    void reload();
    void loadCurrent();
    void loaded(const Loaded &result, const QVariant &parameterSetId);

    storage::StudioDatabase &m_database;
    QThreadPool *m_pool = nullptr;
    qint64 m_session = 0;
    quint64 m_request = 0; // numbers each read; only the newest one's answer is used
    QComboBox *m_runs;
    QLabel *m_recording;
    WhatIfParameterFields *m_fields;
    WhatIfPreview *m_preview;
};

} // namespace sare::ui
