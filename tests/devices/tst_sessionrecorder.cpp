// runtime::SessionRecorder alone, fed through its host and aux rings as the control loop and the
// simulated suit feed it: what the file holds at the end of a recording.
#include "core/storage/EdfReader.h"
#include "devices/runtime/SessionRecorder.h"

#include <QTemporaryDir>
#include <QtTest>
#include <cmath>

using namespace sare;

class TestSessionRecorder : public QObject {
    Q_OBJECT
private Q_SLOTS:
    void testASampleReceivedJustBeforeTheStopIsInTheFile()
    {
        // A trial stops a run's recording at the tick that counted the run's last lift, and marks
        // the lift on the strain sample that ended it (docs/architecture.md, Recording). That
        // sample may have come less than one grid period (2 ms) before the stop, between two grid
        // points: the file must still hold it, on the grid point after it, or the mark lies where
        // the file's strain (held from the sample before, then padded) never fell.
        QTemporaryDir dir;
        runtime::SpscQueue<runtime::HostRecord> host(1024);
        runtime::SessionRecorder recorder(host, nullptr);
        runtime::RecordingRequest request;
        request.path = dir.filePath(QStringLiteral("stop.edf"));
        request.info.subjectCode = QStringLiteral("W-017");
        request.syncToDisk = false;
        request.silentChannelLagS = 3600;
        QString error;
        QVERIFY2(recorder.start(request, &error), qPrintable(error));
        const auto sks = [&host](control::TimeUs timeUs, double strainPct) {
            runtime::HostRecord r;
            r.kind = runtime::HostRecord::Kind::Sks;
            r.timeUs = timeUs;
            r.v = {300.0, strainPct, 0.0, 0.0, 0.0};
            QVERIFY(host.tryPush(r));
        };
        for (int i = 0; i <= 500; ++i) // 1 s bent, a sample on each grid point
            sks(control::TimeUs(i) * 2000, 10.0);
        sks(1'000'500, 2.0); // upright again half a period later: the lift's end
        recorder.mark(1'000'500, QStringLiteral("lift 1"));
        QVERIFY2(recorder.finish(1'000'700, &error), qPrintable(error));

        const storage::Recording r = storage::EdfReader().read(request.path);
        const storage::Channel *strain = r.findChannel(QStringLiteral("Strain"));
        QVERIFY(strain && strain->sampleRateHz == 500.0);
        QVERIFY(strain->samples.size() > 501);
        QVERIFY2(std::abs(strain->samples[500] - 10.0) < 0.05,
                 qPrintable(QString::number(strain->samples[500])));
        // The grid point at 1.002 s, after the stop, holds the last sample.
        QVERIFY2(std::abs(strain->samples[501] - 2.0) < 0.05,
                 qPrintable(QString::number(strain->samples[501])));
    }

    void testASimulatedLiftTheStopCutsIsStillAnnotated()
    {
        // A trial stops a run's recording as the strain of its last lift falls under the lower
        // threshold, before the simulated movement ends: the simulator's truth of that lift is
        // kept, marked as cut, beside the lifts that ended inside the file.
        QTemporaryDir dir;
        runtime::SpscQueue<runtime::HostRecord> host(1024);
        runtime::SpscQueue<runtime::AuxRecord> aux(1024);
        runtime::SessionRecorder recorder(host, &aux);
        runtime::RecordingRequest request;
        request.path = dir.filePath(QStringLiteral("cut.edf"));
        request.syncToDisk = false;
        request.silentChannelLagS = 3600;
        QString error;
        QVERIFY2(recorder.start(request, &error), qPrintable(error));
        const auto lift = [&aux](runtime::AuxRecord::Kind kind, int index, control::TimeUs timeUs) {
            runtime::AuxRecord r;
            r.kind = kind;
            r.index = index;
            r.timeUs = timeUs;
            QVERIFY(aux.tryPush(r));
        };
        lift(runtime::AuxRecord::Kind::LiftStart, 6, 100'000); // lift 7, inside the file
        lift(runtime::AuxRecord::Kind::LiftEnd, 6, 2'600'000);
        lift(runtime::AuxRecord::Kind::LiftStart, 7, 3'000'000); // lift 8, cut by the stop
        QVERIFY2(recorder.finish(5'000'000, &error), qPrintable(error));

        const storage::Recording r = storage::EdfReader().read(request.path);
        QStringList texts;
        for (const storage::Event &e : r.events)
            texts
                << QStringLiteral("%1@%2+%3").arg(e.text).arg(e.timeS, 0, 'f', 1).arg(e.durationS, 0, 'f', 1);
        QVERIFY2(texts.contains(QStringLiteral("sim lift 7@0.1+2.5")),
                 qPrintable(texts.join(QLatin1Char('|'))));
        QVERIFY2(texts.contains(QStringLiteral("sim lift 8 (recording ended first)@3.0+2.0")),
                 qPrintable(texts.join(QLatin1Char('|'))));
    }
};

QTEST_GUILESS_MAIN(TestSessionRecorder)
#include "tst_sessionrecorder.moc"
