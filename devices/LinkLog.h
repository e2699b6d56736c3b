#pragma once
// Logging category of the suit link (DESIGN: one per subsystem, warnings by default; more with
// QT_LOGGING_RULES="sare.link.debug=true").

#include <QLoggingCategory>

namespace sare::devices {
Q_DECLARE_LOGGING_CATEGORY(lcLink)
}
