// libFuzzer harness: the LabChart text reader (in-memory parse(), the same code read()
// runs on the mapped file). ImportError is the expected answer to bad input.

#include "core/storage/ImportError.h"
#include "core/storage/LabChartTextReader.h"

using namespace sare::storage;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t *data, std::size_t size)
{
    const std::string_view text(reinterpret_cast<const char *>(data), size);
    (void)LabChartTextReader::looksLikeLabChart(text.substr(0, 4096));
    try {
        const Recording rec = LabChartTextReader().parse(text, QStringLiteral("fuzz.txt"));
        (void)rec;
    } catch (const ImportError &) {
    }
    return 0;
}
