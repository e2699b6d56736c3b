#pragma once
// A status or refusal line that keeps its height: the label reserves room for
// `lines` lines of its font whatever it says, so a message appearing or going
// never moves the buttons and tables around it under the operator's mouse.

#include <QLabel>

namespace sare::ui {

inline void reserveLines(QLabel *label, int lines)
{
    label->setWordWrap(true);
    label->setAlignment(Qt::AlignLeft | Qt::AlignTop);
    const QMargins m = label->contentsMargins();
    label->setMinimumHeight(label->fontMetrics().lineSpacing() * lines + m.top() + m.bottom() +
                            2 * label->margin());
}

} // namespace sare::ui
