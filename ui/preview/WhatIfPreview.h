#pragma once
// The what-if preview (issue 21; docs/replay.md): a recording replayed through two parameter sets,
// the last N lifts of it drawn (WhatIfPlot) and tabulated (WhatIfLiftTable). Used by the
// Thresholds screen (live history, active against staged) and the Reports screen (a stored run,
// recorded against edited). Recomputed 150 ms after the last change of the recording, the sets or
// N, on a pool thread (QtConcurrent, a QFutureWatcher per run); an answer that a later change
// overtook is dropped, so what is shown is always the newest request's.

#include "ui/preview/WhatIfComputation.h"

#include <QTimer>
#include <QWidget>
#include <memory>

class QLabel;
class QSpinBox;
class QSplitter;

namespace sare::ui {

class WhatIfPlot;
class WhatIfLiftTable;

class WhatIfPreview : public QWidget {
    Q_OBJECT
public:
    static constexpr int kDebounceMs = 150;
    explicit WhatIfPreview(QWidget *parent = nullptr);

    int liftsShown() const;
    void setLiftsShown(int lifts);
    // What to replay (null: nothing yet, and `emptyText` says why in words) and the time shown for
    // its zero. The session is shared with the pool thread and never changed after this call.
    void setRecording(std::shared_ptr<const replay::RecordedSession> session, double offsetS,
                      const QString &emptyText = {});
    // The two sets compared, named as the status line and the legend call them.
    void setParameters(const control::ParameterValues &reference, const control::ParameterValues &changed);
    void setSetNames(const QString &reference, const QString &changed);

    const WhatIfOutcome &outcome() const { return m_outcome; }
    QString statusText() const;
    bool isPending() const; // a change not yet answered
    WhatIfPlot *plot() const { return m_plot; }
    WhatIfLiftTable *table() const { return m_table; }

Q_SIGNALS:
    void liftsShownChanged(int lifts);
    void outcomeShown(); // a new outcome (or the empty text) is on screen

private:
    void schedule();
    void start();
    void show(const WhatIfOutcome &outcome);
    void say(const QString &text, bool isError);

    QLabel *m_status;
    QSpinBox *m_lifts;
    QSplitter *m_split;
    WhatIfPlot *m_plot;
    WhatIfLiftTable *m_table;
    QTimer m_debounce;
    std::shared_ptr<const replay::RecordedSession> m_session;
    double m_offsetS = 0.0;
    QString m_emptyText;
    control::ParameterValues m_reference, m_changed;
    QString m_referenceName, m_changedName;
    WhatIfOutcome m_outcome;
    quint64 m_requested = 0; // numbers each replay; only the newest one's answer is shown
    quint64 m_shown = 0;
};

} // namespace sare::ui
