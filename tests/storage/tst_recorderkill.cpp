// A recording process killed with SIGKILL: after recovery the file reopens
// with every data record the child had completed and every annotation it had
// made before the kill (DESIGN §9: a crash loses at most the last second).

#include "core/storage/EdfRecovery.h"
#include "tests/storage/EdfReadBack.h"
#include "tests/storage/RecorderChildSignal.h"

#include <QDeadlineTimer>
#include <QProcess>
#include <QRegularExpression>
#include <QTemporaryDir>
#include <QTest>

using namespace sare::storage;
using sare::storage::test::readEdf;

class TestRecorderKill : public QObject {
    Q_OBJECT

private slots:
    void testKilledRecordingReopensWithCompletedSecondsAndAnnotations();
};

void TestRecorderKill::testKilledRecordingReopensWithCompletedSecondsAndAnnotations()
{
    QTemporaryDir dir;
    const QString file = dir.filePath(QStringLiteral("killed.edf"));
    QProcess child;
    child.setProcessChannelMode(QProcess::SeparateChannels);
    child.start(QStringLiteral(RECORDER_CHILD_PATH), {file});
    QVERIFY2(child.waitForStarted(10000), qPrintable(child.errorString()));

    const QRegularExpression progress(QStringLiteral("^completed (\\d+) annotated (\\d+)$"));
    int completedS = 0;
    int annotated = 0;
    QByteArray pending;
    const QDeadlineTimer guard(60000); // a failure guard, not a timing assertion
    while (completedS < 3 && !guard.hasExpired()) {
        QVERIFY2(child.state() == QProcess::Running, child.readAllStandardError().constData());
        child.waitForReadyRead(1000);
        pending += child.readAllStandardOutput();
        qsizetype newline;
        while ((newline = pending.indexOf('\n')) >= 0) {
            const auto match = progress.match(QString::fromLatin1(pending.left(newline)));
            pending.remove(0, newline + 1);
            QVERIFY(match.hasMatch());
            completedS = match.captured(1).toInt();
            annotated = match.captured(2).toInt();
        }
    }
    QVERIFY(completedS >= 3);
    child.kill(); // SIGKILL
    QVERIFY(child.waitForFinished(10000));
    QCOMPARE(child.exitStatus(), QProcess::CrashExit);

    QVERIFY(EdfRecovery::needsRepair(file));
    const EdfRepairReport report = EdfRecovery::repair(file);
    qInfo("child reported %d s completed, %d annotations; recovery kept %lld records, dropped %lld bytes "
          "(%lld samples), restored %d annotations",
          completedS, annotated, report.recordsKept, report.bytesDropped, report.samplesDropped,
          report.annotationsRestored);
    // The child may have completed further records between its last line and the kill.
    QVERIFY2(report.recordsKept >= completedS - 1,
             qPrintable(QStringLiteral("kept %1 of %2 completed s").arg(report.recordsKept).arg(completedS)));
    QVERIFY(report.recordsKept >= completedS); // records are flushed before the child reports them
    QVERIFY(report.annotationsRestored >= annotated);

    const auto back = readEdf(file);
    QCOMPARE(back.openResult, 0);
    QCOMPARE(back.header->edfsignals, 9);
    QCOMPARE(back.header->datarecords_in_file, report.recordsKept);
    QCOMPARE(QByteArray(back.header->patientcode), QByteArray("KILL01"));
    const std::vector<double> &pressure = back.samples[0];
    QCOMPARE(pressure.size(), std::size_t(report.recordsKept * 500));
    for (std::size_t i = 0; i < pressure.size(); ++i) {
        if (std::abs(pressure[i] - sare::storage::test::childPressureKpa(qint64(i))) >
            back.stepOf(0) / 2 + 1e-9)
            QFAIL(qPrintable(QStringLiteral("pressure sample %1 differs").arg(i)));
    }
    QCOMPARE(back.samples[8].size(), std::size_t(report.recordsKept * 10000)); // EMG
    for (int k = 0; k < annotated; ++k) {
        const auto *mark = back.findAnnotation(QStringLiteral("mark %1").arg(k).toUtf8().constData());
        QVERIFY2(mark, qPrintable(QStringLiteral("mark %1 lost").arg(k)));
        QCOMPARE(mark->onset, std::llround(sare::storage::test::childMarkOnsetS(k) * 1e7));
    }
}

QTEST_GUILESS_MAIN(TestRecorderKill)
#include "tst_recorderkill.moc"
