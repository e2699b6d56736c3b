#pragma once
// What the suit panel needs from whatever runs the suit (the composition root
// adapts the link and the controller host to it), so the widgets know no
// device class. Every call must be safe from the GUI thread and return at
// once: requests are applied on the control thread.

#include <QString>

namespace sare::ui {

struct SuitStatusSnapshot {
    QString linkText; // "connected to sim:35468", "bus lost; reconnecting..."
    bool linkUp = false;
    bool sksOnline = false;
    bool actuatorOnline = false;
    QString
        controllerState; // "Disarmed", "Armed", "Following", "Assisting", "Fault", "Returning home", "E-stop"
    QString faultText;   // empty when no fault is latched
    QString lastRefusal; // why the last operator request was refused, if it was
    double busLoadPercent = 0.0;
    quint64 framesRejected = 0;
    double reactionP99Ms = -1.0; // < 0 when not measured yet
};

class SuitControlPort {
public:
    virtual ~SuitControlPort() = default;
    virtual void requestArm() = 0;
    virtual void requestDisarm() = 0;
    virtual void requestAcknowledge() = 0;
    virtual void requestEmergencyStop() = 0;
    virtual SuitStatusSnapshot status() const = 0;
};

} // namespace sare::ui
