// `sare emg summary` over many recordings (issue 21, part 3) through the built binary: repeated
// --input, a directory, a list on stdin; rows that do not depend on --jobs; a bad file reported
// and skipped; progress on stderr; one --input printing what it always did; bad --jobs values.

#include "tests/SeededNoise.h"
#include "tests/app/SareCli.h"
#include "tests/storage/EdfBytes.h"

#include <QDir>
#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QProcess>
#include <QRegularExpression>
#include <QTemporaryDir>
#include <QTest>

#include <cstdint>

namespace {

using Run = sare::test::CliRun;
using sare::test::runSare;

constexpr double kFs = 2000.0;

// Two EMG channels of noise bursts (mV), one seed per file so every file's numbers differ.
QByteArray csvText(std::uint64_t seed, double seconds)
{
    sare::test::SeededNoise generator(seed);
    auto noise = [&generator] { return generator.next(); };
    QByteArray text = "time_s,EMG A (mV),EMG B (mV)\n";
    for (int i = 0; i < int(seconds * kFs); ++i) {
        const double t = double(i) / kFs;
        const double a = std::fmod(t, 2.0) < 0.8 ? 1.0 : 0.02, b = std::fmod(t + 0.5, 2.5) < 0.6 ? 1.0 : 0.02;
        text += QByteArray::number(t, 'g', 17) + ',' + QByteArray::number(a * noise(), 'g', 17) + ',' +
                QByteArray::number(b * noise(), 'g', 17) + '\n';
    }
    return text;
}

void writeFile(const QString &path, const QByteArray &content)
{
    QFile f(path);
    QVERIFY2(f.open(QIODevice::WriteOnly), qPrintable(path));
    QCOMPARE(f.write(content), content.size());
}

Run runSareWithStdin(const QStringList &args, const QByteArray &input)
{
    return runSare(args, 120000, &input);
}

QList<QByteArray> lines(const QByteArray &text)
{
    QList<QByteArray> out = text.split('\n');
    if (!out.isEmpty() && out.last().isEmpty())
        out.removeLast();
    return out;
}

// The single-file --json's channels, for comparing with a batch's rows.
QJsonArray singleFileChannels(const QString &file)
{
    const Run r = runSare({"emg", "summary", "--input", file, "--json"});
    if (r.exitCode != 0)
        qWarning("%s", r.err.constData());
    return QJsonDocument::fromJson(r.out).object().value("channels").toArray();
}

} // namespace

class TestEmgBatchSummaryCli : public QObject {
    Q_OBJECT

private:
    QTemporaryDir m_dir;
    QStringList m_files; // three good recordings

private Q_SLOTS:
    void initTestCase()
    {
        QVERIFY(m_dir.isValid());
        for (int k = 0; k < 3; ++k) {
            m_files << m_dir.filePath(QStringLiteral("trial%1.csv").arg(k + 1));
            writeFile(m_files.last(), csvText(std::uint64_t(11 + 7 * k), 8.0 + k));
        }
    }

    void testManyInputsGiveOneCsvRowPerFileAndChannel()
    {
        const Run r =
            runSare({"emg", "summary", "--input", m_files[0], "--input", m_files[1], "--input", m_files[2]});
        QVERIFY2(r.exitCode == 0, r.err.constData());
        const QList<QByteArray> rows = lines(r.out);
        QCOMPARE(rows.size(), 1 + 3 * 2);
        const QList<QByteArray> header = rows[0].split(',');
        QCOMPARE(header.mid(0, 7),
                 (QList<QByteArray>{"file", "channel", "fs_hz", "samples", "peak", "iemg", "lifts"}));
        for (int k = 0; k < 3; ++k) {
            const QJsonArray single = singleFileChannels(m_files[k]);
            QCOMPARE(single.size(), 2);
            for (int c = 0; c < 2; ++c) {
                const QList<QByteArray> f = rows[1 + 2 * k + c].split(',');
                QCOMPARE(f.size(), header.size());
                const QJsonObject ch = single[c].toObject();
                QCOMPARE(QString::fromUtf8(f[0]), m_files[k]);
                QCOMPARE(QString::fromUtf8(f[1]), ch.value("name").toString());
                QCOMPARE(f[2].toDouble(), kFs);
                QCOMPARE(f[3].toLongLong(), ch.value("samples").toInteger());
                // Every digit: the row's text reads back as the very double of the single-file run.
                QCOMPARE(f[4].toDouble(), ch.value("peak").toDouble());
                QCOMPARE(f[5].toDouble(), ch.value("iemg").toDouble());
                QCOMPARE(f[6].toLongLong(), ch.value("lift_count").toInteger());
                QVERIFY(f[6].toInt() > 0);
            }
        }
    }

