// SafeOutputFile, the output of `sare` commands that cannot destroy input:
// existing files refused without force, the input refused even with force
// (also through symbolic and hard links), nothing under the target name until
// commit, and messages that name the path and the system's reason.

#include "app/cli/SafeOutputFile.h"

#include <QDir>
#include <QFile>
#include <QTemporaryDir>
#include <QTest>

#include <csignal>
#include <sys/resource.h>
#include <unistd.h>

using sare::cli::OutputFileError;
using sare::cli::SafeOutputFile;

namespace {

void writeFile(const QString &path, const QByteArray &bytes)
{
    QFile f(path);
    QVERIFY(f.open(QIODevice::WriteOnly));
    QCOMPARE(f.write(bytes), bytes.size());
}

QByteArray readFile(const QString &path)
{
    QFile f(path);
    return f.open(QIODevice::ReadOnly) ? f.readAll() : QByteArray("<unreadable>");
}

// The message of the OutputFileError that `f` throws; empty if none.
template <class F> QString errorOf(F &&f)
{
    try {
        f();
    } catch (const OutputFileError &e) {
        return e.message();
    }
    return {};
}

// Files in `dir` besides the named ones: a temporary file left behind shows here.
QStringList others(const QTemporaryDir &dir, const QStringList &expected)
{
    QStringList all = QDir(dir.path()).entryList(QDir::Files | QDir::Hidden | QDir::System);
    for (const QString &e : expected)
        all.removeAll(e);
    return all;
}

} // namespace

class TestSafeOutputFile : public QObject {
    Q_OBJECT
private Q_SLOTS:
    void testWritesANewFileOnlyOnCommit()
    {
        QTemporaryDir dir;
        const QString out = dir.filePath(QStringLiteral("out.csv"));
        {
            SafeOutputFile f(out, {}, false);
            f.write("a,b\n");
            QVERIFY(!QFile::exists(out)); // nothing under the name until complete
            f.write("1,2\n");
            f.commit();
        }
        QCOMPARE(readFile(out), QByteArray("a,b\n1,2\n"));
        QCOMPARE(others(dir, {QStringLiteral("out.csv")}), QStringList{});
        QVERIFY(QFile::permissions(out) & QFile::ReadOwner);
    }

    void testUncommittedLeavesNoFile()
    {
        QTemporaryDir dir;
        const QString out = dir.filePath(QStringLiteral("out.csv"));
        {
            SafeOutputFile f(out, {}, false);
            f.write("partial");
        } // e.g. an exception between write and commit
        QVERIFY(!QFile::exists(out));
        QCOMPARE(others(dir, {}), QStringList{});
    }

    void testExistingFileNeedsForce()
    {
        QTemporaryDir dir;
        const QString out = dir.filePath(QStringLiteral("out.csv"));
        writeFile(out, "keep me");
        const QString message = errorOf([&] { SafeOutputFile f(out, {}, false); });
        QVERIFY2(message.contains(out) && message.contains(QStringLiteral("already exists")) &&
                     message.contains(QStringLiteral("--force")),
                 qPrintable(message));
        QCOMPARE(readFile(out), QByteArray("keep me"));
        SafeOutputFile f(out, {}, true);
        f.write("new");
        QCOMPARE(readFile(out), QByteArray("keep me")); // still the old one until commit
        f.commit();
        QCOMPARE(readFile(out), QByteArray("new"));
    }

    void testDanglingSymlinkAndDirectoryAreRefused()
    {
        QTemporaryDir dir;
        const QString link = dir.filePath(QStringLiteral("dangling.csv"));
        QVERIFY(QFile::link(dir.filePath(QStringLiteral("nowhere.csv")), link));
        QString message = errorOf([&] { SafeOutputFile::check(link, {}, false); });
        QVERIFY2(message.contains(QStringLiteral("symbolic link")), qPrintable(message));
        QVERIFY(!QFile::exists(dir.filePath(QStringLiteral("nowhere.csv"))));
        message = errorOf([&] { SafeOutputFile::check(dir.path(), {}, true); });
        QVERIFY2(message.contains(QStringLiteral("is a directory")), qPrintable(message));
        message = errorOf([&] { SafeOutputFile::check(QStringLiteral("/dev/null"), {}, true); });
        QVERIFY2(message.contains(QStringLiteral("not a regular file")), qPrintable(message));
    }

