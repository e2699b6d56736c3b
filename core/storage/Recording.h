#pragma once
// In-memory form of a multi-channel recording, whatever file it came from
// (LabChart text, EDF/EDF+, CSV) or whatever wrote it (the suit recorder).
// Samples are stored per channel as one contiguous vector: memory stays
// proportional to the sample count, with no per-sample objects.

#include <QDateTime>
#include <QString>
#include <limits>
#include <vector>

namespace sare::storage {

struct Channel {
    QString name;
    QString unit;              // physical unit as the file states it ("V", "mV", "kPa"); empty if none
    double sampleRateHz = 0.0; // samples per second
    double startOffsetS = 0.0; // time of the first sample relative to Recording::start
    std::vector<double> samples;
    // Range the file declares for the channel (EDF physical min/max, LabChart
    // BottomValue/TopValue); NaN when the file states none. For EDF the two may
    // be inverted (physicalMin > physicalMax): that is how the file is written.
    double physicalMin = std::numeric_limits<double>::quiet_NaN();
    double physicalMax = std::numeric_limits<double>::quiet_NaN();
    // Samples the file left empty or wrote as NaN: they are stored as NaN, never as 0.
    std::size_t gapSamples = 0;

    double durationS() const { return sampleRateHz > 0 ? double(samples.size()) / sampleRateHz : 0.0; }
};

struct Event {
    double timeS = 0.0;     // relative to Recording::start
    double durationS = 0.0; // 0 for an instant
    QString text;
    QString channel; // channel the event is attached to; empty = the whole recording
};

// A stretch recorded in one go. Files made of several blocks (LabChart blocks,
// EDF+D) are joined into continuous channels; this remembers where each block
// begins in the joined timeline and when it was really recorded.
struct RecordingBlock {
    double startS = 0.0;         // time of the block's first sample in the joined timeline
    std::size_t firstSample = 0; // index of that sample in channel 0 (others: startS x their rate)
    QDateTime recordedAt;        // wall-clock start of the block; invalid if the file states none
    qint64 sourceLine = 0;       // line (text formats) where the block's header starts; 0 if none
};

struct Recording {
    QString sourcePath;
    QString format; // "labchart", "edf", "edf+", "csv", ...
    // Wall-clock start as the file writes it. Files state no time zone, so the
    // time is kept with Qt::UTC spec to avoid local-time/DST shifts; read it as
    // "the clock in the file". Invalid when the file has no start (CSV).
    QDateTime start;
    double startSubMillisecondS = 0.0; // part of the start below QDateTime's 1 ms (EDF+ has 100 ns)
    std::vector<Channel> channels;
    std::vector<Event> events;
    std::vector<RecordingBlock> blocks; // empty or one entry for single-block files

    // Channel by exact name, or by 1-based index when the text is a number; nullptr if none.
    const Channel *findChannel(const QString &nameOrIndex) const;
};

// Minimum and maximum of the finite samples; both NaN when there are none.
struct SampleExtremes {
    double min = std::numeric_limits<double>::quiet_NaN();
    double max = std::numeric_limits<double>::quiet_NaN();
};
SampleExtremes sampleExtremes(const Channel &channel);

} // namespace sare::storage
