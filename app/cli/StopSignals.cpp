#include "app/cli/StopSignals.h"

#include <atomic>
#include <csignal>

namespace sare::cli {

namespace {
std::atomic<int> g_signal{0};
static_assert(std::atomic<int>::is_always_lock_free, "used from a signal handler");

extern "C" void onStopSignal(int signal)
{
    int none = 0;
    g_signal.compare_exchange_strong(none, signal);
}
} // namespace

void StopSignals::install()
{
    struct sigaction action {};
    action.sa_handler = onStopSignal;
    sigemptyset(&action.sa_mask);
    for (int s : {SIGINT, SIGTERM, SIGHUP}) {
        // An ignored signal stays ignored: `nohup sare record ...` and background jobs rely on it.
        struct sigaction inherited {};
        if (sigaction(s, nullptr, &inherited) == 0 && inherited.sa_handler == SIG_IGN)
            continue;
        sigaction(s, &action, nullptr);
    }
}

int StopSignals::received()
{
    return g_signal.load();
}

} // namespace sare::cli