    void testJsonLinesCarryTheSingleFileChannelObjectAndTheFile()
    {
        const Run r = runSare({"emg", "summary", "--input", m_files[0], "--input", m_files[1], "--json"});
        QVERIFY2(r.exitCode == 0, r.err.constData());
        const QList<QByteArray> rows = lines(r.out);
        QCOMPARE(rows.size(), 4);
        for (int k = 0; k < 2; ++k) {
            const QJsonArray single = singleFileChannels(m_files[k]);
            for (int c = 0; c < 2; ++c) {
                QJsonParseError error;
                QJsonObject line = QJsonDocument::fromJson(rows[2 * k + c], &error).object();
                QVERIFY2(error.error == QJsonParseError::NoError, rows[2 * k + c].constData());
                QCOMPARE(line.take("file").toString(), m_files[k]);
                QCOMPARE(line, single[c].toObject());
            }
        }
    }

    void testDirectoryGivesItsRecordingsByName()
    {
        QTemporaryDir dir;
        QVERIFY(dir.isValid());
        writeFile(dir.filePath("b.CSV"), csvText(5, 6.0));
        writeFile(dir.filePath("a.txt"), csvText(6, 6.0)); // by content: CSV text in a .txt
        writeFile(dir.filePath("notes.md"), "not a recording\n");
        QVERIFY(QDir(dir.path()).mkdir("sub.csv")); // a directory is no recording
        const Run r = runSare({"emg", "summary", "--input", dir.path()});
        QVERIFY2(r.exitCode == 0, r.err.constData());
        const QList<QByteArray> rows = lines(r.out);
        QCOMPARE(rows.size(), 1 + 2 * 2);
        QVERIFY2(rows[1].startsWith((dir.filePath("a.txt") + ",EMG A,").toUtf8()), rows[1].constData());
        QVERIFY2(rows[3].startsWith((dir.filePath("b.CSV") + ",EMG A,").toUtf8()), rows[3].constData());
        QVERIFY(!r.out.contains("notes.md"));
    }

    void testEmptyDirectoryIsAFailure()
    {
        QTemporaryDir dir;
        QVERIFY(dir.isValid());
        const Run r = runSare({"emg", "summary", "--input", dir.path(), "--input", m_files[0]});
        QCOMPARE(r.exitCode, 1);
        QVERIFY2(r.err.contains((dir.path() + ": a directory without recordings").toUtf8()),
                 r.err.constData());
        QCOMPARE(lines(r.out).size(), 1 + 2); // the good file's rows still printed
    }

    void testStdinListsThePaths()
    {
        const QByteArray list = (m_files[2] + "\n\n" + m_files[0] + "\r\n").toUtf8();
        const Run r = runSareWithStdin({"emg", "summary", "--input", "-"}, list);
        QVERIFY2(r.exitCode == 0, r.err.constData());
        const QList<QByteArray> rows = lines(r.out);
        QCOMPARE(rows.size(), 1 + 2 * 2);
        QVERIFY(rows[1].startsWith((m_files[2] + ',').toUtf8()));
        QVERIFY(rows[3].startsWith((m_files[0] + ',').toUtf8()));

        const Run empty = runSareWithStdin({"emg", "summary", "--input", "-"}, "\n \n");
        QCOMPARE(empty.exitCode, 1);
        QVERIFY2(empty.err.contains("read no paths"), empty.err.constData());
        const Run twice = runSareWithStdin({"emg", "summary", "--input", "-", "--input", "-"}, list);
        QCOMPARE(twice.exitCode, 2);
        // What --input - used to read, a recording itself, is refused in one sentence saying what
        // to give instead, not read as a list of a thousand missing files.
        QFile recording(m_files[0]);
        QVERIFY(recording.open(QIODevice::ReadOnly));
        const Run piped = runSareWithStdin({"emg", "summary", "--input", "-"}, recording.readAll());
        QCOMPARE(piped.exitCode, 1);
        QVERIFY2(piped.err.startsWith("sare: <stdin>: holds a recording, not a list of paths"),
                 piped.err.constData());
        QVERIFY2(piped.err.contains("--input /dev/stdin"), piped.err.constData());
        QCOMPARE(piped.err.count('\n'), 2); // that sentence and the count line
        QCOMPARE(piped.out, QByteArray());
    }

