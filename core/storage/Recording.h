#pragma once
// In-memory form of a multi-channel recording, whatever file it came from
// (LabChart text, EDF/EDF+, CSV) or whatever wrote it (the suit recorder).
// Samples are stored per channel as one contiguous vector: memory stays
// proportional to the sample count, with no per-sample objects.

#include <QDateTime>
#include <QString>
#include <vector>

namespace sare::storage {

struct Channel {
    QString name;
    QString unit;              // physical unit as the file states it ("V", "mV", "kPa"); empty if none
    double sampleRateHz = 0.0; // samples per second
    double startOffsetS = 0.0; // time of the first sample relative to Recording::start
    std::vector<double> samples;

    double durationS() const { return sampleRateHz > 0 ? double(samples.size()) / sampleRateHz : 0.0; }
};

struct Event {
    double timeS = 0.0;     // relative to Recording::start
    double durationS = 0.0; // 0 for an instant
    QString text;
};

struct Recording {
    QString sourcePath;
    QString format; // "labchart", "edf", "edf+", "csv", ...
    QDateTime start;
    std::vector<Channel> channels;
    std::vector<Event> events;

    // Channel by exact name, or by 1-based index when the text is a number; nullptr if none.
    const Channel *findChannel(const QString &nameOrIndex) const;
};

} // namespace sare::storage
