// Inputs that are not regular files, through RecordingReader as the commands
// use it: stdin ("-") and pipes (what `<(cat f.csv)` gives) are read once, so
// format sniffing no longer eats the data; a FIFO without a writer is refused
// after a wait instead of blocking forever; /dev/zero is refused from its
// first bytes; a stream over the byte limit, EDF from a pipe, and running out
// of memory get messages that name the input.

#include "core/storage/ImportError.h"
#include "core/storage/RecordingReader.h"

#include <QElapsedTimer>
#include <QFile>
#include <QTemporaryDir>
#include <QTest>
#include <fcntl.h>
#include <sys/stat.h>
#include <thread>
#include <unistd.h>

using sare::storage::ImportError;
using sare::storage::ImportFormat;
using sare::storage::ImportOptions;
using sare::storage::Recording;
using sare::storage::RecordingReader;

namespace {

const QByteArray kCsv = "time_s,EMG 1,EMG 2\n0,1,2\n0.001,3,4\n0.002,5,6\n";

ImportError failure(const QString &path, const ImportOptions &options = {})
{
    try {
        RecordingReader(options).read(path);
    } catch (const ImportError &e) {
        return e;
    }
    qFatal("no ImportError for %s", qPrintable(path));
}

// A pipe holding `bytes` with its write end closed: what a finished
// `cat f.csv` leaves behind a process substitution.
struct FilledPipe {
    int readEnd = -1;
    explicit FilledPipe(const QByteArray &bytes)
    {
        int fds[2];
        if (::pipe(fds) != 0 || ::write(fds[1], bytes.constData(), std::size_t(bytes.size())) != bytes.size())
            qFatal("cannot fill a pipe");
        ::close(fds[1]);
        readEnd = fds[0];
    }
    ~FilledPipe() { ::close(readEnd); }
    QString path() const { return QStringLiteral("/dev/fd/%1").arg(readEnd); }
};

// Puts a pipe holding `bytes` on fd 0 for the lifetime of this object.
struct StdinFrom {
    int saved = ::dup(STDIN_FILENO);
    FilledPipe pipe;
    explicit StdinFrom(const QByteArray &bytes) : pipe(bytes) { ::dup2(pipe.readEnd, STDIN_FILENO); }
    ~StdinFrom()
    {
        ::dup2(saved, STDIN_FILENO);
        ::close(saved);
    }
};

} // namespace

class TestImportStreams : public QObject {
    Q_OBJECT

    QTemporaryDir m_dir;

private Q_SLOTS:
    void initTestCase() { QVERIFY(m_dir.isValid()); }

    void testPipeIsSniffedAndParsedFromOneRead()
    {
        const FilledPipe pipe(kCsv);
        const Recording r = RecordingReader().read(pipe.path());
        QCOMPARE(r.channels.size(), std::size_t(2));
        QCOMPARE(r.channels[1].samples, std::vector<double>({2.0, 4.0, 6.0}));
        QCOMPARE(r.channels[0].sampleRateHz, 1000.0);
    }

    void testStdinDashIsReadAndNamedInMessages()
    {
        {
            const StdinFrom in(kCsv);
            const Recording r = RecordingReader().read(QStringLiteral("-"));
            QCOMPARE(r.channels.size(), std::size_t(2));
            QCOMPARE(r.channels[0].samples.size(), std::size_t(3));
        }
        const StdinFrom in("time_s,EMG\n0,1\n0.001,oops\n");
        const ImportError e = failure(QStringLiteral("-"));
        QCOMPARE(e.text(), QString("<stdin>:3: field 'EMG': 'oops' is not a number"));
    }

    void testLabChartFromAPipeIsDetected()
    {
        const FilledPipe pipe(
            "Interval=\t0.01 s\r\nExcelDateTime=\t4.5855649139942347e+04\t07/17/25 15:34:45\r\n"
            "TimeFormat=\tStartOfBlock\r\nDateFormat=\t\r\nChannelTitle=\tEMG\r\n"
            "Range=\t2.000 mV\r\nUnitName=\t*\r\nTopValue=\t*\r\nBottomValue=\t*\r\n"
            "0\t1\r\n0.01\t2\r\n");
        const Recording r = RecordingReader().read(pipe.path());
        QCOMPARE(r.format, QString("labchart"));
        QCOMPARE(r.channels[0].samples, std::vector<double>({1.0, 2.0}));
    }

