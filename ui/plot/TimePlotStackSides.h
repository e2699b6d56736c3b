#pragma once
// TimePlotStack's two value sides as indices and as Qwt's axes (shared by its source files).

#include "ui/plot/TimePlotStack.h"

#include <qwt_axis_id.h>

namespace sare::ui {

inline int sideIndex(TimePlotStack::Side side)
{
    return side == TimePlotStack::Side::Left ? 0 : 1;
}
inline QwtAxisId axisOf(TimePlotStack::Side side)
{
    return side == TimePlotStack::Side::Left ? QwtAxis::YLeft : QwtAxis::YRight;
}

} // namespace sare::ui