    void testRowsDoNotDependOnJobs()
    {
        QStringList args{"emg", "summary"};
        for (int repeat = 0; repeat < 2; ++repeat)
            for (const QString &f : m_files)
                args << "--input" << f;
        const Run one = runSare(args + QStringList{"--jobs", "1"});
        QVERIFY2(one.exitCode == 0, one.err.constData());
        QCOMPARE(lines(one.out).size(), 1 + 6 * 2);
        for (const char *jobs : {"2", "3", "8"}) {
            const Run more = runSare(args + QStringList{"--jobs", jobs});
            QVERIFY2(more.exitCode == 0, more.err.constData());
            QCOMPARE(more.out, one.out); // bit for bit, and in input order
            const Run json1 = runSare(args + QStringList{"--jobs", "1", "--json"});
            const Run jsonN = runSare(args + QStringList{"--jobs", jobs, "--json"});
            QCOMPARE(jsonN.out, json1.out);
        }
        // One file: --jobs 2 prints what --jobs 1 does.
        const Run single1 = runSare({"emg", "summary", "--input", m_files[0], "--json", "--jobs", "1"});
        const Run single2 = runSare({"emg", "summary", "--input", m_files[0], "--json", "--jobs", "2"});
        QCOMPARE(single2.exitCode, 0);
        QCOMPARE(single2.out, single1.out);
    }

    // EDFs read on two threads at once, one of them twice: EDFlib refuses a file it has open, so
    // without one EDFlib session at a time the second reader of trial.edf failed.
    void testEdfRecordingsOnSeveralThreads()
    {
        QTemporaryDir dir;
        QVERIFY(dir.isValid());
        QStringList args{"emg", "summary"};
        for (int k = 0; k < 3; ++k) {
            std::vector<qint16> a, b;
            sare::test::SeededNoise noise(std::uint64_t(100 + k));
            for (int i = 0; i < 6 * 2000; ++i) {
                const std::uint64_t state = noise.nextBits();
                const double burst = (i / 2000) % 2 == 0 ? 1.0 : 0.02;
                a.push_back(qint16(burst * double(qint16(state >> 48))));
                b.push_back(qint16(burst * double(qint16(state >> 32))));
            }
            const QString path = dir.filePath(QStringLiteral("trial%1.edf").arg(k));
            QVERIFY(sare::test::writeBytes(
                path, sare::test::edfBytes({{"EMG 1", "mV", "-2", "2", -32768, 32767, 2000, a},
                                            {"EMG 2", "mV", "-2", "2", -32768, 32767, 2000, b}},
                                           6)));
            args << "--input" << path << "--input" << path;
        }
        const Run one = runSare(args + QStringList{"--jobs", "1"});
        QVERIFY2(one.exitCode == 0, one.err.constData());
        QCOMPARE(lines(one.out).size(), 1 + 6 * 2);
        QVERIFY(one.out.contains(",edf,"));
        for (int round = 0; round < 3; ++round) {
            const Run two = runSare(args + QStringList{"--jobs", "2"});
            QVERIFY2(two.exitCode == 0, two.err.constData());
            QCOMPARE(two.out, one.out);
        }
    }

