#pragma once
// Opens any recording the importers know: picks the format from the file's
// content (EDF header, LabChart header keys, else CSV), or uses the one the
// caller names, and hands the file to that reader.

#include "core/storage/ImportOptions.h"
#include "core/storage/Recording.h"

#include <string_view>

namespace sare::storage {

class RecordingReader {
public:
    explicit RecordingReader(ImportOptions options = {});

    // Throws ImportError (file, line/record, field) on any problem.
    Recording read(const QString &path) const;

    // Detection from content: an EDF header ("0       " version and a header
    // size matching the signal count), LabChart keys (Interval=, ChannelTitle=)
    // in the first lines, otherwise CSV. A file named *.edf whose content is not
    // EDF is still given to the EDF reader, so its message says why. Binary
    // content that is not EDF is an error rather than a CSV full of garbage.
    static ImportFormat detectFormat(const QString &path);
    static ImportFormat detectFormat(std::string_view head, const QString &fileName);

    // The channel a caller asked for (name, or 1-based index); an ImportError
    // listing the channels that exist when there is none.
    static const Channel &requireChannel(const Recording &recording, const QString &nameOrIndex);

private:
    ImportOptions m_options;
};

} // namespace sare::storage
