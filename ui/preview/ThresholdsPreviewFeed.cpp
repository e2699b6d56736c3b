#include "ui/preview/ThresholdsPreviewFeed.h"

#include "ui/LiveHistory.h"
#include "ui/preview/WhatIfPreview.h"
#include "ui/screens/ParameterEditor.h"

namespace sare::ui {

namespace {
constexpr double kScanEveryS = 1.0;
}

ThresholdsPreviewFeed::ThresholdsPreviewFeed(ParameterEditor &editor, WhatIfPreview &preview, QObject *parent)
    : QObject(parent), m_editor(editor), m_preview(preview)
{
    connect(&editor, &ParameterEditor::changed, this, &ThresholdsPreviewFeed::onEditorChanged);
    connect(&preview, &WhatIfPreview::liftsShownChanged, this, [this] { cut(false); });
    onEditorChanged();
}

void ThresholdsPreviewFeed::setLiveHistory(LiveHistory *history)
{
    if (m_history)
        disconnect(m_history, nullptr, this, nullptr);
    m_history = history;
    if (history)
        connect(history, &LiveHistory::appended, this, &ThresholdsPreviewFeed::onAppended);
    cut(true);
}

void ThresholdsPreviewFeed::refreshRecording()
{
    cut(true);
}

void ThresholdsPreviewFeed::previewTyped(const QString &key, std::optional<double> value)
{
    m_typedKey = value ? key : QString();
    m_typedValue = value.value_or(0.0);
    showSets();
}

void ThresholdsPreviewFeed::showSets()
{
    control::ParameterValues proposed = m_editor.changes().proposed();
    if (!m_typedKey.isEmpty())
        proposed[m_typedKey] = m_typedValue;
    m_preview.setParameters(m_editor.changes().active(), proposed);
}

void ThresholdsPreviewFeed::onEditorChanged()
{
    m_typedKey.clear(); // staged, reverted or loaded: the table's value is the proposed one again
    showSets();
    if (m_editor.changes().active() != m_cutActive)
        cut(false); // the recording's own parameters are the active ones
}

void ThresholdsPreviewFeed::onAppended()
{
    const double now = m_history->latestTimeS();
    // A new session's history starts again from zero: scan at once.
    if (m_lastScanS >= 0.0 && now >= m_lastScanS && now - m_lastScanS < kScanEveryS)
        return;
    cut(false);
}

void ThresholdsPreviewFeed::cut(bool always)
{
    if (!m_history) {
        m_preview.setRecording(nullptr, 0.0, tr("No live history: the preview needs the suit's session"));
        return;
    }
    m_lastScanS = m_history->latestTimeS();
    const int asked = m_preview.liftsShown();
    const control::ParameterValues active = m_editor.changes().active();
    LiveHistoryCut c = LiveHistorySession::lastLifts(*m_history, active, asked);
    if (!always && c.liftsFound == m_cutLifts && c.lastLiftEndS == m_cutLastLiftEndS && asked == m_cutAsked &&
        active == m_cutActive)
        return; // no lift since the last cut: the same replay again would show the same
    m_cutLifts = c.liftsFound;
    m_cutLastLiftEndS = c.lastLiftEndS;
    m_cutAsked = asked;
    m_cutActive = active;
    if (c.liftsFound == 0) {
        m_preview.setRecording(nullptr, 0.0,
                               tr("No lifts recorded yet: the preview appears after the first lift"));
        return;
    }
    m_preview.setRecording(std::make_shared<const replay::RecordedSession>(std::move(c.session)), c.offsetS);
}

} // namespace sare::ui
