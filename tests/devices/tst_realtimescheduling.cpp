// RealTimeScheduling on real threads: granted SCHED_FIFO (and the memory lock, released after)
// where the process may have it, a refusal named in words where it may not, the broker (rtkit's
// seam) asked only then, and the switches that turn it off. The refusal is produced for real: a
// thread that drops its own CAP_SYS_NICE (capabilities are per thread) under RLIMIT_RTPRIO 0.
#include "devices/runtime/RealTimeScheduling.h"

#include <QFile>
#include <QtTest>
#include <condition_variable>
#include <functional>
#include <linux/capability.h>
#include <mutex>
#include <pthread.h>
#include <sched.h>
#include <sys/resource.h>
#include <sys/syscall.h>
#include <thread>
#include <unistd.h>

#if defined(__SANITIZE_ADDRESS__) || defined(__SANITIZE_THREAD__)
constexpr bool kSanitized = true; // their shadow memory is no place for mlockall
#else
constexpr bool kSanitized = false;
#endif

using namespace sare::runtime;

namespace {

// Runs f on a new thread and waits for it: the scheduling policy belongs to that thread only.
template <typename F> void onOwnThread(F f)
{
    std::thread(f).join();
}

int lockedKiB()
{
    QFile status(QStringLiteral("/proc/self/status"));
    if (!status.open(QIODevice::ReadOnly))
        return -1;
    for (const QByteArray &line : status.readAll().split('\n'))
        if (line.startsWith("VmLck:"))
            return line.mid(6).trimmed().split(' ').first().toInt();
    return -1;
}

bool dropSysNiceOnThisThread()
{
    __user_cap_header_struct header{_LINUX_CAPABILITY_VERSION_3, 0};
    __user_cap_data_struct data[2]{};
    if (syscall(SYS_capget, &header, data) != 0)
        return false;
    data[CAP_SYS_NICE / 32].effective &= ~(1u << (CAP_SYS_NICE % 32));
    return syscall(SYS_capset, &header, data) == 0;
}

// rtkit's part played by a thread that keeps its privileges: it makes another thread real-time,
// as the daemon does from its own process.
class HelperBroker final : public RealTimeBroker {
public:
    explicit HelperBroker(bool grant) : m_grant(grant), m_thread([this] { serve(); }) {}
    ~HelperBroker() override
    {
        {
            const std::lock_guard lock(m_mutex);
            m_stop = true;
        }
        m_wake.notify_all();
        m_thread.join();
    }
    QString name() const override { return QStringLiteral("test-broker"); }
    bool makeThreadRealtime(std::int64_t threadId, int priority, QString *why) override
    {
        ++calls;
        if (!m_grant) {
            *why = QStringLiteral("no system bus");
            return false;
        }
        std::unique_lock lock(m_mutex);
        m_job = [threadId, priority] {
            sched_param p{};
            p.sched_priority = priority;
            return sched_setscheduler(pid_t(threadId), SCHED_FIFO, &p) == 0;
        };
        m_wake.notify_all();
        m_wake.wait(lock, [this] { return !m_job; });
        if (!m_ok)
            *why = QStringLiteral("helper refused");
        return m_ok;
    }
    int calls = 0;

private:
    void serve()
    {
        std::unique_lock lock(m_mutex);
        while (!m_stop) {
            m_wake.wait(lock, [this] { return m_stop || bool(m_job); });
            if (m_job) {
                m_ok = m_job();
                m_job = nullptr;
                m_wake.notify_all();
            }
        }
    }
    const bool m_grant;
    std::mutex m_mutex;
    std::condition_variable m_wake;
    std::function<bool()> m_job;
    bool m_ok = false;
    bool m_stop = false;
    std::thread m_thread;
};

// A thread without CAP_SYS_NICE under RLIMIT_RTPRIO 0: SCHED_FIFO must be refused there.
struct Unprivileged {
    Unprivileged()
    {
        getrlimit(RLIMIT_RTPRIO, &saved);
        rlimit none{0, saved.rlim_max};
        setrlimit(RLIMIT_RTPRIO, &none);
    }
    ~Unprivileged() { setrlimit(RLIMIT_RTPRIO, &saved); }
    rlimit saved{};
};

} // namespace

