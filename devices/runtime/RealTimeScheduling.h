#pragma once
// Real-time scheduling for the link thread (DESIGN §3 "Real-time", §11): the controller must
// react within 50 µs at p99 under CPU load, which a SCHED_OTHER thread cannot promise once
// other runnable threads share its core (the scheduler gives each a slice of milliseconds).
//
// A RealTimeScheduling made on a thread asks for that thread:
// 1. SCHED_FIFO at a moderate priority (50 of 1..99: above every normal thread, below the
//    kernel's own watchdog and migration threads at 99) through pthread_setschedparam, which
//    needs CAP_SYS_NICE or an RLIMIT_RTPRIO at least that high;
// 2. where that is refused (EPERM), a RealTimeBroker if one is given: the seam for rtkit
//    (org.freedesktop.RealtimeKit1.MakeThreadRealtime over the D-Bus system bus), which grants
//    unprivileged desktop processes a capped priority. No broker is built here: the machines
//    this was written on have no system bus to verify a D-Bus client against;
// 3. once granted, locked memory (see lockMemory() in the .cpp for what is locked and why not
//    all future memory).
// It reports what was granted, in words where refused. The policy stays with the thread (the
// link thread is one-use and ends with its session); the memory lock is released when the last
// RealTimeScheduling that holds it goes.

#include <QString>
#include <cstdint>

namespace sare::runtime {

struct RealTimeGrant {
    bool requested = false;
    bool granted = false;                           // the thread runs SCHED_FIFO (or SCHED_RR)
    QString policy = QStringLiteral("SCHED_OTHER"); // as read back from the thread
    int priority = 0;
    bool memoryLocked = false;
    QString via;    // "pthread" or the broker's name, when granted
    QString reason; // why something was not granted, errno in words; empty when all was
};

// rtkit's place: makes another thread real-time on the caller's behalf.
class RealTimeBroker {
public:
    virtual ~RealTimeBroker() = default;
    virtual QString name() const = 0;
    // `threadId` is the kernel's thread id (gettid). False with *why when refused.
    virtual bool makeThreadRealtime(std::int64_t threadId, int priority, QString *why) = 0;
};

struct RealTimeRequest {
    bool enabled = true;
    int priority = 50;
    bool lockMemory = true;
    RealTimeBroker *broker = nullptr; // asked when the scheduler refuses; none by default
};

class RealTimeScheduling {
public:
    // On the thread to schedule. SARE_NO_REALTIME in the environment disables it like
    // request.enabled = false.
    explicit RealTimeScheduling(const RealTimeRequest &request);
    ~RealTimeScheduling(); // any thread
    RealTimeScheduling(const RealTimeScheduling &) = delete;
    RealTimeScheduling &operator=(const RealTimeScheduling &) = delete;

    const RealTimeGrant &grant() const { return m_grant; }

    static RealTimeGrant notRequested(const QString &why);
    static QString describe(const RealTimeGrant &grant); // one line for people

private:
    void lockMemory();

    RealTimeGrant m_grant;
    bool m_holdsMemoryLock = false;
};

} // namespace sare::runtime
