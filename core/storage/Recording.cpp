#include "core/storage/Recording.h"

namespace sare::storage {

const Channel *Recording::findChannel(const QString &nameOrIndex) const
{
    for (const Channel &c : channels) {
        if (c.name == nameOrIndex)
            return &c;
    }
    bool isNumber = false;
    const int index = nameOrIndex.toInt(&isNumber);
    if (isNumber && index >= 1 && index <= int(channels.size()))
        return &channels[std::size_t(index - 1)];
    return nullptr;
}

} // namespace sare::storage
