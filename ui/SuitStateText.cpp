#include "ui/SuitStateText.h"

#include <QCoreApplication>

namespace sare::ui {

QString displayName(control::ControllerState state)
{
    switch (state) {
    case control::ControllerState::Disarmed: return QCoreApplication::translate("SuitState", "Disarmed");
    case control::ControllerState::Armed: return QCoreApplication::translate("SuitState", "Armed");
    case control::ControllerState::Following: return QCoreApplication::translate("SuitState", "Following");
    case control::ControllerState::Assisting: return QCoreApplication::translate("SuitState", "Assisting");
    case control::ControllerState::Fault: return QCoreApplication::translate("SuitState", "Fault");
    case control::ControllerState::ReturningHome:
        return QCoreApplication::translate("SuitState", "Returning home");
    case control::ControllerState::EStop: return QCoreApplication::translate("SuitState", "E-stop");
    case control::ControllerState::Repressurising:
        return QCoreApplication::translate("SuitState", "Re-pressurising");
    }
    return QCoreApplication::translate("SuitState", "Unknown");
}

QColor stateColour(control::ControllerState state)
{
    // The one palette of controller states: the strip's badge, the live view's state readout and
    // band, the connection and fault screens all take their colour from here, so a colour means the
    // same state everywhere. Each is dark enough for white words on it (badgeStyle).
    switch (state) {
    case control::ControllerState::Disarmed: return QColor(0x54, 0x6e, 0x7a);       // blue grey
    case control::ControllerState::Armed: return QColor(0x15, 0x65, 0xc0);          // blue
    case control::ControllerState::Following: return QColor(0x2e, 0x7d, 0x32);      // green
    case control::ControllerState::Assisting: return QColor(0xb2, 0x5e, 0x00);      // amber
    case control::ControllerState::Repressurising: return QColor(0x00, 0x79, 0x6b); // teal
    case control::ControllerState::ReturningHome: return QColor(0x6a, 0x1b, 0x9a);  // purple
    case control::ControllerState::Fault: return QColor(0xc6, 0x28, 0x28);          // red
    case control::ControllerState::EStop: return QColor(0x8e, 0x00, 0x00);          // dark red
    }
    return noLinkColour();
}

QColor noLinkColour()
{
    return QColor(0x61, 0x61, 0x61); // neutral grey: no state is known
}

QString faultSentence(control::FaultCode code)
{
    return QCoreApplication::translate("FaultCode", control::describe(code));
}

QString faultQuantity(control::FaultCode code, double value)
{
    using control::FaultCode;
    switch (code) {
    case FaultCode::SensorSilence:
    case FaultCode::SensorFrozen:
    case FaultCode::ActuatorStatusLost:
        return QCoreApplication::translate("FaultCode", "%1 ms").arg(value, 0, 'f', 0);
    case FaultCode::SensorOutOfRange:
        return QCoreApplication::translate("FaultCode", "%1 kPa").arg(value, 0, 'f', 1);
    case FaultCode::OverPressure:
        return QCoreApplication::translate("FaultCode", "%1 MPa").arg(value, 0, 'f', 2);
    case FaultCode::OverThrust: return QCoreApplication::translate("FaultCode", "%1 N").arg(value, 0, 'f', 0);
    case FaultCode::TrackingError:
        return QCoreApplication::translate("FaultCode", "%1 mm").arg(value, 0, 'f', 1);
    case FaultCode::LinkErrors:
        return QCoreApplication::translate("FaultCode", "%1 frames").arg(value, 0, 'f', 0);
    case FaultCode::SensorNodeFault:
    case FaultCode::ActuatorFault:
        return QCoreApplication::translate("FaultCode", "bits 0x%1")
            .arg(quint32(value), 2, 16, QLatin1Char('0'));
    case FaultCode::EStop:
        return QCoreApplication::translate("FaultCode",
                                           control::toString(static_cast<control::EStopSource>(int(value))));
    case FaultCode::None: break;
    }
    return QString::number(value);
}

QString badgeStyle(const QColor &background)
{
    return QStringLiteral(
               "background:%1; color:white; font-weight:bold; border-radius:6px; padding:4px 10px;")
        .arg(background.name());
}

} // namespace sare::ui
