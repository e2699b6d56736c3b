#pragma once
// The checks and EDFlib header settings behind EdfRecorder::open: every field
// EDF limits (ASCII, lengths, 16-bit digital range, whole samples per record)
// is checked before a file is created, so a bad setup never leaves a file.

#include "core/storage/EdfChannelSpec.h"

#include <QString>
#include <vector>

namespace sare::storage {

// Empty when the recording can be written, else a message naming the file, channel and field.
QString checkRecordingSetup(const QString &path, const std::vector<EdfChannelSpec> &channels,
                            const EdfRecordingInfo &info, const EdfRecorderOptions &options);

// Applies the channels (samplesPerRecord[i] samples of channel i per record) and the
// header fields to an EDFlib write handle before the first sample; false if EDFlib refuses.
bool applyEdfHeader(int handle, const std::vector<EdfChannelSpec> &channels,
                    const std::vector<int> &samplesPerRecord, const EdfRecordingInfo &info,
                    const EdfRecorderOptions &options);

} // namespace sare::storage
