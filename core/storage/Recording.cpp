#include "core/storage/Recording.h"

#include <algorithm>
#include <cmath>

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

SampleExtremes sampleExtremes(const Channel &channel)
{
    SampleExtremes e;
    bool any = false;
    for (const double v : channel.samples) {
        if (!std::isfinite(v))
            continue;
        if (!any) {
            e.min = e.max = v;
            any = true;
        } else {
            e.min = std::min(e.min, v);
            e.max = std::max(e.max, v);
        }
    }
    return e;
}

} // namespace sare::storage
