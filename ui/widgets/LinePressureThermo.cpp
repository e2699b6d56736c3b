#include "ui/widgets/LinePressureThermo.h"

#include <QEvent>
#include <QLabel>
#include <QVBoxLayout>
#include <cmath>
#include <qwt_thermo.h>

namespace sare::ui {

LinePressureThermo::LinePressureThermo(QWidget *parent) : QWidget(parent)
{
    setObjectName(QStringLiteral("linePressureThermo"));
    m_title = new QLabel(this);
    m_thermo = new QwtThermo(this);
    m_thermo->setOrientation(Qt::Horizontal);
    m_thermo->setScalePosition(QwtThermo::TrailingScale);
    m_thermo->setOriginMode(QwtThermo::OriginMinimum);
    m_thermo->setAlarmEnabled(true);
    m_thermo->setSpacing(2);
    auto *layout = new QVBoxLayout(this);
    layout->setContentsMargins(0, 0, 0, 0);
    layout->setSpacing(0);
    layout->addWidget(m_title);
    layout->addWidget(m_thermo);
    setLimit(4.5);
    setValue(std::nan(""));
    applyLook();
}

void LinePressureThermo::setLimit(double limitMpa)
{
    if (!(limitMpa > 0.0) || limitMpa == m_limitMpa)
        return;
    m_limitMpa = limitMpa;
    m_thermo->setScale(0.0, 1.25 * limitMpa);
    m_thermo->setAlarmLevel(limitMpa);
    m_title->setText(tr("Line pressure against its %1 MPa limit").arg(limitMpa, 0, 'f', 2));
}

void LinePressureThermo::setValue(double mpa)
{
    m_thermo->setValue(std::isfinite(mpa) ? mpa : 0.0);
}

double LinePressureThermo::value() const
{
    return m_thermo->value();
}

bool LinePressureThermo::isAlarmed() const
{
    return m_thermo->value() >= m_thermo->alarmLevel();
}

void LinePressureThermo::applyLook()
{
    // The Live screen's line-pressure colour, and the fault's red past the limit.
    m_thermo->setFillBrush(QColor(200, 90, 170));
    m_thermo->setAlarmBrush(QColor(214, 60, 60));
    m_thermo->setPipeWidth(fontMetrics().height() / 2);
    m_thermo->setFont(font());
}

void LinePressureThermo::changeEvent(QEvent *event)
{
    if (event->type() == QEvent::FontChange || event->type() == QEvent::PaletteChange)
        applyLook();
    QWidget::changeEvent(event);
}

} // namespace sare::ui
