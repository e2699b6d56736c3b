#pragma once
// A half-open run of sample indices [begin, end) within one channel.

#include <cstddef>

namespace sare::emg {

struct SampleRange {
    std::size_t begin = 0;
    std::size_t end = 0; // one past the last sample

    std::size_t size() const { return end > begin ? end - begin : 0; }
    bool empty() const { return end <= begin; }
    bool operator==(const SampleRange &) const = default;
};

} // namespace sare::emg
