#include "ui/preview/WhatIfPreview.h"

#include "ui/preview/WhatIfLiftTable.h"
#include "ui/preview/WhatIfPlot.h"

#include <QFutureWatcher>
#include <QHBoxLayout>
#include <QLabel>
#include <QSpinBox>
#include <QSplitter>
#include <QVBoxLayout>
#include <QtConcurrent/QtConcurrentRun>

namespace sare::ui {

WhatIfPreview::WhatIfPreview(QWidget *parent)
    : QWidget(parent), m_status(new QLabel(this)), m_lifts(new QSpinBox(this)),
      m_split(new QSplitter(Qt::Horizontal, this)), m_plot(new WhatIfPlot(m_split)),
      m_table(new WhatIfLiftTable(m_split)), m_referenceName(tr("active")), m_changedName(tr("staged"))
{
    setObjectName(QStringLiteral("whatIfPreview"));
    m_status->setObjectName(QStringLiteral("whatIfStatus"));
    m_status->setWordWrap(true);
    m_lifts->setObjectName(QStringLiteral("whatIfLiftsShown"));
    m_lifts->setRange(1, 30);
    m_lifts->setValue(5);
    m_lifts->setSuffix(tr(" lifts"));
    m_lifts->setToolTip(tr("How many of the newest lifts the preview replays"));
    auto *liftsLabel = new QLabel(tr("Show the last"), this);
    liftsLabel->setBuddy(m_lifts);
    auto *head = new QHBoxLayout;
    head->addWidget(m_status, 1);
    head->addWidget(liftsLabel);
    head->addWidget(m_lifts);
    m_split->setObjectName(QStringLiteral("whatIfSplit"));
    m_split->addWidget(m_plot);
    m_split->addWidget(m_table);
    // The table needs its five columns unscrolled at 1024 px: 55 % plot, 45 % table.
    m_split->setStretchFactor(0, 11);
    m_split->setStretchFactor(1, 9);
    m_split->setSizes({1100, 900});
    auto *layout = new QVBoxLayout(this);
    layout->setContentsMargins(0, 0, 0, 0);
    layout->addLayout(head);
    layout->addWidget(m_split, 1);

    m_debounce.setSingleShot(true);
    m_debounce.setInterval(kDebounceMs);
    connect(&m_debounce, &QTimer::timeout, this, &WhatIfPreview::start);
    connect(m_lifts, &QSpinBox::valueChanged, this, [this](int n) {
        schedule();
        Q_EMIT liftsShownChanged(n);
    });
    show(WhatIfOutcome{});
}

int WhatIfPreview::liftsShown() const
{
    return m_lifts->value();
}

void WhatIfPreview::setLiftsShown(int lifts)
{
    m_lifts->setValue(lifts);
}

void WhatIfPreview::setRecording(std::shared_ptr<const replay::RecordedSession> session, double offsetS,
                                 const QString &emptyText)
{
    m_session = std::move(session);
    m_offsetS = offsetS;
    m_emptyText = emptyText;
    schedule();
}

void WhatIfPreview::setParameters(const control::ParameterValues &reference,
                                  const control::ParameterValues &changed)
{
    if (reference == m_reference && changed == m_changed)
        return;
    m_reference = reference;
    m_changed = changed;
    schedule();
}

void WhatIfPreview::setSetNames(const QString &reference, const QString &changed)
{
    m_referenceName = reference;
    m_changedName = changed;
    m_plot->setSetNames(reference, changed);
}

void WhatIfPreview::schedule()
{
    ++m_requested; // an answer under way is stale from now on
    m_debounce.start();
}

bool WhatIfPreview::isPending() const
{
    return m_debounce.isActive() || m_shown != m_requested;
}

void WhatIfPreview::start()
{
    const quint64 request = m_requested;
    if (!m_session || m_reference.isEmpty()) {
        m_shown = request;
        show(WhatIfOutcome{});
        return;
    }
    WhatIfInput input{m_session, m_offsetS, m_reference, m_changed, liftsShown()};
    auto *watcher = new QFutureWatcher<WhatIfOutcome>(this);
    connect(watcher, &QFutureWatcher<WhatIfOutcome>::finished, this, [this, watcher, request] {
        watcher->deleteLater();
        if (request != m_requested)
            return; // overtaken by a later change
        m_shown = request;
        show(watcher->future().result());
    });
    watcher->setFuture(QtConcurrent::run(computeWhatIf, input));
}

void WhatIfPreview::say(const QString &text, bool isError)
{
    m_status->setText(text);
    m_plot->setEmptyText(text); // shown only while there is no lift to draw
    m_status->setStyleSheet(isError ? QStringLiteral("color: #c62828;") : QString());
}

void WhatIfPreview::show(const WhatIfOutcome &outcome)
{
    m_outcome = outcome;
    m_plot->setOutcome(outcome);
    m_table->setOutcome(outcome);
    if (!m_session || m_reference.isEmpty()) {
        say(m_emptyText.isEmpty() ? tr("No lifts recorded yet: the preview appears after the first lift")
                                  : m_emptyText,
            false);
    } else if (!outcome.error.isEmpty()) {
        say(tr("Cannot replay: %1").arg(outcome.error), true);
    } else if (outcome.lifts.empty()) {
        say(tr("No lifts recorded yet: the preview appears after the first lift"), false);
    } else {
        const int shown = int(outcome.lifts.size());
        // No translator is loaded: singular and plural spelled out, not "%n lift(s)".
        const QString lifts = shown == 1 ? tr("1 lift") : tr("%1 lifts").arg(shown);
        QString text =
            shown < liftsShown()
                ? tr("%1 so far, replayed with the %2 and the %3 values (▼ activation, ▲ release)").arg(lifts)
                : tr("The last %1, replayed with the %2 and the %3 values (▼ activation, ▲ release)")
                      .arg(lifts);
        text = text.arg(m_referenceName, m_changedName);
        if (!outcome.stagedError.isEmpty())
            text = tr("The last %1 with the %2 values; the %3 values cannot be replayed: %4")
                       .arg(lifts, m_referenceName, m_changedName, outcome.stagedError);
        else if (m_changed == m_reference)
            text += tr(" (the same values: nothing differs yet)");
        say(text, !outcome.stagedError.isEmpty());
    }
    Q_EMIT outcomeShown();
}

QString WhatIfPreview::statusText() const
{
    return m_status->text();
}

} // namespace sare::ui