    void testEmptyPipeSaysEmpty()
    {
        const FilledPipe pipe("");
        ImportOptions options;
        options.fifoWriterWaitMs = 100;
        // No writer is left and nothing was written: either message is true.
        const QString text = failure(pipe.path(), options).text();
        QVERIFY2(text.contains("file is empty") || text.contains("no process opened this FIFO"),
                 qPrintable(text));
    }

    void testFifoWithoutAWriterIsRefusedAfterTheWait()
    {
        const QString fifo = m_dir.filePath("nobody.fifo");
        QCOMPARE(::mkfifo(QFile::encodeName(fifo).constData(), 0600), 0);
        ImportOptions options;
        options.fifoWriterWaitMs = 200;
        QElapsedTimer timer;
        timer.start();
        const ImportError e = failure(fifo, options);
        QVERIFY2(e.text().startsWith(fifo + ": no process opened this FIFO for writing within 0.2 s"),
                 qPrintable(e.text()));
        QVERIFY(timer.elapsed() < 5000);
    }

    void testFifoWithAWriterIsRead()
    {
        const QString fifo = m_dir.filePath("writer.fifo");
        QCOMPARE(::mkfifo(QFile::encodeName(fifo).constData(), 0600), 0);
        std::thread writer([&] {
            const int fd = ::open(QFile::encodeName(fifo).constData(), O_WRONLY); // waits for the reader
            if (fd >= 0) {
                [[maybe_unused]] const auto n = ::write(fd, kCsv.constData(), std::size_t(kCsv.size()));
                ::close(fd);
            }
        });
        const Recording r = RecordingReader().read(fifo);
        writer.join();
        QCOMPARE(r.channels[1].samples, std::vector<double>({2.0, 4.0, 6.0}));
    }

    void testDevZeroIsRefusedFromItsFirstBytes()
    {
        for (const ImportFormat format : {ImportFormat::Auto, ImportFormat::Csv, ImportFormat::LabChart}) {
            ImportOptions options;
            options.format = format;
            const ImportError e = failure(QStringLiteral("/dev/zero"), options);
            QVERIFY2(e.text().startsWith("/dev/zero: binary content (NUL bytes) that is not EDF"),
                     qPrintable(e.text()));
        }
    }

    void testStreamOverTheByteLimitIsRefused()
    {
        QByteArray big = "time_s,EMG\n";
        for (int i = 0; i < 2000; ++i)
            big += QByteArray::number(i * 0.001) + ",1\n";
        const FilledPipe pipe(big);
        ImportOptions options;
        options.maxStreamBytes = 10000;
        const ImportError e = failure(pipe.path(), options);
        QVERIFY2(e.text().contains("more than 10000 bytes from a pipe or device"), qPrintable(e.text()));
    }

    void testEdfFromAPipeIsRefusedWithAReason()
    {
        QByteArray edfHead = QByteArray("0       ").leftJustified(184, ' ') + "512     ";
        edfHead = edfHead.leftJustified(252, ' ') + "1   ";
        edfHead += QByteArray(256, ' ');
        const FilledPipe pipe(edfHead);
        const ImportError e = failure(pipe.path());
        QVERIFY2(e.text().contains("EDF cannot be read from a pipe"), qPrintable(e.text()));
    }

    void testOutOfMemoryNamesTheFile()
    {
        try {
            sare::storage::reportingOutOfMemory(QStringLiteral("big.csv"),
                                                []() -> int { throw std::bad_alloc(); });
            QFAIL("bad_alloc passed through");
        } catch (const ImportError &e) {
            QVERIFY2(e.text().startsWith("big.csv: out of memory"), qPrintable(e.text()));
        }
    }

    void testMissingFileAndDirectoryAreNamed()
    {
        const QString missing = m_dir.filePath("missing.csv");
        QCOMPARE(failure(missing).text(), missing + ": no such file");
        QVERIFY(failure(m_dir.path()).text().contains("is a directory"));
    }
};

QTEST_GUILESS_MAIN(TestImportStreams)
#include "tst_importstreams.moc"
