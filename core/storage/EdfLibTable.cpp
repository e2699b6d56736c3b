#include "core/storage/EdfLibTable.h"

namespace sare::storage {

std::mutex &edflibTable()
{
    static std::mutex m;
    return m;
}

} // namespace sare::storage
