// libFuzzer harness: the EDF/EDF+ reader (our header check, EDFlib for EDF/EDF+C, our
// EDF+D reader). The reader takes a path, so each input is written to one file in a
// per-process scratch directory. ImportError is the expected answer to bad input.
// Inputs starting with 'E' are expanded to headers with many signals (EdfInput.h).

#include "EdfInput.h"
#include "FuzzSupport.h"

#include "core/storage/EdfReader.h"
#include "core/storage/ImportError.h"
#include "core/storage/RecordingReader.h"

#include <QFile>

using namespace sare::storage;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t *data, std::size_t size)
{
    static const sare::fuzz::ScratchFile scratch("fuzz.edf");
    const std::vector<std::uint8_t> file = sare::fuzz::edfFileFromInput(data, size);
    data = file.data();
    size = file.size();
    const std::string_view bytes(reinterpret_cast<const char *>(data), size);
    (void)EdfReader::looksLikeEdf(bytes.substr(0, 4096));
    (void)RecordingReader::detectFormat(bytes.substr(0, 4096), QStringLiteral("fuzz.edf"));

    const QString path = QFile::decodeName(scratch.write(data, size).c_str());
    try {
        const Recording rec = EdfReader().read(path);
        (void)rec;
    } catch (const ImportError &) {
    }
    return 0;
}
