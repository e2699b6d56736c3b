#include "devices/runtime/RealTimeScheduling.h"

#include <QMutex>
#include <cerrno>
#include <cstring>
#include <pthread.h>
#include <sched.h>
#include <sys/mman.h>
#include <sys/resource.h>
#include <system_error>
#include <unistd.h>

namespace sare::runtime {

namespace {

QString errnoWords(int error)
{
    return QString::fromStdString(std::generic_category().message(error));
}

QString policyName(int policy)
{
    switch (policy) {
    case SCHED_FIFO: return QStringLiteral("SCHED_FIFO");
    case SCHED_RR: return QStringLiteral("SCHED_RR");
    case SCHED_OTHER: return QStringLiteral("SCHED_OTHER");
    case SCHED_BATCH: return QStringLiteral("SCHED_BATCH");
    case SCHED_IDLE: return QStringLiteral("SCHED_IDLE");
    }
    return QStringLiteral("policy %1").arg(policy);
}

void readBack(RealTimeGrant &g)
{
    int policy = SCHED_OTHER;
    sched_param param{};
    if (pthread_getschedparam(pthread_self(), &policy, &param) != 0)
        return;
    g.policy = policyName(policy);
    g.priority = param.sched_priority;
    g.granted = policy == SCHED_FIFO || policy == SCHED_RR;
}

// The stack the control path will use, touched now so that no page of it is first faulted in
// on the control path (and, with the lock, none is ever paged out).
[[gnu::noinline]] void prefaultStack()
{
    constexpr std::size_t kBytes = 256 * 1024; // far above the control path's depth
    unsigned char stack[kBytes];
    volatile unsigned char *page = stack; // volatile: the stores are not optimised away
    for (std::size_t i = 0; i < kBytes; i += 4096)
        page[i] = 0;
}

// Process-wide: mlockall/munlockall act on the whole process, so several sessions share one lock.
QMutex g_lockMutex;
int g_lockHolders = 0;

} // namespace

RealTimeGrant RealTimeScheduling::notRequested(const QString &why)
{
    RealTimeGrant g;
    g.reason = why;
    return g;
}

RealTimeScheduling::RealTimeScheduling(const RealTimeRequest &request)
{
    if (!request.enabled) {
        m_grant = notRequested(QStringLiteral("not requested"));
        return;
    }
    if (qEnvironmentVariableIsSet("SARE_NO_REALTIME")) {
        m_grant = notRequested(QStringLiteral("disabled by SARE_NO_REALTIME"));
        return;
    }
    m_grant.requested = true;
    sched_param param{};
    param.sched_priority = request.priority;
    const int error = pthread_setschedparam(pthread_self(), SCHED_FIFO, &param);
    if (error == 0) {
        m_grant.via = QStringLiteral("pthread");
    } else {
        rlimit rtprio{};
        getrlimit(RLIMIT_RTPRIO, &rtprio);
        m_grant.reason =
            QStringLiteral("SCHED_FIFO %1: %2 (needs CAP_SYS_NICE or RLIMIT_RTPRIO >= %1; it is %3)")
                .arg(request.priority)
                .arg(errnoWords(error))
                .arg(rtprio.rlim_cur == RLIM_INFINITY ? QStringLiteral("unlimited")
                                                      : QString::number(rtprio.rlim_cur));
        if (error == EPERM && request.broker) {
            QString why;
            if (request.broker->makeThreadRealtime(std::int64_t(gettid()), request.priority, &why)) {
                m_grant.via = request.broker->name();
                m_grant.reason.clear();
            } else {
                m_grant.reason += QStringLiteral("; %1: %2").arg(request.broker->name(), why);
            }
        } else if (error == EPERM) {
            m_grant.reason += QStringLiteral("; no rtkit broker in this build");
        }
    }
    readBack(m_grant);
    if (m_grant.granted && request.lockMemory)
        lockMemory();
}

// What is locked: every page the process has touched by now, and every page of those mappings
// touched later (MCL_CURRENT | MCL_ONFAULT), after touching the link thread's stack. That covers
// the control path: the session's rings, the control loop and codec, the bus device and the
// code run so far, all allocated and first touched before the link opens. Nothing is faulted in
// that was never used (no 8 MiB of every thread stack, no reserved heap).
// Not MCL_FUTURE: this is also a GUI and an analysis tool. Every later mapping would be locked
// too: EMG imports map files of hundreds of MB and drop pages behind the parser (madvise fails
// on locked pages), the live history grows for 15 minutes, and under a finite RLIMIT_MEMLOCK
// (8 MiB by default) every allocation past it would fail.
void RealTimeScheduling::lockMemory()
{
    prefaultStack();
    const QMutexLocker lock(&g_lockMutex);
    int rc = mlockall(MCL_CURRENT | MCL_ONFAULT);
    if (rc != 0 && errno == EINVAL) // a kernel before 4.4: without ONFAULT, all of it
        rc = mlockall(MCL_CURRENT);
    if (rc != 0) {
        const int error = errno;
        rlimit memlock{};
        getrlimit(RLIMIT_MEMLOCK, &memlock);
        const QString reason =
            QStringLiteral("memory not locked: %1 (RLIMIT_MEMLOCK %2)")
                .arg(errnoWords(error), memlock.rlim_cur == RLIM_INFINITY
                                            ? QStringLiteral("unlimited")
                                            : QStringLiteral("%1 KiB").arg(memlock.rlim_cur / 1024));
        m_grant.reason = m_grant.reason.isEmpty() ? reason : m_grant.reason + QStringLiteral("; ") + reason;
        return;
    }
    ++g_lockHolders;
    m_holdsMemoryLock = true;
    m_grant.memoryLocked = true;
}

RealTimeScheduling::~RealTimeScheduling()
{
    if (!m_holdsMemoryLock)
        return;
    const QMutexLocker lock(&g_lockMutex);
    if (--g_lockHolders == 0)
        munlockall();
}

QString RealTimeScheduling::describe(const RealTimeGrant &g)
{
    if (!g.requested)
        return QStringLiteral("real-time scheduling %1").arg(g.reason);
    QString text =
        g.granted ? QStringLiteral("%1 priority %2 (%3), memory %4")
                        .arg(g.policy)
                        .arg(g.priority)
                        .arg(g.via, g.memoryLocked ? QStringLiteral("locked") : QStringLiteral("not locked"))
                  : QStringLiteral("refused, %1").arg(g.policy);
    if (!g.reason.isEmpty())
        text += QStringLiteral(": ") + g.reason;
    return text;
}

} // namespace sare::runtime
