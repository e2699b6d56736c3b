#pragma once
// Feeds the Thresholds screen's what-if preview (docs/replay.md): the parameters the controller
// holds against the proposed set (active with the staged edits) as the operator types and stages,
// and the live history's last N lifts as a recording (LiveHistorySession), cut again when a lift
// has completed since the last cut, N changed or the active values changed. The history is
// scanned at most once per second of its time: the cut is cheap, not free, over 15 minutes.

#include "ui/preview/LiveHistorySession.h"

#include <QObject>

namespace sare::ui {

class LiveHistory;
class ParameterEditor;
class WhatIfPreview;

class ThresholdsPreviewFeed : public QObject {
    Q_OBJECT
public:
    ThresholdsPreviewFeed(ParameterEditor &editor, WhatIfPreview &preview, QObject *parent = nullptr);

    void setLiveHistory(LiveHistory *history);
    // Cuts the history again now (the throttle's and the unchanged-lifts' shortcut skipped).
    void refreshRecording();

private:
    void onEditorChanged();
    void onAppended();
    void cut(bool always);

    ParameterEditor &m_editor;
    WhatIfPreview &m_preview;
    LiveHistory *m_history = nullptr;
    double m_lastScanS = -1.0;
    // What the shown cut was made from: the same again needs no replay.
    int m_cutLifts = -1;
    double m_cutLastLiftEndS = -1.0;
    int m_cutAsked = -1;
    control::ParameterValues m_cutActive;
};

} // namespace sare::ui
