#include "ui/screens/LiveScreen.h"

#include "devices/runtime/SuitSession.h"
#include "ui/LiveHistory.h"
#include "ui/SuitConnection.h"
#include "ui/plot/TimePlotStack.h"
#include "ui/screens/LiveScreenCharts.h"
#include "ui/widgets/LinePressureThermo.h"
#include "ui/widgets/NumericReadout.h"
#include "ui/widgets/SpineGauge.h"

#include <QComboBox>
#include <QEvent>
#include <QGridLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QPushButton>
#include <QScrollBar>
#include <QShortcut>
#include <QTimer>
#include <QVBoxLayout>
#include <cmath>
#include <limits>

namespace sare::ui {

namespace {
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kScrollStepS = 0.1; // one scroll bar unit
constexpr qint64 kReadoutPeriodMs = 50;
} // namespace

const std::vector<double> &LiveScreen::windowChoicesS()
{
    static const std::vector<double> choices{5.0, 10.0, 30.0, 60.0};
    return choices;
}

LiveScreen::LiveScreen(LiveHistory &history, SuitConnection &connection, QWidget *parent)
    : QWidget(parent), m_history(history), m_connection(connection), m_cursorS(kNaN)
{
    setObjectName(QStringLiteral("liveScreen"));
    m_timeline.setLongestWindowS(history.retentionS());
    m_plot = new TimePlotStack(this);
    m_charts = std::make_unique<LiveScreenCharts>(*m_plot);
    m_scroll = new QScrollBar(Qt::Horizontal, this);
    m_scroll->setObjectName(QStringLiteral("liveScrollBar"));
    m_scroll->setToolTip(tr("Scroll back through the last %1 minutes").arg(int(history.retentionS() / 60)));

    auto *charts = new QVBoxLayout;
    charts->setSpacing(0);
    charts->addWidget(m_plot, 1);
    charts->addWidget(m_scroll);
    auto *body = new QHBoxLayout;
    body->addLayout(charts, 1);
    body->addWidget(buildReadouts());
    auto *layout = new QVBoxLayout(this);
    layout->addWidget(buildControls());
    layout->addLayout(body, 1);

    connect(&m_history, &LiveHistory::appended, this, &LiveScreen::refresh);
    m_readoutTimer = new QTimer(this);
    m_readoutTimer->setSingleShot(true);
    m_readoutTimer->setInterval(int(kReadoutPeriodMs));
    connect(m_readoutTimer, &QTimer::timeout, this, [this] {
        if (isDrawing()) {
            m_sinceReadouts.start();
            updateReadouts();
        }
    });
    connect(m_plot, &TimePlotStack::timeRangeChangedByUser, this, [this](double t0, double t1) {
        m_timeline.showSpan(t0, t1);
        refresh();
    });
    connect(m_plot, &TimePlotStack::cursorMoved, this, [this](double t) {
        m_cursorS = t;
        updateReadouts();
    });
    connect(m_scroll, &QScrollBar::valueChanged, this, &LiveScreen::scrollTo);
    // Holding the slider pauses, so the view stops running away under the mouse before it moves.
    connect(m_scroll, &QScrollBar::sliderPressed, this, [this] {
        if (isFollowing())
            pause();
    });
    connect(m_scroll, &QScrollBar::sliderReleased, this, &LiveScreen::refresh);
    // The history by keyboard, wherever the focus is on this screen.
    const auto key = [this](QKeySequence sequence, auto slot) {
        auto *shortcut = new QShortcut(sequence, this);
        shortcut->setContext(Qt::WidgetWithChildrenShortcut);
        connect(shortcut, &QShortcut::activated, this, slot);
    };
    key(QKeySequence(Qt::Key_End), [this] { follow(); });
    key(QKeySequence(Qt::Key_Home), [this] { m_scroll->triggerAction(QAbstractSlider::SliderToMinimum); });
    key(QKeySequence(Qt::Key_PageUp),
        [this] { m_scroll->triggerAction(QAbstractSlider::SliderPageStepSub); });
    key(QKeySequence(Qt::Key_PageDown),
        [this] { m_scroll->triggerAction(QAbstractSlider::SliderPageStepAdd); });
    connect(&m_connection, &SuitConnection::sessionOpened, this, &LiveScreen::watchSession);
    connect(&m_connection, &SuitConnection::sessionClosing, this,
            [this](runtime::SuitSession *s) { disconnect(s, nullptr, this, nullptr); });
    connect(&m_connection, &SuitConnection::sessionClosed, this, &LiveScreen::updateThresholds);
    if (m_connection.session())
        watchSession(m_connection.session());
    updateThresholds();
}

LiveScreen::~LiveScreen() = default;

QWidget *LiveScreen::buildControls()
{
    auto *bar = new QWidget(this);
    auto *row = new QHBoxLayout(bar);
    row->setContentsMargins(0, 0, 0, 0);
    m_follow = new QPushButton(bar);
    m_follow->setObjectName(QStringLiteral("liveFollowButton"));
    connect(m_follow, &QPushButton::clicked, this, [this] { isFollowing() ? pause() : follow(); });
    m_follow->setToolTip(tr("Pause the view, or follow the newest data again (End)"));
    m_window = new QComboBox(bar);
    m_window->setObjectName(QStringLiteral("liveWindowCombo"));
    for (double s : windowChoicesS())
        m_window->addItem(tr("%1 s").arg(s), s);
    m_window->setCurrentIndex(1);
    connect(m_window, &QComboBox::activated, this,
            [this](int index) { setWindowS(m_window->itemData(index).toDouble()); });
    auto *windowLabel = new QLabel(tr("&Window"), bar);
    windowLabel->setBuddy(m_window);
    m_viewText = new QLabel(bar);
    m_viewText->setObjectName(QStringLiteral("liveViewText"));
    m_valuesAt = new QLabel(bar);
    m_valuesAt->setObjectName(QStringLiteral("liveValuesAt"));
    row->addWidget(m_follow);
    row->addWidget(windowLabel);
    row->addWidget(m_window);
    row->addWidget(m_viewText, 1);
    row->addWidget(m_valuesAt);
    return bar;
}

QWidget *LiveScreen::buildReadouts()
{
    auto *column = new QWidget(this);
    column->setObjectName(QStringLiteral("liveReadouts"));
    auto *layout = new QVBoxLayout(column);
    layout->setContentsMargins(0, 0, 0, 0);
    m_spine = new SpineGauge(column);
    layout->addWidget(m_spine, 1); // the figure takes the height the readouts leave
    m_state = new QLabel(column);
    m_state->setObjectName(QStringLiteral("liveStateReadout"));
    m_state->setAlignment(Qt::AlignCenter);
    m_state->setAutoFillBackground(true);
    applyFonts();
    layout->addWidget(m_state);
    struct Spec {
        LiveChannel channel;
        QString title, unit;
        int decimals;
        const char *widest;
    };
    const Spec specs[] = {
        {LiveChannel::PressureKpa, tr("SKS pressure"), tr("kPa"), 1, "000.0"},
        {LiveChannel::StrainPct, tr("Strain"), tr("%"), 1, "\u221200.0"},
        {LiveChannel::LumbarFlexionDeg, tr("Lumbar flexion"), tr("°"), 0, "\u2212000"},
        {LiveChannel::CurvaturePerM, tr("Curvature"), tr("1/m"), 2, "\u22120.00"},
        {LiveChannel::StrokeMm, tr("Stroke"), tr("mm"), 1, "\u221200.0"},
        {LiveChannel::StrokeCommandMm, tr("Commanded"), tr("mm"), 1, "\u221200.0"},
        {LiveChannel::ThrustN, tr("Thrust"), tr("N"), 0, "\u22120000"},
        {LiveChannel::LinePressureMpa, tr("Line pressure"), tr("MPa"), 2, "\u22120.00"},
    };
    auto *grid = new QGridLayout;
    grid->setHorizontalSpacing(fontMetrics().averageCharWidth() * 2);
    int i = 0;
    for (const Spec &s : specs) {
        auto *r = new NumericReadout(s.title, s.unit, s.decimals, QString::fromUtf8(s.widest), column);
        r->setObjectName(QStringLiteral("readout_%1").arg(int(s.channel)));
        for (const LiveTrace &t : m_charts->traces())
            if (t.channel == s.channel)
                r->setTrace(t.color, t.style);
        grid->addWidget(r, i / 2, i % 2);
        m_readouts.push_back({s.channel, r});
        ++i;
    }
    layout->addLayout(grid);
    m_linePressure = new LinePressureThermo(column);
    layout->addWidget(m_linePressure);
    return column;
}

NumericReadout *LiveScreen::readout(LiveChannel channel) const
{
    for (const Readout &r : m_readouts)
        if (r.channel == channel)
            return r.widget;
    return nullptr;
}

void LiveScreen::watchSession(runtime::SuitSession *session)
{
    if (!session)
        return;
    connect(session, &runtime::SuitSession::settingsApplied, this, &LiveScreen::updateThresholds);
    updateThresholds();
}

void LiveScreen::updateThresholds()
{
    const runtime::SuitSession *session = m_connection.session();
    const control::ControllerSettings &s = session ? session->activeSettings() : m_connection.settings();
    m_charts->setThresholds(s.activationPressureKpa, s.activationPressureKpa + s.activationHysteresisKpa);
    m_linePressure->setLimit(s.linePressureLimitMpa);
    m_charts->setSpine(session ? session->recordingSetup().spine : model::SpineCurvatureParameters{});
    refresh();
}

bool LiveScreen::isDrawing() const
{
    return isVisible() && !window()->isMinimized();
}

double LiveScreen::oldestS() const
{
    // The sensor's first sample: the controller commands "hold" (a NaN stroke) from the moment
    // the session opens, before the suit sends anything worth drawing.
    const auto pressure = m_history.all(LiveChannel::PressureKpa);
    if (!pressure.empty())
        return pressure.front().timeS;
    double oldest = m_history.latestTimeS();
    for (int c = 0; c < kLiveChannelCount; ++c) {
        const auto all = m_history.all(LiveChannel(c));
        if (!all.empty())
            oldest = std::min(oldest, all.front().timeS);
    }
    return oldest;
}

void LiveScreen::refresh()
{
    if (!isDrawing())
        return; // hidden or minimised: no replot, no copying; showEvent catches up
    ++m_refreshes;
    const double newest = m_history.latestTimeS();
    if (newest < m_lastNewestS) { // the history was cleared: a new session's time base
        m_charts->invalidate();
        m_timeline.follow();
    }
    m_lastNewestS = newest;
    const double oldest = oldestS();
    m_span = m_timeline.view(oldest, newest);
    m_charts->show(m_history, m_span);
    m_plot->redraw();
    updateScrollBar(oldest, newest);
    // Numbers change 20 times a second, not 60: readable, and each new text costs a relayout.
    if (!m_sinceReadouts.isValid() || m_sinceReadouts.elapsed() >= kReadoutPeriodMs || !isFollowing()) {
        m_sinceReadouts.start();
        updateReadouts();
    } else if (!m_readoutTimer->isActive()) {
        m_readoutTimer->start(); // the newest values show even if no more samples come
    }
    if (isFollowing()) {
        m_follow->setText(tr("Pause"));
        m_viewText->setText(tr("Live, last %1 s").arg(m_span.toS - m_span.fromS, 0, 'g', 3));
    } else {
        m_follow->setText(tr("Follow live"));
        m_viewText->setText(tr("Paused: %1 s to %2 s, %3 s before the newest")
                                .arg(m_span.fromS, 0, 'f', 1)
                                .arg(m_span.toS, 0, 'f', 1)
                                .arg(std::max(0.0, newest - m_span.toS), 0, 'f', 0));
    }
}

void LiveScreen::updateScrollBar(double oldestS, double newestS)
{
    // While the operator holds the slider it is theirs: a new range or value each refresh would
    // move it under the mouse (the view is paused there; the release brings the bar up to date).
    if (m_scroll->isSliderDown())
        return;
    const double window = m_span.toS - m_span.fromS;
    const int maximum = std::max(0, int(std::lround((newestS - oldestS - window) / kScrollStepS)));
    const int value =
        std::clamp(int(std::lround((m_span.toS - oldestS - window) / kScrollStepS)), 0, maximum);
    m_updatingScroll = true;
    m_scroll->setRange(0, maximum);
    m_scroll->setPageStep(std::max(1, int(window / kScrollStepS)));
    m_scroll->setValue(isFollowing() ? maximum : value);
    m_updatingScroll = false;
}

void LiveScreen::scrollTo(int value)
{
    if (m_updatingScroll)
        return;
    if (value >= m_scroll->maximum()) {
        follow(); // dragged to the right end: back to live
        return;
    }
    const double window = m_span.toS - m_span.fromS;
    m_timeline.pauseAt(oldestS() + window + value * kScrollStepS);
    refresh();
}

void LiveScreen::setCursorTime(double timeS)
{
    m_cursorS = timeS;
    m_plot->setCursorTime(timeS);
    updateReadouts();
}

void LiveScreen::updateReadouts()
{
    const bool atCursor = std::isfinite(m_cursorS);
    const double t = atCursor ? m_cursorS : (isFollowing() ? m_history.latestTimeS() : m_span.toS);
    const auto valueAt = [&](LiveChannel c) {
        const auto w = m_history.window(c, t - 1.0, t); // the newest sample at or before t
        return w.empty() ? kNaN : w.back().value;
    };
    for (const Readout &r : m_readouts)
        r.widget->setValue(valueAt(r.channel));
    m_spine->setFlexionDeg(valueAt(LiveChannel::LumbarFlexionDeg));
    m_linePressure->setValue(valueAt(LiveChannel::LinePressureMpa));
    const double state = valueAt(LiveChannel::ControllerState);
    const QString stateText = std::isfinite(state) ? LiveScreenCharts::stateName(int(state)) : tr("No data");
    if (m_state->text() != stateText) {
        m_state->setText(stateText);
        QPalette pal = m_state->palette();
        const QColor c = std::isfinite(state) ? LiveScreenCharts::stateColor(int(state))
                                              : palette().color(QPalette::Window);
        pal.setColor(QPalette::Window, c);
        pal.setColor(QPalette::WindowText, c.lightnessF() > 0.55 ? Qt::black : Qt::white);
        m_state->setPalette(pal);
    }
    const QString at = atCursor ? tr("Values at %1 s (cursor)").arg(t, 0, 'f', 2)
                                : (isFollowing() ? tr("Values now") : tr("Values at %1 s").arg(t, 0, 'f', 2));
    if (m_valuesAt->text() != at)
        m_valuesAt->setText(at);
}

void LiveScreen::setWindowS(double seconds)
{
    m_timeline.setWindowS(seconds);
    for (int i = 0; i < m_window->count(); ++i)
        if (m_window->itemData(i).toDouble() == m_timeline.windowS())
            m_window->setCurrentIndex(i);
    refresh();
}

void LiveScreen::pause()
{
    m_timeline.pauseAt(m_span.toS);
    refresh();
}

void LiveScreen::follow()
{
    m_timeline.follow();
    refresh();
}

void LiveScreen::applyFonts()
{
    QFont big = font();
    big.setPointSizeF(font().pointSizeF() * 1.4);
    big.setBold(true);
    m_state->setFont(big);
}

void LiveScreen::changeEvent(QEvent *event)
{
    if (event->type() == QEvent::FontChange && m_state)
        applyFonts(); // the state's large type follows the screen's font (DPI, user setting)
    QWidget::changeEvent(event);
}

void LiveScreen::showEvent(QShowEvent *event)
{
    QWidget::showEvent(event);
    refresh(); // catch up on what arrived while hidden
}

} // namespace sare::ui
