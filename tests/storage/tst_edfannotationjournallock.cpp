// The annotation journal's lock (issue 23, finding 1): a recorder that created its journal
// takes the exclusive lock even while another run, which lost the race to create it, briefly
// holds a shared lock to ask whether a recorder is live. Before, the winner failed on
// EWOULDBLOCK ("Resource temporarily unavailable") and both runs ended with no recording.

#include "core/storage/EdfAnnotationJournal.h"

#include <QElapsedTimer>
#include <QTemporaryDir>
#include <QtTest>
#include <cerrno>
#include <fcntl.h>
#include <sys/file.h>
#include <thread>
#include <unistd.h>

using sare::storage::EdfAnnotationJournal;

class TestEdfAnnotationJournalLock : public QObject {
    Q_OBJECT
private Q_SLOTS:
    void aProbersSharedLockIsWaitedOut()
    {
        QTemporaryDir dir;
        const QByteArray path = QFile::encodeName(dir.filePath(QStringLiteral("race.edf.events")));
        const int mine = ::open(path.constData(), O_WRONLY | O_CREAT | O_EXCL, 0644);
        QVERIFY(mine >= 0);
        const int prober = ::open(path.constData(), O_RDONLY);
        QVERIFY(prober >= 0);
        QCOMPARE(::flock(prober, LOCK_SH | LOCK_NB), 0); // the loser asking isHeldByRecorder()
        std::thread release([prober] {
            ::usleep(30000);
            ::close(prober); // its answer: not held; it goes away
        });
        QElapsedTimer timer;
        timer.start();
        const bool locked = EdfAnnotationJournal::lockExclusively(mine, EdfAnnotationJournal::kLockWaitMs);
        release.join();
        QVERIFY(locked);
        QVERIFY(timer.elapsed() >= 25);
        QVERIFY(EdfAnnotationJournal::isHeldByRecorder(dir.filePath(QStringLiteral("race.edf.events"))));
        ::close(mine);
    }

    void aLockHeldLongerIsNotWaitedForEver()
    {
        QTemporaryDir dir;
        const QByteArray path = QFile::encodeName(dir.filePath(QStringLiteral("held.events")));
        const int mine = ::open(path.constData(), O_WRONLY | O_CREAT | O_EXCL, 0644);
        const int other = ::open(path.constData(), O_RDONLY);
        QVERIFY(mine >= 0 && other >= 0);
        QCOMPARE(::flock(other, LOCK_SH | LOCK_NB), 0);
        QElapsedTimer timer;
        timer.start();
        QVERIFY(!EdfAnnotationJournal::lockExclusively(mine, 50));
        QCOMPARE(errno, EWOULDBLOCK);
        QVERIFY(timer.elapsed() >= 45 && timer.elapsed() < 5000);
        ::close(other);
        ::close(mine);
    }
};

QTEST_GUILESS_MAIN(TestEdfAnnotationJournalLock)
#include "tst_edfannotationjournallock.moc"
