// Every EDFlib open and close goes through one mutex (core/storage/EdfLibTable.h): EDFlib's table of
// open files has no lock of its own, and the GUI records on its writer thread while it reads
// recordings on its analysis thread. Each case holds the mutex and checks that the call waits.
#include "core/storage/EdfLibTable.h"
#include "core/storage/EdfReader.h"
#include "core/storage/EdfRecorder.h"

#include <QTemporaryDir>
#include <QtTest>

#include <atomic>
#include <chrono>
#include <functional>
#include <thread>

using namespace sare::storage;

namespace {

EdfChannelSpec pressure()
{
    EdfChannelSpec s;
    s.label = QStringLiteral("SKS pressure");
    s.physicalUnit = QStringLiteral("kPa");
    s.sampleRateHz = 10;
    s.physicalMin = 0;
    s.physicalMax = 1000;
    return s;
}

// Runs call on another thread while this one holds the table; true when it waited for it.
bool waitsForTheTable(const std::function<void()> &call)
{
    std::unique_lock held(edflibTable());
    std::atomic<bool> done{false};
    std::thread t([&] {
        call();
        done = true;
    });
    std::this_thread::sleep_for(std::chrono::milliseconds(150));
    const bool waited = !done;
    held.unlock();
    t.join();
    return waited && done;
}

} // namespace

class TestEdfLibTable : public QObject {
    Q_OBJECT
private slots:
    void testRecorderOpenAndCloseWaitForTheTable()
    {
        QTemporaryDir dir;
        const QString path = dir.filePath(QStringLiteral("r.edf"));
        EdfRecorder recorder;
        bool opened = false;
        QVERIFY(waitsForTheTable([&] { opened = recorder.open(path, {pressure()}, {}); }));
        QVERIFY2(opened, qPrintable(recorder.errorString()));
        const std::vector<double> v(10, 300.0);
        QVERIFY(recorder.append(0, v.data(), v.size()));
        bool closed = false;
        QVERIFY(waitsForTheTable([&] { closed = recorder.close(); }));
        QVERIFY(closed);
    }

    void testReaderWaitsForTheTable()
    {
        QTemporaryDir dir;
        const QString path = dir.filePath(QStringLiteral("r.edf"));
        EdfRecorder recorder;
        QVERIFY(recorder.open(path, {pressure()}, {}));
        const std::vector<double> v(10, 300.0);
        QVERIFY(recorder.append(0, v.data(), v.size()));
        QVERIFY(recorder.close());
        std::size_t samples = 0;
        QVERIFY(waitsForTheTable([&] { samples = EdfReader().read(path).channels.at(0).samples.size(); }));
        QCOMPARE(samples, std::size_t(10));
    }
};

QTEST_GUILESS_MAIN(TestEdfLibTable)
#include "tst_edflibtable.moc"
