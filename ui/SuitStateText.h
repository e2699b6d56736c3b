#pragma once
// How the GUI names suit states to the operator: words first, a colour as a
// second cue (never colour alone), shared by the safety strip, the connection
// and the fault screens so every screen says the same thing.

#include "core/control/ControllerState.h"
#include "core/control/FaultCode.h"

#include <QColor>
#include <QString>

namespace sare::ui {

QString displayName(control::ControllerState state);
// The one colour of each controller state, wherever the GUI shows it.
QColor stateColour(control::ControllerState state);
// No session, or a link that never came up: no controller state is known.
QColor noLinkColour();
// FaultCode's sentence, through tr().
QString faultSentence(control::FaultCode code);
// "412 ms", "3.2 MPa": a fault's value or limit in the unit of the parameter it broke.
QString faultQuantity(control::FaultCode code, double value);
// Style sheet of a label that shows one word on a coloured background (white text on both palettes).
QString badgeStyle(const QColor &background);

} // namespace sare::ui
