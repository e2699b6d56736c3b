// libFuzzer harness: the CSV reader (in-memory parse(), the same code read() runs on the
// mapped file), once without and once with a given sample rate, since a CSV without a
// time column takes the other path. ImportError is the expected answer to bad input.

#include "core/storage/CsvReader.h"
#include "core/storage/ImportError.h"

using namespace sare::storage;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t *data, std::size_t size)
{
    const std::string_view text(reinterpret_cast<const char *>(data), size);
    for (const double fsHz : {0.0, 1000.0}) {
        ImportOptions options;
        options.fsHz = fsHz;
        try {
            const Recording rec = CsvReader(options).parse(text, QStringLiteral("fuzz.csv"));
            (void)rec;
        } catch (const ImportError &) {
        }
    }
    return 0;
}
