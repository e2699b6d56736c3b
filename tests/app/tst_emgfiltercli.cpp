// `sare emg filter` and `sare bench emg` end to end: a CSV recording written
// to a temporary directory, the binary run through QProcess, its output CSV
// checked against the EMG pipeline in core/emg run on the same samples.

#include "core/emg/EmgMeasures.h"
#include "core/emg/EmgPipeline.h"
#include "tests/app/SareCli.h"

#include <QDir>
#include <QJsonDocument>
#include <QJsonObject>
#include <QProcess>
#include <QTemporaryDir>
#include <QtTest>
#include <cmath>
#include <cstdlib>
#include <numbers>

using namespace sare::emg;

namespace {

using Run = sare::test::CliRun;
using sare::test::runSare;

// 2 s at 2 kHz: a 120 Hz burst riding on a slow offset, two channels.
std::vector<double> testSignal(std::size_t n, double fs, double phase)
{
    std::vector<double> x(n);
    for (std::size_t i = 0; i < n; ++i) {
        const double t = double(i) / fs;
        x[i] = 0.3 + 0.1 * t +
               std::exp(-(t - 1.0) * (t - 1.0) / 0.05) * std::sin(2.0 * std::numbers::pi * 120.0 * t + phase);
    }
    return x;
}

QString writeCsv(const QTemporaryDir &dir, const std::vector<double> &a, const std::vector<double> &b,
                 double fs)
{
    const QString path = dir.filePath(QStringLiteral("emg.csv"));
    QFile f(path);
    if (!f.open(QIODevice::WriteOnly))
        return {};
    f.write("time_s,EMG left (mV),EMG right (mV)\n");
    for (std::size_t i = 0; i < a.size(); ++i)
        f.write(QByteArray::number(double(i) / fs, 'g', 17) + ',' + QByteArray::number(a[i], 'g', 17) + ',' +
                QByteArray::number(b[i], 'g', 17) + '\n');
    return path;
}

std::vector<std::vector<double>> readColumns(const QString &path, QByteArray *header)
{
    QFile f(path);
    if (!f.open(QIODevice::ReadOnly))
        return {};
    *header = f.readLine().trimmed();
    std::vector<std::vector<double>> columns(5);
    while (!f.atEnd()) {
        const QList<QByteArray> fields = f.readLine().trimmed().split(',');
        for (int c = 0; c < 5 && c < fields.size(); ++c)
            columns[std::size_t(c)].push_back(std::strtod(fields[c].constData(), nullptr));
    }
    return columns;
}

QByteArray readAll(const QString &path)
{
    QFile f(path);
    return f.open(QIODevice::ReadOnly) ? f.readAll() : QByteArray();
}

// Hidden files a write left behind (SafeOutputFile's temporaries are ".NAME.XXXXXX").
QStringList temporaryFiles(const QTemporaryDir &dir)
{
    return QDir(dir.path()).entryList({QStringLiteral(".*")}, QDir::Files | QDir::Hidden | QDir::System);
}

} // namespace

class TestEmgFilterCli : public QObject {
    Q_OBJECT

private slots:
    void testWritesAllStagesWithFullPrecision()
    {
        QTemporaryDir dir;
        const double fs = 2000.0;
        const std::vector<double> a = testSignal(4000, fs, 0.0), b = testSignal(4000, fs, 1.0);
        const QString input = writeCsv(dir, a, b, fs);
        const QString output = dir.filePath(QStringLiteral("out.csv"));
        const Run r = runSare({QStringLiteral("emg"), QStringLiteral("filter"), QStringLiteral("--input"),
                               input, QStringLiteral("--channel"), QStringLiteral("EMG right"),
                               QStringLiteral("--output"), output, QStringLiteral("--json")});
        QVERIFY2(r.exitCode == 0, r.err.constData());
        const QJsonObject json = QJsonDocument::fromJson(r.out).object();
        QCOMPARE(json.value(QStringLiteral("channel")).toString(), QStringLiteral("EMG right"));
        QCOMPARE(json.value(QStringLiteral("samples")).toInt(), 4000);

        QByteArray header;
        const auto columns = readColumns(output, &header);
        QCOMPARE(header, QByteArray("time_s,raw,bandpassed,rectified,envelope"));
        QCOMPARE(columns[0].size(), std::size_t(4000));
        // The command runs the fast engine; the plain pipeline is the oracle.
        const EmgChannelResult expected = EmgPipeline(EmgPipelineSettings{}, fs).process(b);
        const double bpTolerance = 1e-12 * rootMeanSquare(expected.bandpassed);
        const double envTolerance = 1e-12 * rootMeanSquare(expected.envelope);
        for (std::size_t i = 0; i < b.size(); ++i) {
            QCOMPARE(columns[1][i], b[i]); // %.17g: the doubles come back exactly
            QVERIFY(std::fabs(columns[2][i] - expected.bandpassed[i]) <= bpTolerance);
            QVERIFY(std::fabs(columns[3][i] - expected.rectified[i]) <= bpTolerance);
            QVERIFY(std::fabs(columns[4][i] - expected.envelope[i]) <= envTolerance);
        }
        QVERIFY(std::fabs(json.value(QStringLiteral("iemg")).toDouble() - expected.iemg) <=
                1e-12 * expected.iemg);
        QCOMPARE(columns[0][1999], 1999.0 / fs);
    }

