#pragma once
// Feeds the Thresholds screen's what-if preview (docs/replay.md): the parameters the controller
// holds against the proposed set (active with the staged edits, and the value being typed while
// it is one the operator may stage, before Enter),
// and the live history's last N lifts as a recording (LiveHistorySession), cut again when a lift
// has completed since the last cut, N changed or the active values changed. The history is
// scanned at most once per second of its time: the cut is cheap, not free, over 15 minutes.

#include "ui/preview/LiveHistorySession.h"

#include <QObject>
#include <optional>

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
    // The value in the table's editor as typed (none: not a value to stage, or the editor closed):
    // previewed over the proposed set until it is staged or dropped.
    void previewTyped(const QString &key, std::optional<double> value);

private:
    void onEditorChanged();
    void showSets();
    void onAppended();
    void cut(bool always);

    ParameterEditor &m_editor;
    WhatIfPreview &m_preview;
    LiveHistory *m_history = nullptr;
    QString m_typedKey; // empty: nothing typed that differs from the proposed set
    double m_typedValue = 0.0;
    double m_lastScanS = -1.0;
    // What the shown cut was made from: the same again needs no replay.
    int m_cutLifts = -1;
    double m_cutLastLiftEndS = -1.0;
    int m_cutAsked = -1;
    control::ParameterValues m_cutActive;
};

} // namespace sare::ui
