#pragma once
// Where an actuator that follows the host's commands would be: the reference the tracking-error
// check compares the reported position with (DESIGN §6, "position tracking error").
//
// A command only moves the actuator once it is on the bus, and a status only shows the commands
// that reached the node before it was sent. So each command is applied at the time it went out
// (`sent`), and a status is judged against the commands on the bus at its own time: a host that
// was not scheduled for a while and then works through a backlog of statuses judges them against
// what the node had been told then, not against the newer command it has just written. The
// reference then moves toward each command's target at its speed limit, as a node within its
// limits does, so a setpoint that jumped ahead while the host stalled is no error of the node's.
// See docs/architecture.md, "Tracking error".
//
// Fixed-size state: it runs on the CAN thread without allocating.

#include "core/control/SuitSignals.h"

#include <array>
#include <optional>

namespace sare::control {

class CommandReference {
public:
    // The controller made this command at `issuedUs`; until sent() says otherwise it counts as
    // on the bus from then.
    void issued(const ActuatorCommand &command, TimeUs issuedUs);
    // The newest issued command went out at `busUs` (never earlier than it was issued).
    void sent(TimeUs busUs);
    // The reference stroke at a status's time, with the commands on the bus by then applied;
    // nothing when the command in force is not a Position command (Hold and Home let the node
    // move by itself). `actualMm` is the status's position: a Position command that follows
    // another mode starts the reference from where the node last was.
    std::optional<double> strokeAt(TimeUs timeUs, double actualMm);

private:
    struct Pending {
        ActuatorCommand command;
        TimeUs busUs = 0;
    };
    void apply(const Pending &pending);
    void advanceTo(TimeUs timeUs);

    // Commands written but not yet seen by any status: half a second of them at the SKS's
    // 500 Hz (a 150 ms host stall leaves about 75). Were it ever full, the oldest takes force
    // at once, at the time it went out.
    static constexpr int kCapacity = 256;
    std::array<Pending, kCapacity> m_pending{};
    int m_first = 0;
    int m_count = 0;

    bool m_following = false; // a Position command is in force
    ActuatorCommand m_command;
    double m_strokeMm = 0.0;
    TimeUs m_timeUs = 0;
    std::optional<double> m_lastActualMm;
};

} // namespace sare::control