    void testPipelineOptionsReachTheFilters()
    {
        QTemporaryDir dir;
        const double fs = 2000.0;
        const std::vector<double> a = testSignal(3000, fs, 0.0);
        const QString input = writeCsv(dir, a, a, fs);
        const QString output = dir.filePath(QStringLiteral("out.csv"));
        const Run r = runSare({QStringLiteral("emg"),
                               QStringLiteral("filter"),
                               QStringLiteral("--input"),
                               input,
                               QStringLiteral("--output"),
                               output,
                               QStringLiteral("--bandpass-low"),
                               QStringLiteral("20"),
                               QStringLiteral("--bandpass-high"),
                               QStringLiteral("450"),
                               QStringLiteral("--bandpass-order"),
                               QStringLiteral("2"),
                               QStringLiteral("--envelope-lowpass"),
                               QStringLiteral("6"),
                               QStringLiteral("--envelope-order"),
                               QStringLiteral("3"),
                               QStringLiteral("--notch"),
                               QStringLiteral("60"),
                               QStringLiteral("--notch-q"),
                               QStringLiteral("20")});
        QVERIFY2(r.exitCode == 0, r.err.constData());
        EmgPipelineSettings s;
        s.bandPassLowHz = 20.0;
        s.bandPassHighHz = 450.0;
        s.bandPassOrder = 2;
        s.envelopeLowPassHz = 6.0;
        s.envelopeOrder = 3;
        s.notchEnabled = true;
        s.notchHz = 60.0;
        s.notchQ = 20.0;
        const EmgChannelResult expected = EmgPipeline(s, fs).process(a);
        QByteArray header;
        const auto columns = readColumns(output, &header);
        QCOMPARE(columns[4].size(), expected.envelope.size());
        for (std::size_t i = 0; i < columns[4].size(); ++i)
            QVERIFY(std::fabs(columns[4][i] - expected.envelope[i]) <=
                    1e-12 * rootMeanSquare(expected.envelope));
    }

    void testBadOptionsExitTwoWithUsage()
    {
        QTemporaryDir dir;
        const std::vector<double> a = testSignal(3000, 2000.0, 0.0);
        const QString input = writeCsv(dir, a, a, 2000.0);
        const QString output = dir.filePath(QStringLiteral("out.csv"));
        const QList<QStringList> bad = {
            {QStringLiteral("--input"), input}, // no --output
            {QStringLiteral("--input"), input, QStringLiteral("--output"), output,
             QStringLiteral("--bandpass-order"), QStringLiteral("11")},
            {QStringLiteral("--input"), input, QStringLiteral("--output"), output,
             QStringLiteral("--bandpass-high"), QStringLiteral("1000")}, // = Nyquist of this 2 kHz file
            {QStringLiteral("--input"), input, QStringLiteral("--output"), output, QStringLiteral("--format"),
             QStringLiteral("wav")},
            {QStringLiteral("--input"), input, QStringLiteral("--output"), output,
             QStringLiteral("--wobble")},
        };
        for (const QStringList &args : bad) {
            const Run r = runSare(QStringList{QStringLiteral("emg"), QStringLiteral("filter")} + args);
            QVERIFY2(r.exitCode == 2, qPrintable(args.join(QLatin1Char(' '))));
            QVERIFY(r.err.contains("usage: sare emg filter"));
        }
        QVERIFY(!QFile::exists(output));
        QCOMPARE(runSare({QStringLiteral("emg"), QStringLiteral("frobnicate")}).exitCode, 2);
    }

    void testMissingFileAndTooShortSignalFail()
    {
        QTemporaryDir dir;
        const QString output = dir.filePath(QStringLiteral("out.csv"));
        Run r = runSare({QStringLiteral("emg"), QStringLiteral("filter"), QStringLiteral("--input"),
                         dir.filePath(QStringLiteral("none.csv")), QStringLiteral("--output"), output});
        QCOMPARE(r.exitCode, 1);
        QVERIFY(r.err.contains("none.csv"));
        const std::vector<double> shortSignal = testSignal(20, 2000.0, 0.0);
        const QString input = writeCsv(dir, shortSignal, shortSignal, 2000.0);
        r = runSare({QStringLiteral("emg"), QStringLiteral("filter"), QStringLiteral("--input"), input,
                     QStringLiteral("--output"), output});
        QCOMPARE(r.exitCode, 1);
        QVERIFY2(r.err.contains("at least 28"), r.err.constData());
    }

