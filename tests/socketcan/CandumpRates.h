#pragma once
// Frame rates as the kernel saw them: a `candump -L` log (kernel receive timestamps of vcan0)
// turned into, per CAN identifier, the count within a window, the rate and the longest gap.
#include <QByteArray>
#include <QFile>
#include <QList>
#include <QMap>
#include <QString>

#include <algorithm>
#include <vector>

namespace sare::test {

struct CandumpLog {
    QMap<quint32, std::vector<double>> times; // frame id -> receive times (s, CLOCK_REALTIME)
    qint64 lines = 0;
    qint64 unparsed = 0;
    qint64 dropped = 0; // frames the kernel dropped from candump's socket (candump -d)

    static CandumpLog read(const QString &path)
    {
        CandumpLog log;
        QFile f(path);
        if (!f.open(QIODevice::ReadOnly))
            return log;
        // "(1798062138.196920) vcan0 703#03000000000000B4"
        while (!f.atEnd()) {
            const QByteArray line = f.readLine().trimmed();
            if (line.isEmpty())
                continue;
            ++log.lines;
            // "DROPCOUNT: dropped 3 CAN frames on 'any' socket (total drops 3)"
            if (line.startsWith("DROPCOUNT: dropped ")) {
                log.dropped += line.mid(19, line.indexOf(' ', 19) - 19).toLongLong();
                continue;
            }
            const QList<QByteArray> parts = line.split(' ');
            bool okT = false, okId = false;
            double t = 0;
            quint32 id = 0;
            if (parts.size() == 3 && parts[0].startsWith('(') && parts[0].endsWith(')')) {
                t = parts[0].mid(1, parts[0].size() - 2).toDouble(&okT);
                id = parts[2].left(parts[2].indexOf('#')).toUInt(&okId, 16);
            }
            if (okT && okId)
                log.times[id].push_back(t);
            else
                ++log.unparsed;
        }
        return log;
    }

    qint64 count(quint32 id, double from, double to) const
    {
        const auto it = times.constFind(id);
        if (it == times.constEnd())
            return 0;
        return std::count_if(it->begin(), it->end(), [&](double t) { return t >= from && t < to; });
    }

    // The longest time without frame `id` within [from, to), edges included.
    double longestGap(quint32 id, double from, double to) const
    {
        double last = from, gap = 0;
        const auto it = times.constFind(id);
        if (it != times.constEnd())
            for (double t : *it)
                if (t >= from && t < to) {
                    gap = std::max(gap, t - last);
                    last = t;
                }
        return std::max(gap, to - last);
    }

    // How many periods fit into the gaps of `id` longer than one period, within [from, to).
    qint64 tickBudget(quint32 id, double from, double to, double periodS) const
    {
        qint64 budget = 0;
        double last = -1;
        for (double t : times.value(id)) {
            if (t < from || t >= to)
                continue;
            if (last >= 0 && t - last > periodS)
                budget += qint64((t - last) / periodS);
            last = t;
        }
        return budget;
    }

    // The last frame of `id` before t, and the first at or after it (0 when there is none).
    double lastBefore(quint32 id, double t) const
    {
        double found = 0;
        for (double x : times.value(id))
            if (x < t)
                found = x;
        return found;
    }
    double firstAfter(quint32 id, double t) const
    {
        for (double x : times.value(id))
            if (x >= t)
                return x;
        return 0;
    }

    double first(quint32 id) const
    {
        const auto it = times.constFind(id);
        return it == times.constEnd() || it->empty() ? 0.0 : it->front();
    }
    double last(quint32 id) const
    {
        const auto it = times.constFind(id);
        return it == times.constEnd() || it->empty() ? 0.0 : it->back();
    }
};

} // namespace sare::test
