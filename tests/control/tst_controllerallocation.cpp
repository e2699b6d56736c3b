// The controller runs on the CAN thread at 500 Hz: after construction, step(),
// tick(), onActuatorStatus(), onFrameRejected() and estop() must not touch the
// heap. This executable replaces the global operator new to count allocations
// made inside those calls (a count, not a timing: speed lives in `sare bench`).
#include "core/control/AssistController.h"
#include "tests/control/SuitLoop.h"

#include <QtTest>
#include <atomic>
#include <cstdlib>
#include <new>

namespace {
std::atomic<long> g_allocations{0};
}

void *operator new(std::size_t size)
{
    g_allocations.fetch_add(1, std::memory_order_relaxed);
    if (void *p = std::malloc(size ? size : 1))
        return p;
    throw std::bad_alloc();
}
void operator delete(void *p) noexcept
{
    std::free(p);
}
void operator delete(void *p, std::size_t) noexcept
{
    std::free(p);
}

using namespace sare::control;

class TestControllerAllocation : public QObject {
    Q_OBJECT

private slots:
    void testCountingWorks();
    void testWholeLiftAndFaultWithoutAllocation();
};

void TestControllerAllocation::testCountingWorks()
{
    const long before = g_allocations.load();
    auto *probe = new std::vector<double>(100);
    QVERIFY(g_allocations.load() > before);
    delete probe;
}

void TestControllerAllocation::testWholeLiftAndFaultWithoutAllocation()
{
    // Inputs prepared up front so the measured loop itself allocates nothing.
    constexpr int kSamples = 2000; // 4 s at 500 Hz
    std::vector<SksSample> samples(kSamples);
    std::vector<ActuatorCommand> commands(kSamples + 8);
    for (int i = 0; i < kSamples; ++i) {
        const TimeUs t = TimeUs(i) * 2000;
        samples[std::size_t(i)] =
            SksSample{t, test::liftPressureKpa(double(t) / 1e6, 0.5) + 0.01 * (i % 7), 0};
    }
    AssistController controller;
    ActuatorStatus status;
    double positionMm = 0.0;

    const long before = g_allocations.load();
    int armedAt = -1;
    for (int i = 0; i < kSamples; ++i) {
        const TimeUs t = samples[std::size_t(i)].receivedUs;
        if (i % 5 == 0) {
            status.receivedUs = t;
            status.positionMm = positionMm;
            controller.onActuatorStatus(status);
        }
        if (i == 100)
            armedAt = controller.arm(t).accepted ? i : -1;
        const ActuatorCommand c = controller.step(samples[std::size_t(i)], t);
        commands[std::size_t(i)] = controller.tick(t + 1000);
        if (c.mode == ActuatorMode::Position)
            positionMm = c.targetStrokeMm;
        if (i == 1900)
            controller.onFrameRejected(FrameRejectReason::Crc, t);
    }
    const TimeUs end = TimeUs(kSamples) * 2000;
    commands[kSamples] = controller.estop(EStopSource::ActuatorNode, end);
    controller.clearEStop(EStopSource::ActuatorNode, end);
    const OperatorResult ack = controller.acknowledgeFault(end);
    const long allocations = g_allocations.load() - before;

    QCOMPARE(allocations, 0L);
    QCOMPARE(armedAt, 100);
    QVERIFY(ack.accepted);
    QVERIFY(controller.transitions().totalCount() >= 5); // armed, following, assisting, armed, e-stop, ...
}

QTEST_GUILESS_MAIN(TestControllerAllocation)
#include "tst_controllerallocation.moc"