    void testInputIsRefusedEvenWithForceThroughAnyLink()
    {
        QTemporaryDir dir;
        const QString input = dir.filePath(QStringLiteral("in.csv"));
        writeFile(input, "the recording");
        const QString symlink = dir.filePath(QStringLiteral("alias.csv"));
        const QString hardlink = dir.filePath(QStringLiteral("hard.csv"));
        QVERIFY(QFile::link(input, symlink));
        QCOMPARE(::link(QFile::encodeName(input).constData(), QFile::encodeName(hardlink).constData()), 0);
        for (const QString &out : {input, symlink, hardlink, dir.path() + QStringLiteral("/./in.csv")}) {
            for (bool force : {false, true}) {
                const QString message = errorOf([&] { SafeOutputFile f(out, {input}, force); });
                QVERIFY2(message.contains(QStringLiteral("input file")), qPrintable(out + ": " + message));
            }
        }
        // The input named through a link and the output by its real name: the same.
        QVERIFY(!errorOf([&] { SafeOutputFile::check(input, {symlink}, true); }).isEmpty());
        QCOMPARE(readFile(input), QByteArray("the recording"));
    }

    void testFailuresNameThePathAndTheSystemReason()
    {
        QTemporaryDir dir;
        const QString out = dir.filePath(QStringLiteral("missing/out.csv"));
        const QString message = errorOf([&] { SafeOutputFile f(out, {}, false); });
        QVERIFY2(message.contains(out) && message.contains(QStringLiteral("No such file or directory")),
                 qPrintable(message));
    }

    void testFailedWriteLeavesNothingAndSaysWhy()
    {
        // A file-size limit makes write(2) fail with EFBIG part-way, as a full
        // disk would with ENOSPC; SIGXFSZ ignored so the process sees the error.
        QTemporaryDir dir;
        const QString out = dir.filePath(QStringLiteral("big.csv"));
        rlimit old{};
        QCOMPARE(getrlimit(RLIMIT_FSIZE, &old), 0);
        const auto previous = std::signal(SIGXFSZ, SIG_IGN);
        rlimit small = old;
        small.rlim_cur = 4096;
        QCOMPARE(setrlimit(RLIMIT_FSIZE, &small), 0);
        const QString message = errorOf([&] {
            SafeOutputFile f(out, {}, false);
            f.write(QByteArray(3000, 'x'));
            f.write(QByteArray(3000, 'y'));
            f.commit();
        });
        setrlimit(RLIMIT_FSIZE, &old);
        std::signal(SIGXFSZ, previous);
        QVERIFY2(message.contains(out) && message.contains(QStringLiteral("File too large")),
                 qPrintable(message));
        QVERIFY(!message.contains(QStringLiteral("Unknown error")));
        QVERIFY(!QFile::exists(out));
        QCOMPARE(others(dir, {}), QStringList{});
    }

    void testAFileThatAppearsMeanwhileIsKept()
    {
        QTemporaryDir dir;
        const QString out = dir.filePath(QStringLiteral("race.csv"));
        SafeOutputFile f(out, {}, false);
        f.write("mine");
        writeFile(out, "someone else's"); // created after the check
        const QString message = errorOf([&] { f.commit(); });
        QVERIFY2(message.contains(QStringLiteral("appeared")), qPrintable(message));
        QCOMPARE(readFile(out), QByteArray("someone else's"));
        QCOMPARE(others(dir, {QStringLiteral("race.csv")}), QStringList{});
    }
};

QTEST_GUILESS_MAIN(TestSafeOutputFile)
#include "tst_safeoutputfile.moc"