    void testExistingOutputIsKeptUnlessForced()
    {
        QTemporaryDir dir;
        const std::vector<double> a = testSignal(3000, 2000.0, 0.0);
        const QString input = writeCsv(dir, a, a, 2000.0);
        const QString output = dir.filePath(QStringLiteral("out.csv"));
        QFile f(output);
        QVERIFY(f.open(QIODevice::WriteOnly));
        f.write("precious\n");
        f.close();
        const QStringList args{QStringLiteral("emg"),      QStringLiteral("filter"),
                               QStringLiteral("--input"),  input,
                               QStringLiteral("--output"), output};
        Run r = runSare(args);
        QCOMPARE(r.exitCode, 1);
        QVERIFY2(r.err.contains(output.toUtf8() + ": already exists"), r.err.constData());
        QVERIFY(r.err.contains("--force"));
        QCOMPARE(readAll(output), QByteArray("precious\n"));
        r = runSare(args + QStringList{QStringLiteral("--force")});
        QVERIFY2(r.exitCode == 0, r.err.constData());
        QVERIFY(readAll(output).startsWith("time_s,raw,bandpassed,rectified,envelope\n"));
        QCOMPARE(temporaryFiles(dir), QStringList{});
    }

    void testInputIsNeverOverwrittenEvenWithForce()
    {
        QTemporaryDir dir;
        const std::vector<double> a = testSignal(3000, 2000.0, 0.0);
        const QString input = writeCsv(dir, a, a, 2000.0);
        const QByteArray original = readAll(input);
        const QString alias = dir.filePath(QStringLiteral("alias.csv"));
        QVERIFY(QFile::link(input, alias));
        for (const QString &output : {input, alias}) {
            for (const QString &force : {QString(), QStringLiteral("--force")}) {
                QStringList args{QStringLiteral("emg"),      QStringLiteral("filter"),
                                 QStringLiteral("--input"),  input,
                                 QStringLiteral("--output"), output};
                if (!force.isEmpty())
                    args << force;
                const Run r = runSare(args);
                QCOMPARE(r.exitCode, 1);
                QVERIFY2(r.err.contains("input file"), r.err.constData());
                QCOMPARE(readAll(input), original);
            }
        }
        // And the other way round: the input named through the link.
        const Run r = runSare({QStringLiteral("emg"), QStringLiteral("filter"), QStringLiteral("--input"),
                               alias, QStringLiteral("--output"), input, QStringLiteral("--force")});
        QCOMPARE(r.exitCode, 1);
        QCOMPARE(readAll(input), original);
        QCOMPARE(temporaryFiles(dir), QStringList{});
    }

    void testFailedWriteLeavesNoPartialFileAndSaysWhy()
    {
        // A 64 KiB file-size limit (the output is ~400 KiB) makes the write
        // fail part-way as a full disk would; SIGXFSZ is ignored (inherited
        // through exec) so sare sees EFBIG instead of being killed.
        QTemporaryDir dir;
        const std::vector<double> a = testSignal(4000, 2000.0, 0.0);
        const QString input = writeCsv(dir, a, a, 2000.0);
        const QString output = dir.filePath(QStringLiteral("out.csv"));
        QProcess p;
        p.start(QStringLiteral("/bin/sh"),
                {QStringLiteral("-c"), QStringLiteral("trap '' XFSZ; ulimit -f 64; exec \"$0\" \"$@\""),
                 QStringLiteral(SARE_CLI_PATH), QStringLiteral("emg"), QStringLiteral("filter"),
                 QStringLiteral("--input"), input, QStringLiteral("--output"), output});
        QVERIFY(p.waitForFinished(60000));
        const QByteArray err = p.readAllStandardError();
        QCOMPARE(p.exitCode(), 1);
        QVERIFY2(err.contains(output.toUtf8()) && err.contains("File too large"), err.constData());
        QVERIFY(!err.contains("Unknown error"));
        QVERIFY(!QFile::exists(output));
        QCOMPARE(temporaryFiles(dir), QStringList{});
    }

    void testBenchReportsSpeedAndAgreement()
    {
        const Run r = runSare({QStringLiteral("bench"), QStringLiteral("emg"), QStringLiteral("--minutes"),
                               QStringLiteral("0.02"), QStringLiteral("--channels"), QStringLiteral("3"),
                               QStringLiteral("--fs"), QStringLiteral("2000"), QStringLiteral("--json")});
        QVERIFY2(r.exitCode == 0, r.err.constData());
        const QJsonObject json = QJsonDocument::fromJson(r.out).object();
        QCOMPARE(json.value(QStringLiteral("samples")).toInt(), 2400);
        QCOMPARE(json.value(QStringLiteral("channels")).toInt(), 3);
        QVERIFY(json.value(QStringLiteral("ns_per_sample")).toDouble() > 0.0);
        QVERIFY(json.value(QStringLiteral("plain_ns_per_sample")).toDouble() > 0.0);
        QVERIFY(json.value(QStringLiteral("max_difference_rms")).toDouble() <= 1e-11);
        QVERIFY(json.value(QStringLiteral("summary_ns_per_sample")).toDouble() > 0.0);
        QVERIFY(json.value(QStringLiteral("agrees")).toBool());
        QCOMPARE(runSare({QStringLiteral("bench"), QStringLiteral("emg"), QStringLiteral("--channels"),
                          QStringLiteral("0")})
                     .exitCode,
                 2);
    }
};

QTEST_GUILESS_MAIN(TestEmgFilterCli)
#include "tst_emgfiltercli.moc"
