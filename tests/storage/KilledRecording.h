#pragma once
// Test support: an EDF+ recording left as a kill leaves it (a forked child
// records 3.5 s with four annotations and _exit()s without closing), and its layout.

#include "core/storage/EdfRecorder.h"

#include <cmath>
#include <iterator>
#include <sys/wait.h>
#include <unistd.h>
#include <vector>

namespace sare::storage::test {

constexpr double kPi = 3.14159265358979323846;
constexpr qint64 kHeaderBytes = 256 * (1 + 3 + 4);                 // 3 signals + 4 annotation signals
constexpr qint64 kRecordBytes = 2 * (500 + 200 + 10000) + 4 * 114; // EDFlib: 57 samples per annotation signal

inline double pressureKpa(double t)
{
    return 300.0 - 90.0 * std::sin(2 * kPi * 0.5 * t);
}

inline std::vector<EdfChannelSpec> channels()
{
    auto make = [](const char *label, const char *unit, double rate, double min, double max) {
        EdfChannelSpec s;
        s.label = QString::fromLatin1(label);
        s.physicalUnit = QString::fromLatin1(unit);
        s.sampleRateHz = rate;
        s.physicalMin = min;
        s.physicalMax = max;
        return s;
    };
    return {make("SKS pressure", "kPa", 500, 0, 1000), make("Thrust", "N", 200, -500, 2500),
            make("EMG 1", "mV", 10000, -10, 10)};
}

struct Mark {
    double onsetS;
    const char *text;
};
inline const Mark kMarks[] = {
    {0.5, "scenario start"}, {1.5, "lift 1"}, {2.5, "assist on"}, {3.2, "fault sensor"}};

// Records 3.5 s and annotations, then stops as a kill would: no close, no destructors.
inline bool recordAndDie(const QString &path, bool close = false)
{
    const pid_t pid = ::fork();
    if (pid < 0)
        return false;
    if (pid == 0) {
        EdfRecorder recorder;
        if (!recorder.open(path, channels(), {}))
            ::_exit(2);
        const int rates[] = {500, 200, 10000};
        std::size_t mark = 0;
        for (int tenth = 0; tenth < 35; ++tenth) {
            while (mark < std::size(kMarks) && kMarks[mark].onsetS <= tenth / 10.0)
                recorder.annotate(kMarks[mark].onsetS, 0, QString::fromLatin1(kMarks[mark].text)), ++mark;
            for (int c = 0; c < 3; ++c) {
                std::vector<double> chunk(std::size_t(rates[c] / 10));
                for (std::size_t i = 0; i < chunk.size(); ++i)
                    chunk[i] =
                        c == 0 ? pressureKpa((tenth * double(chunk.size()) + double(i)) / rates[c]) : 1.0;
                if (!recorder.append(c, chunk.data(), chunk.size()))
                    ::_exit(3);
            }
        }
        while (mark < std::size(kMarks))
            recorder.annotate(kMarks[mark].onsetS, 0, QString::fromLatin1(kMarks[mark].text)), ++mark;
        if (close)
            ::_exit(recorder.close() ? 0 : 4);
        ::_exit(0);
    }
    int status = 0;
    ::waitpid(pid, &status, 0);
    return WIFEXITED(status) && WEXITSTATUS(status) == 0;
}

} // namespace sare::storage::test
