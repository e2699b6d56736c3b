#pragma once
// A mutex with priority inheritance (PTHREAD_PRIO_INHERIT), for locks that a real-time thread
// shares with normal ones: while the real-time thread waits, the holder runs at its priority,
// so a holder preempted by ordinary load cannot hold the real-time thread up for a whole time
// slice (priority inversion). QMutex and std::mutex do not inherit. BasicLockable: use it with
// std::lock_guard.

#include <pthread.h>

namespace sare::devices {

class PiMutex {
public:
    PiMutex()
    {
        pthread_mutexattr_t attr;
        pthread_mutexattr_init(&attr);
        pthread_mutexattr_setprotocol(&attr, PTHREAD_PRIO_INHERIT);
        pthread_mutex_init(&m_mutex, &attr);
        pthread_mutexattr_destroy(&attr);
    }
    ~PiMutex() { pthread_mutex_destroy(&m_mutex); }
    PiMutex(const PiMutex &) = delete;
    PiMutex &operator=(const PiMutex &) = delete;

    void lock() { pthread_mutex_lock(&m_mutex); }
    void unlock() { pthread_mutex_unlock(&m_mutex); }

private:
    pthread_mutex_t m_mutex;
};

} // namespace sare::devices
