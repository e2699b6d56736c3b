// libFuzzer harness: the DBC parser on arbitrary text. A DbcParseError is the expected
// answer to bad input; anything else escaping (or a sanitizer report) is a find.

#include "devices/DbcParser.h"

using namespace sare::devices;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t *data, std::size_t size)
{
    const QByteArray text(reinterpret_cast<const char *>(data), qsizetype(size));
    try {
        const DbcFile dbc = parseDbc(text, QStringLiteral("fuzz.dbc"));
        for (const DbcMessage &m : dbc.messages) {
            (void)dbc.message(m.id);
            for (const DbcSignal &s : m.signalList)
                (void)m.signal(s.name);
        }
    } catch (const DbcParseError &) {
    }
    return 0;
}