    void testBadFileIsReportedAndSkipped()
    {
        const QString tooShort = m_dir.filePath("short.csv");
        writeFile(tooShort, "time_s,EMG A (mV)\n0,1\n0.0005,2\n0.001,1\n");
        const QString missing = m_dir.filePath("missing.csv");
        const QString binary = m_dir.filePath("garbage.csv");
        writeFile(binary, QByteArray("\x01\x02\0\0\x7f", 5));
        const Run r = runSare({"emg", "summary", "--input", m_files[0], "--input", tooShort, "--input",
                               missing, "--input", binary, "--input", m_files[1]});
        QCOMPARE(r.exitCode, 1);
        const QList<QByteArray> rows = lines(r.out);
        QCOMPARE(rows.size(), 1 + 2 * 2);
        QVERIFY(rows[1].startsWith((m_files[0] + ',').toUtf8()));
        QVERIFY(rows[3].startsWith((m_files[1] + ',').toUtf8()));
        const QString err = QString::fromUtf8(r.err);
        QVERIFY2(err.contains(tooShort + ": no channel can be summarised"), qPrintable(err));
        QVERIFY2(err.contains(missing + ": no such file"), qPrintable(err));
        QVERIFY2(err.contains(binary + ": binary content"), qPrintable(err));
        QVERIFY2(err.contains("2 of 5 inputs summarised, 3 failed"), qPrintable(err));
    }

    void testProgressOnStderr()
    {
        const Run r = runSare({"emg", "summary", "--input", m_files[0], "--input", m_files[1], "--input",
                               m_files[2], "--jobs", "2"});
        QVERIFY2(r.exitCode == 0, r.err.constData());
        const QString err = QString::fromUtf8(r.err);
        for (int k = 1; k <= 3; ++k) {
            const QRegularExpression line(
                QStringLiteral("^\\[%1/3\\] .*trial[123]\\.csv: 2 channels, \\d+\\.\\d\\d s$").arg(k),
                QRegularExpression::MultilineOption);
            QVERIFY2(line.match(err).hasMatch(), qPrintable(err));
        }
        for (const QString &f : m_files)
            QCOMPARE(err.count(f + ": 2 channels"), 1);
        QVERIFY2(QRegularExpression("^sare emg summary: 3 of 3 inputs summarised, 0 failed, \\d+\\.\\d\\d s "
                                    "\\(--jobs 2\\)$",
                                    QRegularExpression::MultilineOption)
                     .match(err)
                     .hasMatch(),
                 qPrintable(err));
        QVERIFY(!r.out.contains("[1/3]")); // stdout holds rows only
    }

    void testSingleInputPrintsWhatItAlwaysDid()
    {
        const Run text = runSare({"emg", "summary", "--input", m_files[0]});
        QVERIFY2(text.exitCode == 0, text.err.constData());
        QVERIFY2(text.out.startsWith((m_files[0] + " (csv)\nEMG A [mV]").toUtf8()), text.out.constData());
        QVERIFY(text.out.contains("\nmethods: "));
        // No progress for one file: stderr holds only the lifts too short for MDF/MNF (a burst cut by t = 0).
        for (const QByteArray &line : lines(text.err))
            QVERIFY2(line.startsWith("sare: warning: no MDF/MNF for lift "), line.constData());
        const Run json = runSare({"emg", "summary", "--input", m_files[0], "--json"});
        const QJsonObject o = QJsonDocument::fromJson(json.out).object();
        QCOMPARE(o.value("file").toString(), m_files[0]);
        QVERIFY(o.contains("settings"));
        QCOMPARE(o.value("channels").toArray().size(), 2);
        // A failure of one file is still the one line it was, exit 1.
        const Run missing = runSare({"emg", "summary", "--input", m_dir.filePath("nothing.csv")});
        QCOMPARE(missing.exitCode, 1);
        QCOMPARE(missing.err, ("sare: " + m_dir.filePath("nothing.csv") + ": no such file\n").toUtf8());
    }

    void testBadJobsIsAUsageError_data()
    {
        QTest::addColumn<QString>("jobs");
        QTest::newRow("zero") << "0";
        QTest::newRow("negative") << "-1";
        QTest::newRow("words") << "two";
        QTest::newRow("fraction") << "1.5";
        QTest::newRow("too many") << "100000";
    }

    void testBadJobsIsAUsageError()
    {
        QFETCH(QString, jobs);
        const Run r =
            runSare({"emg", "summary", "--input", m_files[0], "--input", m_files[1], "--jobs", jobs});
        QCOMPARE(r.exitCode, 2);
        QVERIFY2(r.err.startsWith("sare: --jobs"), r.err.constData());
        QVERIFY(r.out.isEmpty());
    }
};

QTEST_GUILESS_MAIN(TestEmgBatchSummaryCli)
#include "tst_emgbatchsummarycli.moc"
