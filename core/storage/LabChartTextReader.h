#pragma once
// Reads ADInstruments LabChart text exports (File > Export > Text):
// tab-separated, CRLF or LF, one or more blocks each starting with its own
// header (Interval=, ExcelDateTime=, TimeFormat=, DateFormat=, ChannelTitle=,
// Range=, UnitName=, TopValue=, BottomValue=), then one row per sample: an
// optional time column and one column per channel, with comments ("#* text"
// for all channels, "#N text" for channel N) appended to the row.
//
// Decisions, so the numbers are never a surprise:
// - Blocks are joined into continuous channels. Every block must have the same
//   Interval (else an error naming that block's Interval= line), the same
//   ChannelTitle list and the same units (else an error naming that line).
//   Recording::blocks keeps where each block starts and when it was recorded
//   (ExcelDateTime=), since the real gap between blocks is not in the samples.
//   A time column that jumps back to a smaller value without a new header
//   also starts a block (exports with "header once").
// - Units: UnitName= wins; '*' means the unit of the input range (Range=
//   "10.000 V" -> "V", "1.1000 " -> none); an empty UnitName means no unit.
// - Empty fields, "NaN" and "*" in a channel column are gaps: stored as NaN
//   and counted in Channel::gapSamples (the example export has none). Other
//   text is an error naming the line and channel.
// - The time column is checked against Interval= (within half an interval plus
//   the ~7 printed digits) so a dropped row is an error, not a shifted signal.
// - Recording::start is the first block's ExcelDateTime; with TimeFormat=
//   StartOfBlock the time of the first row becomes Channel::startOffsetS.
//   Comment times follow the joined timeline.
// - A UTF-8 byte order mark before the first line is skipped. More than
//   ImportOptions::maxSamples samples is an error naming the line.

#include "core/storage/ImportOptions.h"
#include "core/storage/Recording.h"

#include <string_view>

namespace sare::storage {

class TextFile;

class LabChartTextReader {
public:
    explicit LabChartTextReader(ImportOptions options = {});

    // Throws ImportError (file, line, field) for anything it cannot read.
    Recording read(const QString &path) const;
    // The same on text already in memory; sourceName names it in messages.
    Recording parse(std::string_view text, const QString &sourceName) const;
    // The bytes of an opened input (a mapped file is kept resident only where it is being read).
    Recording parse(const TextFile &file) const;

    // Content sniffing for RecordingReader: LabChart header keys near the top.
    static bool looksLikeLabChart(std::string_view head);

private:
    ImportOptions m_options;
};

} // namespace sare::storage
