#pragma once
// Reads CSV recordings (DESIGN §10): a header row naming the columns; a
// `time` or `time_s` column in seconds (case-insensitive) gives the sample
// rate, otherwise ImportOptions::fsHz must; every other column is a channel.
//
// Decisions:
// - Separator: ',' by default; ';' or tab when the header row has more of
//   those than commas. Decimal commas are not read ('1,5' is "not a number").
// - Header names may be quoted; a unit in brackets is split off:
//   "EMG L (mV)" or "EMG L [mV]" -> channel "EMG L", unit "mV".
// - The time column must be uniform: each step within ±50 % of the mean step
//   and no sample drifting more than half a step from the uniform grid, else an
//   error naming the line. The rate is (rows - 1) / (last - first time). With
//   both a time column and fsHz, they must agree within 0.1 %.
// - Empty fields and "NaN" are gaps (NaN, counted in Channel::gapSamples);
//   other text is an error naming line and column. Empty lines may only trail.
// - A first row of numbers only is data, not a header: with fsHz it is read
//   as channels "Column 1", "Column 2", ... (no time column); without fsHz it
//   is an error saying so. It is never dropped as a header.
// - A UTF-8 byte order mark is skipped. More than ImportOptions::maxSamples
//   samples is an error naming the line, not an exhausted memory.

#include "core/storage/ImportOptions.h"
#include "core/storage/Recording.h"

#include <string_view>

namespace sare::storage {

class TextFile;

class CsvReader {
public:
    explicit CsvReader(ImportOptions options = {});

    Recording read(const QString &path) const; // throws ImportError
    Recording parse(std::string_view text, const QString &sourceName) const;
    // The bytes of an opened input (a mapped file is kept resident only where it is being read).
    Recording parse(const TextFile &file) const;

private:
    ImportOptions m_options;
};

} // namespace sare::storage
