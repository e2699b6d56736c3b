// Helper process of tst_recorderkill (not a test): records the suit channel set
// with one 10 kHz EMG channel about five times faster than real time, makes an
// annotation every 0.25 s of recording time and prints after each completed data
// record "completed <records> annotated <annotations>", until it is killed.
// usage: recorder_child OUT.edf

#include "core/storage/EdfRecorder.h"
#include "tests/storage/RecorderChildSignal.h"

#include <QString>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <thread>

using namespace sare::storage;

int main(int argc, char **argv)
{
    if (argc != 2) {
        std::fprintf(stderr, "usage: recorder_child OUT.edf\n");
        return 2;
    }
    const std::vector<EdfChannelSpec> channels = suitRecordingChannels(1);
    EdfRecorder recorder;
    EdfRecordingInfo info;
    info.subjectCode = QStringLiteral("KILL01");
    if (!recorder.open(QString::fromLocal8Bit(argv[1]), channels, info)) {
        std::fprintf(stderr, "%s\n", qPrintable(recorder.errorString()));
        return 1;
    }
    constexpr int kChunksPerSecond = 100; // 10 ms of signal per round
    int marks = 0;
    qint64 reported = 0;
    for (long long chunk = 0; chunk < 120LL * kChunksPerSecond; ++chunk) { // stops by itself after 120 s
        const double nowS = double(chunk) / kChunksPerSecond;
        while (sare::storage::test::childMarkOnsetS(marks) <= nowS) {
            if (!recorder.annotate(sare::storage::test::childMarkOnsetS(marks), 0,
                                   QStringLiteral("mark %1").arg(marks)))
                return 1;
            ++marks;
        }
        for (int c = 0; c < int(channels.size()); ++c) {
            const long long n = std::llround(channels[std::size_t(c)].sampleRateHz) / kChunksPerSecond;
            std::vector<double> samples(static_cast<std::size_t>(n));
            for (long long i = 0; i < n; ++i)
                samples[std::size_t(i)] = c == 0 ? sare::storage::test::childPressureKpa(chunk * n + i)
                                                 : std::sin(double(chunk * n + i) / 50.0);
            if (!recorder.append(c, samples.data(), samples.size())) {
                std::fprintf(stderr, "%s\n", qPrintable(recorder.errorString()));
                return 1;
            }
        }
        if (recorder.recordsWritten() != reported) {
            reported = recorder.recordsWritten();
            std::printf("completed %lld annotated %d\n", static_cast<long long>(reported), marks);
            std::fflush(stdout);
        }
        std::this_thread::sleep_for(std::chrono::milliseconds(2));
    }
    return recorder.close() ? 0 : 1;
}
