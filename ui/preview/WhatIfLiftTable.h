#pragma once
// The what-if preview's table: per lift shown, when the active and the staged set would have
// activated and released (seconds after the lift's start) and how long each would have assisted,
// with the difference staged - active. "never" where a set does not assist in that lift.

#include "ui/preview/WhatIfComputation.h"

#include <QTableWidget>

namespace sare::ui {

class WhatIfLiftTable : public QTableWidget {
    Q_OBJECT
public:
    enum Column { Lift, Activation, Release, Assisting, Difference, ColumnCount };
    explicit WhatIfLiftTable(QWidget *parent = nullptr);

    void setOutcome(const WhatIfOutcome &outcome);
};

} // namespace sare::ui
