#pragma once
// EDF+D (discontinuous) files, which EDFlib 1.23 refuses to open: decoded here
// from the header and the records. Samples of all records are joined into
// continuous channels (as LabChart blocks are); every record whose start (its
// time-keeping annotation) does not follow the previous record directly
// starts a RecordingBlock with its real start time. Annotation onsets are
// mapped onto the joined timeline through the block they fall in.

#include "core/storage/EdfHeader.h"
#include "core/storage/ImportOptions.h"
#include "core/storage/Recording.h"

namespace sare::storage {

class EdfDiscontinuousReader {
public:
    explicit EdfDiscontinuousReader(ImportOptions options = {});

    // header: EdfHeader::read of the same file (already checked against the file size).
    Recording read(const EdfHeader &header) const; // throws ImportError

private:
    ImportOptions m_options;
};

} // namespace sare::storage
