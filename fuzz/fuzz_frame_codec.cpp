// libFuzzer harness: the CAN frame codec's decoder on arbitrary frames (id, flags and
// payload; the input format is in FrameInput.h). One codec decodes the whole sequence, so
// counter tracking across frames is exercised. Properties: decode never throws or crashes,
// every rejection says why, and every accepted message re-encodes.

#include "FrameInput.h"

#include <cstdio>
#include <cstdlib>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t *data, std::size_t size)
{
    if (const auto broken = sare::fuzz::decodeAll(sare::fuzz::framesFromInput(data, size))) {
        std::fprintf(stderr, "%s\n", broken->c_str());
        std::abort();
    }
    return 0;
}
