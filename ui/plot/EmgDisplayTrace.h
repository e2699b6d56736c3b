#pragma once
// What the EMG alignment plot draws of an external channel: its envelope or its
// raw signal, thinned for display (for the eye only; the measures come from
// core/emg).

#include "core/storage/Recording.h"

#include <vector>

namespace sare::ui {

// A display envelope: mean removed, rectified, a centred 100 ms moving mean, kept at about
// 200 points per second (the bursts' timing is what the plot shows; the report's measures come
// from core/emg's pipeline). Times are the channel's own (startOffsetS + i / rate); NaN where the
// window holds no finite sample.
struct DisplayTrace {
    std::vector<double> timesS;
    std::vector<double> values;
};
DisplayTrace displayEnvelope(const storage::Channel &channel);
// The raw signal at the same density: each stretch's minimum and maximum, so a burst keeps its
// height however far the plot is zoomed out.
DisplayTrace displayRaw(const storage::Channel &channel);

} // namespace sare::ui