class TestRealTimeScheduling : public QObject {
    Q_OBJECT
private Q_SLOTS:
    void testDisabledAsksForNothing()
    {
        RealTimeRequest request;
        request.enabled = false;
        RealTimeGrant g;
        onOwnThread([&] { g = RealTimeScheduling(request).grant(); });
        QVERIFY(!g.requested);
        QVERIFY(!g.granted);
        QCOMPARE(g.reason, QStringLiteral("not requested"));
    }

    void testEnvironmentVariableDisables()
    {
        qputenv("SARE_NO_REALTIME", "1");
        RealTimeGrant g;
        onOwnThread([&] { g = RealTimeScheduling(RealTimeRequest{}).grant(); });
        qunsetenv("SARE_NO_REALTIME");
        QVERIFY(!g.requested);
        QVERIFY(g.reason.contains(QStringLiteral("SARE_NO_REALTIME")));
    }

    void testGrantsFifoAndLocksMemoryWherePermitted()
    {
        RealTimeRequest request;
        request.lockMemory = !kSanitized;
        RealTimeGrant g;
        int policy = -1, lockedDuring = -1;
        sched_param param{};
        onOwnThread([&] {
            RealTimeScheduling rt(request);
            g = rt.grant();
            pthread_getschedparam(pthread_self(), &policy, &param);
            lockedDuring = lockedKiB();
        });
        if (!g.granted)
            QSKIP(qPrintable(QStringLiteral("not permitted here: ") + g.reason));
        QVERIFY(g.requested);
        QCOMPARE(policy, SCHED_FIFO);
        QCOMPARE(param.sched_priority, 50);
        QCOMPARE(g.policy, QStringLiteral("SCHED_FIFO"));
        QCOMPARE(g.priority, 50);
        QCOMPARE(g.via, QStringLiteral("pthread"));
        if (kSanitized)
            return;
        QVERIFY2(g.memoryLocked, qPrintable(g.reason));
        QVERIFY(lockedDuring > 256); // at least the prefaulted stack
        QCOMPARE(lockedKiB(), 0);    // released with the last holder
    }

    void testRefusalIsNamedAndTheBrokerAsked()
    {
        Unprivileged unprivileged;
        HelperBroker refusing(false);
        RealTimeRequest request;
        request.broker = &refusing;
        RealTimeGrant g;
        bool dropped = false;
        onOwnThread([&] {
            dropped = dropSysNiceOnThisThread();
            g = RealTimeScheduling(request).grant();
        });
        if (!dropped)
            QSKIP("cannot drop CAP_SYS_NICE here");
        QVERIFY(g.requested);
        QVERIFY(!g.granted);
        QVERIFY(!g.memoryLocked);
        QCOMPARE(g.policy, QStringLiteral("SCHED_OTHER"));
        QCOMPARE(refusing.calls, 1);
        QVERIFY2(g.reason.contains(QStringLiteral("Operation not permitted")), qPrintable(g.reason));
        QVERIFY2(g.reason.contains(QStringLiteral("test-broker: no system bus")), qPrintable(g.reason));
        QVERIFY(RealTimeScheduling::describe(g).startsWith(QStringLiteral("refused")));
    }

    void testBrokerGrantsWhenTheSchedulerRefuses()
    {
        Unprivileged unprivileged;
        HelperBroker granting(true);
        RealTimeRequest request;
        request.broker = &granting;
        request.lockMemory = false;
        RealTimeGrant g;
        bool dropped = false;
        int policy = -1;
        sched_param param{};
        onOwnThread([&] {
            dropped = dropSysNiceOnThisThread();
            g = RealTimeScheduling(request).grant();
            pthread_getschedparam(pthread_self(), &policy, &param);
        });
        if (!dropped)
            QSKIP("cannot drop CAP_SYS_NICE here");
        if (!g.granted)
            QSKIP(qPrintable(QStringLiteral("the helper may not grant here either: ") + g.reason));
        QCOMPARE(granting.calls, 1);
        QCOMPARE(g.via, QStringLiteral("test-broker"));
        QCOMPARE(policy, SCHED_FIFO);
        QCOMPARE(g.priority, 50);
        QVERIFY2(g.reason.isEmpty(), qPrintable(g.reason));
    }
};

QTEST_GUILESS_MAIN(TestRealTimeScheduling)
#include "tst_realtimescheduling.moc"
