#pragma once
// The MSAM line pressure against its limit, as a QwtThermo under the Live
// screen's readouts: how close the fluid is to line_pressure_limit_mpa, where
// the controller latches an over-pressure fault (docs/architecture.md, "Safe
// state per fault"), reads at a glance where the number alone does not.

#include <QWidget>

class QLabel;
class QwtThermo;

namespace sare::ui {

class LinePressureThermo : public QWidget {
    Q_OBJECT
public:
    explicit LinePressureThermo(QWidget *parent = nullptr);

    // The over-pressure limit: the scale reaches a quarter past it and the fill turns red beyond.
    void setLimit(double limitMpa);
    double limit() const { return m_limitMpa; }
    // NaN empties the bar (no data).
    void setValue(double mpa);
    double value() const;
    bool isAlarmed() const;

    QwtThermo *thermo() const { return m_thermo; }

protected:
    void changeEvent(QEvent *event) override;

private:
    void applyLook();

    QwtThermo *m_thermo = nullptr;
    QLabel *m_title = nullptr;
    double m_limitMpa = 0.0;
};

} // namespace sare::ui
