#pragma once
// Reserving memory for decoded samples. A large import writes hundreds of
// megabytes of fresh doubles; with 4 KiB pages each first write is a page
// fault, and on virtual machines those faults took more CPU time than parsing
// the text. Asking for transparent huge pages (the common "madvise" THP
// setting grants them only on request) makes that 512x fewer faults.

#include <cstddef>
#include <vector>

namespace sare::storage {

// v.reserve(n), then advises huge pages for the reserved block when it is large.
void reserveSamples(std::vector<double> &v, std::size_t n);

} // namespace sare::storage
