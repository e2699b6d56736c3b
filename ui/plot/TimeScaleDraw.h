#pragma once
// The time axis's labels: seconds with the decimals the tick step needs, and
// minutes:seconds once the session is past ten minutes, where "2714" would
// have to be divided by 60 in the operator's head (the 15-minute scroll-back).

#include <QString>
#include <cmath>
#include <qwt_scale_draw.h>
#include <qwt_text.h>

namespace sare::ui {

class TimeScaleDraw final : public QwtScaleDraw {
public:
    // Minutes from here on, and the title that says so.
    static constexpr double kClockFromS = 600.0;
    bool showsClock() const { return m_clock; }

    // Picks the format for the range about to be shown; true when it changed.
    bool setRange(double t0S, double t1S)
    {
        const bool clock = std::max(std::abs(t0S), std::abs(t1S)) >= kClockFromS;
        const int decimals = t1S - t0S < 2.0 ? 1 : 0;
        // Qwt caches every label it has drawn; a scrolling axis draws new ones for ever.
        if (++m_ranges % 2048 == 0)
            invalidateCache();
        if (clock == m_clock && decimals == m_decimals)
            return false;
        m_clock = clock;
        m_decimals = decimals;
        invalidateCache(); // the labels cached for the old format
        return true;
    }

    QwtText label(double value) const override
    {
        if (!m_clock)
            return QString::number(value, 'f', m_decimals);
        const double whole = std::round(value * 10.0) / 10.0;
        const int minutes = int(std::floor(std::abs(whole) / 60.0));
        const double seconds = std::abs(whole) - 60.0 * minutes;
        return QStringLiteral("%1%2:%3")
            .arg(whole < 0 ? QStringLiteral("\u2212") : QString())
            .arg(minutes)
            .arg(seconds, m_decimals ? 4 : 2, 'f', m_decimals, QLatin1Char('0'));
    }

private:
    bool m_clock = false;
    int m_decimals = 0;
    unsigned m_ranges = 0;
};

} // namespace sare::ui
