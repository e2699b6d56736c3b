#include "ui/LiveHistory.h"

#include "devices/LiveSignals.h"

#include <QTimer>
#include <algorithm>

namespace sare::ui {

LiveHistory::LiveHistory(devices::LiveSignals &live, double retentionS, QObject *parent)
    : QObject(parent), m_retentionS(retentionS)
{
    devices::LiveSignalBuffer *buffers[kLiveChannelCount] = {
        &live.pressureKpa,      &live.strainPct,       &live.curvaturePerM,
        &live.lumbarFlexionDeg, &live.strokeMm,        &live.thrustN,
        &live.linePressureMpa,  &live.strokeCommandMm, &live.controllerState};
    for (int i = 0; i < kLiveChannelCount; ++i)
        m_channels[std::size_t(i)].buffer = buffers[i];
    m_timer = new QTimer(this);
    m_timer->setInterval(16);
    connect(m_timer, &QTimer::timeout, this, &LiveHistory::drain);
}

void LiveHistory::setDrainIntervalMs(int ms)
{
    m_timer->setInterval(std::max(1, ms));
}
void LiveHistory::start()
{
    m_timer->start();
}
void LiveHistory::stop()
{
    m_timer->stop();
}
bool LiveHistory::isRunning() const
{
    return m_timer->isActive();
}

bool LiveHistory::drain()
{
    bool any = false;
    for (Channel &c : m_channels) {
        if (c.buffer->drainInto(c.samples) == 0)
            continue;
        any = true;
        m_latestTimeS = std::max(m_latestTimeS, c.samples.back().timeS);
    }
    if (!any)
        return false;
    for (Channel &c : m_channels)
        trim(c);
    ++m_revision;
    Q_EMIT appended();
    return true;
}

void LiveHistory::trim(Channel &c)
{
    const double oldest = m_latestTimeS - m_retentionS;
    while (c.first < c.samples.size() && c.samples[c.first].timeS < oldest)
        ++c.first;
    // Compact when the dead prefix is as large as what is kept: amortised O(1) per sample.
    if (c.first > 4096 && c.first * 2 > c.samples.size()) {
        c.samples.erase(c.samples.begin(), c.samples.begin() + std::ptrdiff_t(c.first));
        c.first = 0;
    }
}

void LiveHistory::clear()
{
    for (Channel &c : m_channels) {
        std::vector<devices::LiveSample> discard;
        c.buffer->drainInto(discard); // what the old session left behind
        c.samples.clear();
        c.first = 0;
    }
    m_latestTimeS = 0.0;
    ++m_revision;
}

std::span<const devices::LiveSample> LiveHistory::all(LiveChannel channel) const
{
    const Channel &c = m_channels[std::size_t(channel)];
    return {c.samples.data() + c.first, c.samples.size() - c.first};
}

std::span<const devices::LiveSample> LiveHistory::window(LiveChannel channel, double t0S, double t1S) const
{
    const std::span<const devices::LiveSample> s = all(channel);
    const auto before = [](const devices::LiveSample &a, double t) { return a.timeS < t; };
    const auto lo = std::lower_bound(s.begin(), s.end(), t0S, before);
    const auto hi = std::upper_bound(s.begin(), s.end(), t1S,
                                     [](double t, const devices::LiveSample &a) { return t < a.timeS; });
    if (hi <= lo)
        return {};
    return {&*lo, std::size_t(hi - lo)};
}

std::optional<devices::LiveSample> LiveHistory::latest(LiveChannel channel) const
{
    const std::span<const devices::LiveSample> s = all(channel);
    if (s.empty())
        return std::nullopt;
    return s.back();
}

std::uint64_t LiveHistory::dropped() const
{
    std::uint64_t n = 0;
    for (const Channel &c : m_channels)
        n += c.buffer->droppedForConsumer();
    return n;
}

} // namespace sare::ui
