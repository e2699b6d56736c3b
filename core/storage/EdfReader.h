#pragma once
// Reads EDF and EDF+ (EDF+C) files through EDFlib, EDF+D through
// EdfDiscontinuousReader (EDFlib 1.23 does not open those):
// every ordinary signal becomes a Channel with its own rate, physical unit and
// declared physical range (inverted ranges, physical minimum above maximum,
// keep their negative gain: EDFlib scales with (pmax - pmin) / (dmax - dmin));
// "EDF Annotations" become events; a file with annotations only gives a
// Recording with no channels. The sub-second start of EDF+ is kept.
//
// Before EDFlib opens the file its header is checked here, so a damaged file
// gets a message naming the field or the data record:
//   "x.edf: record 523: file ends 12 bytes into the record (296 bytes each) ..."
// EDF+D: records are joined into continuous channels and each jump in the
// records' start times is kept in Recording::blocks.
// More than ImportOptions::maxSamples samples is refused before any is decoded.

#include "core/storage/ImportOptions.h"
#include "core/storage/Recording.h"

#include <string_view>

namespace sare::storage {

class EdfReader {
public:
    explicit EdfReader(ImportOptions options = {});

    Recording read(const QString &path) const; // throws ImportError

    // Content sniffing: the version field "0       " and a header-size field
    // that matches the signal count.
    static bool looksLikeEdf(std::string_view head);

private:
    Recording readChecked(const QString &path) const;

    ImportOptions m_options;
};

} // namespace sare::storage
