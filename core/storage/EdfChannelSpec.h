#pragma once
// What the EDF+ recorder is told before the first sample: the channels (each
// at its own rate, with its physical and 16-bit digital range) and the
// pseudonymous patient/recording fields of the header.

#include <QDateTime>
#include <QString>
#include <vector>

namespace sare::storage {

struct EdfChannelSpec {
    QString label;        // at most 16 ASCII characters ("SKS pressure")
    QString physicalUnit; // at most 8 ASCII characters ("kPa", "mV", "1/m")
    double sampleRateHz = 0.0;
    double physicalMin = 0.0; // values outside [physicalMin, physicalMax] are clipped and counted
    double physicalMax = 0.0;
    int digitalMin = -32768;
    int digitalMax = 32767;
    QString transducer; // at most 80 ASCII characters
    QString prefilter;  // at most 80 ASCII characters ("HP:10Hz LP:500Hz")
};

struct EdfRecordingInfo {
    QString subjectCode; // pseudonymous code, never a name
    QString equipment = QStringLiteral("SARE Studio");
    QString technician;
    QString adminCode;     // e.g. the session or trial id
    QString recordingNote; // EDF+ "recording additional": e.g. the scenario name
    QDateTime start;       // written as its own date/time with milliseconds; invalid = now
};

struct EdfRecorderOptions {
    // Every channel's rate times this must be a whole number of samples. At most
    // 1 s: a kill loses at most the data record still being filled.
    double recordDurationS = 1.0;
    // EDFlib 1.23 stores one annotation per annotation signal per data record and
    // drops the rest at close: 4 signals allow 4 annotations per record on average.
    int annotationSignals = 4;
    // fdatasync the EDF file and the journal after each data record (power-loss
    // safety). Without it a kill still loses nothing written: data reaches the
    // kernel with fflush after each record.
    bool syncToDisk = true;
    // A channel more than this behind the leading one, while the leading one has a
    // full record, is taken as silent (its source stopped): it is padded with its
    // last value up to the record end so records keep reaching the disk; padding is
    // counted and annotated ("gap LABEL"). Feed channels in blocks shorter than this.
    // A kill during such a gap loses at most this plus the record being filled.
    double silentChannelLagS = 1.0;
};

// The channel set of a suit recording (DESIGN §9): SKS pressure, strain, curvature,
// lumbar flexion and controller state at 500 Hz; actuator stroke, thrust and line
// pressure at 200 Hz; emgChannels surface EMG channels in mV at 10 kHz.
std::vector<EdfChannelSpec> suitRecordingChannels(int emgChannels);

} // namespace sare::storage
