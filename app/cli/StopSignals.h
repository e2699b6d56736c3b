#pragma once
// SIGINT, SIGTERM and SIGHUP ask a long command (sare simulate) to stop at its next step and
// close what it writes cleanly, instead of killing the process with an unclosed EDF+ file.
// The handler only stores the signal number (async-signal-safe); the command polls it.

namespace sare::cli {

class StopSignals {
public:
    static void install(); // once, before the long work starts
    static int received(); // 0, or the first signal that asked to stop
};

} // namespace sare::cli
