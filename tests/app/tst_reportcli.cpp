// `sare report` end to end: a results.json written here from a TrialResult
// built by core/report on synthetic EMG, printed by the built binary to PDF
// and CSV; the same model in its --json; the SafeOutputFile rules (no
// overwrite without --force, never the input); bad input named; no display needed;
// --db: a session `sare trial run --db` recorded, reported from its stored result.
#include "core/report/TrialResultCsv.h"
#include "core/report/TrialResultJson.h"
#include "tests/app/SareCli.h"
#include "tests/report/SyntheticFatigue.h"
#include "tests/report/SyntheticTrial.h"

#include <QFile>
#include <QJsonDocument>
#include <QProcessEnvironment>
#include <QRegularExpression>
#include <QTemporaryDir>
#include <QtTest>

using namespace sare::report;
using sare::test::runSare;

namespace {

TrialResult sampleResult()
{
    std::vector<SubjectInput> inputs{test::subject(QStringLiteral("S01"), 3, 0.7, 0.8),
                                     test::subject(QStringLiteral("S02"), 4, 0.65, 0.75),
                                     test::subject(QStringLiteral("S03"), 5, 0.72, 0.78)};
    return TrialResultBuilder(QStringLiteral("cli-protocol"), sare::emg::NormalisationMethod::None)
        .build(inputs);
}

bool writeBytes(const QString &path, const QByteArray &bytes)
{
    QFile f(path);
    return f.open(QIODevice::WriteOnly) && f.write(bytes) == bytes.size();
}

QByteArray readBytes(const QString &path)
{
    QFile f(path);
    return f.open(QIODevice::ReadOnly) ? f.readAll() : QByteArray();
}

// The paper's protocol, shortened: 3 lifts, no relaxation, short rest and baseline.
QString writeShortProtocol(const QTemporaryDir &dir)
{
    QFile in(QStringLiteral(":/protocols/paper.json"));
    if (!in.open(QIODevice::ReadOnly))
        return {};
    QJsonObject o = QJsonDocument::fromJson(in.readAll()).object();
    o[QStringLiteral("lifts_per_scenario")] = 3;
    o[QStringLiteral("relaxation_s")] = 0;
    o[QStringLiteral("rest_s")] = 5;
    o[QStringLiteral("baseline_s")] = 2;
    o[QStringLiteral("order")] = QStringLiteral("fixed");
    const QString path = dir.filePath(QStringLiteral("short.json"));
    return writeBytes(path, QJsonDocument(o).toJson()) ? path : QString();
}

} // namespace

class TestReportCli : public QObject {
    Q_OBJECT

    QTemporaryDir m_dir;
    QString m_input;
    QByteArray m_inputBytes;

private slots:
    void initTestCase()
    {
        QVERIFY(m_dir.isValid());
        m_input = m_dir.filePath(QStringLiteral("results.json"));
        m_inputBytes = QJsonDocument(toJson(sampleResult())).toJson();
        QVERIFY(writeBytes(m_input, m_inputBytes));
    }

    void testWritesPdfAndCsvFromTheOneModel()
    {
        const QString pdf = m_dir.filePath(QStringLiteral("out.pdf"));
        const QString csv = m_dir.filePath(QStringLiteral("out.csv"));
        const auto r =
            runSare({QStringLiteral("report"), QStringLiteral("--input"), m_input, QStringLiteral("--pdf"),
                     pdf, QStringLiteral("--csv"), csv, QStringLiteral("--json")});
        QVERIFY2(r.exitCode == 0, r.err.constData());
        QVERIFY(readBytes(pdf).startsWith("%PDF-"));
        const QJsonObject out = QJsonDocument::fromJson(r.out).object();
        QVERIFY2(out.value(QStringLiteral("pages")).toInt() >= 2, r.out.constData());
        QCOMPARE(out.value(QStringLiteral("pdf")).toString(), QFileInfo(pdf).absoluteFilePath());
        QCOMPARE(out.value(QStringLiteral("pdf_bytes")).toInteger(), QFileInfo(pdf).size());
        // The JSON and CSV printed are the model read from the input, number for number.
        const QJsonObject input = QJsonDocument::fromJson(m_inputBytes).object();
        QCOMPARE(out.value(QStringLiteral("result")).toObject(), input);
        QCOMPARE(readBytes(csv), toCsv(trialResultFromJson(input)));
        QCOMPARE(readBytes(m_input), m_inputBytes);
    }

    void testNoRuntimeDirectoryNoticeWithoutALoginSession()
    {
        // A cron job or a bare ssh session has no XDG_RUNTIME_DIR: the report is written
        // with nothing on stderr (Qt's notice about it is not the user's business).
        QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
        env.remove(QStringLiteral("XDG_RUNTIME_DIR"));
        QProcess p;
        p.setProcessEnvironment(env);
        const QString pdf = m_dir.filePath(QStringLiteral("noxdg.pdf"));
        p.start(QStringLiteral(SARE_CLI_PATH),
                {QStringLiteral("report"), QStringLiteral("--input"), m_input, QStringLiteral("--pdf"), pdf});
        QVERIFY(p.waitForFinished(120000));
        const QByteArray err = p.readAllStandardError();
        QCOMPARE(p.exitCode(), 0);
        QVERIFY2(err.isEmpty(), err.constData());
        QVERIFY(readBytes(pdf).startsWith("%PDF-"));
    }

    void testTextOutputAndTrialDirectory()
    {
        const QString pdf = m_dir.filePath(QStringLiteral("fromdir.pdf"));
        const auto r =
            runSare({QStringLiteral("report"), QStringLiteral("--input"), m_dir.path(),
                     QStringLiteral("--pdf"), pdf, QStringLiteral("--page-size"), QStringLiteral("letter")});
        QVERIFY2(r.exitCode == 0, r.err.constData());
        QVERIFY(readBytes(pdf).startsWith("%PDF-"));
        const TrialResult result = trialResultFromJson(QJsonDocument::fromJson(m_inputBytes).object());
        const QString text = QString::fromUtf8(r.out);
        const QString peakLoaded = QStringLiteral("%1 ± %2 %")
                                       .arg(result.group->peakLoaded.efficiency.mean * 100.0, 0, 'f', 1)
                                       .arg(*result.group->peakLoaded.efficiency.sd * 100.0, 0, 'f', 1);
        QVERIFY2(text.contains(peakLoaded), qPrintable(text));
        QVERIFY(text.contains(QStringLiteral("paper 32 ± 15 %")));
        QVERIFY(text.contains(pdf));
    }

    // One line per E measure: the subjects a paired t test needs at 80 % power, from this trial's E
    // and from the paper's (docs/reports.md, "Sample size"). sampleResult()'s E are {30, 35, 28} %
    // loaded (d = 8.60) and {20, 25, 22} % unloaded (d = 8.87): 3 subjects each; the paper's d
    // 2.13 and 1.78 need 4 and 5 (SciPy 1.10.1, tests/report/make_samplesize_golden.py's power()).
    void testTextOutputHasTheSampleSize()
    {
        const QString pdf = m_dir.filePath(QStringLiteral("samplesize.pdf"));
        const auto r = runSare(
            {QStringLiteral("report"), QStringLiteral("--input"), m_input, QStringLiteral("--pdf"), pdf});
        QVERIFY2(r.exitCode == 0, r.err.constData());
        const QString text = QString::fromUtf8(r.out);
        for (const QString &wanted :
             {QStringLiteral(
                  "Peak EMG, loaded: n = 3 subjects for 80 % power (paired t, α = 0.05, observed d = "
                  "8.60); with the paper's 32 ± 15 %: n = 4 (d = 2.13)\n"),
              QStringLiteral("iEMG, loaded: n = 3 subjects for 80 % power (paired t, α = 0.05, observed d = "
                             "8.60); with the paper's 24.2 ± 13.6 %: n = 5 (d = 1.78)\n"),
              QStringLiteral(
                  "iEMG, unloaded: n = 3 subjects for 80 % power (paired t, α = 0.05, observed d = "
                  "8.87); with the paper's 23.6 ± 9 %: n = 4 (d = 2.62)\n")})
            QVERIFY2(text.contains(wanted), qPrintable(wanted + QStringLiteral(" not in:\n") + text));
    }

    // The fatigue comparison of the PDF's table, a line per condition and index, when the result
    // has spectral indices: these subjects' MDF falls 1.0-1.4 Hz per lift assisted and 3.4-4.0
    // unassisted (SyntheticFatigue.h), so assisted minus unassisted is positive.
    void testTextOutputHasTheFatigueComparison()
    {
        std::vector<SubjectInput> inputs;
        for (int i = 0; i < 3; ++i)
            inputs.push_back(test::fatigueSubject(QStringLiteral("S%1").arg(i + 1), 100 + 10 * i,
                                                  -1.0 - 0.2 * i, -4.0 + 0.3 * i));
        const TrialResult result =
            TrialResultBuilder(QStringLiteral("fatigue"), sare::emg::NormalisationMethod::None).build(inputs);
        const QString input = m_dir.filePath(QStringLiteral("fatigue.json"));
        QVERIFY(writeBytes(input, QJsonDocument(toJson(result)).toJson()));
        const auto r = runSare({QStringLiteral("report"), QStringLiteral("--input"), input,
                                QStringLiteral("--pdf"), m_dir.filePath(QStringLiteral("fatigue.pdf"))});
        QVERIFY2(r.exitCode == 0, r.err.constData());
        const QString text = QString::fromUtf8(r.out);
        QVERIFY2(
            text.contains(QStringLiteral("MDF and MNF slopes (Hz per lift), assisted against unassisted")),
            qPrintable(text));
        for (const QString &condition : {QStringLiteral("Loaded"), QStringLiteral("Unloaded")}) {
            const QRegularExpression line(
                condition + QStringLiteral(R"( MDF: assisted (-?[0-9.]+) ± [0-9.]+, unassisted )"
                                           R"((-?[0-9.]+) ± [0-9.]+, difference ([0-9.]+) \(n 3, )"
                                           R"(t\(2\) = [0-9.]+, p [^)]+\)\n)"));
            const QRegularExpressionMatch m = line.match(text);
            QVERIFY2(m.hasMatch(), qPrintable(condition + QStringLiteral(" MDF line not in:\n") + text));
            QVERIFY(m.captured(1).toDouble() < 0.0);
            QVERIFY(m.captured(2).toDouble() < m.captured(1).toDouble());
            QVERIFY(m.captured(3).toDouble() > 1.0);
        }
    }

    void testRefusesToOverwrite()
    {
        const QString pdf = m_dir.filePath(QStringLiteral("existing.pdf"));
        QVERIFY(writeBytes(pdf, "keep me"));
        auto r = runSare(
            {QStringLiteral("report"), QStringLiteral("--input"), m_input, QStringLiteral("--pdf"), pdf});
        QCOMPARE(r.exitCode, 1);
        QVERIFY2(r.err.contains(pdf.toUtf8()), r.err.constData());
        QCOMPARE(readBytes(pdf), QByteArray("keep me"));
        // A refused CSV leaves the PDF unwritten too: every output is checked first.
        const QString fresh = m_dir.filePath(QStringLiteral("fresh.pdf"));
        r = runSare({QStringLiteral("report"), QStringLiteral("--input"), m_input, QStringLiteral("--pdf"),
                     fresh, QStringLiteral("--csv"), pdf});
        QCOMPARE(r.exitCode, 1);
        QVERIFY(!QFileInfo::exists(fresh));
        r = runSare({QStringLiteral("report"), QStringLiteral("--input"), m_input, QStringLiteral("--pdf"),
                     pdf, QStringLiteral("--force")});
        QVERIFY2(r.exitCode == 0, r.err.constData());
        QVERIFY(readBytes(pdf).startsWith("%PDF-"));
    }

    void testNeverWritesOverTheInput()
    {
        for (const QString &option : {QStringLiteral("--pdf"), QStringLiteral("--csv")}) {
            QStringList args{QStringLiteral("report"), QStringLiteral("--input"), m_input,
                             QStringLiteral("--force")};
            if (option == QLatin1String("--csv"))
                args << QStringLiteral("--pdf") << m_dir.filePath(QStringLiteral("other.pdf"));
            args << option << m_input;
            const auto r = runSare(args);
            QCOMPARE(r.exitCode, 1);
            QCOMPARE(readBytes(m_input), m_inputBytes);
        }
    }

    void testBadInputIsNamed()
    {
        const QString pdf = m_dir.filePath(QStringLiteral("bad.pdf"));
        const QString notJson = m_dir.filePath(QStringLiteral("notjson.json"));
        QVERIFY(writeBytes(notJson, "{ \"format\": "));
        auto r = runSare(
            {QStringLiteral("report"), QStringLiteral("--input"), notJson, QStringLiteral("--pdf"), pdf});
        QCOMPARE(r.exitCode, 1);
        QVERIFY2(r.err.contains("notjson.json") && r.err.contains("not JSON"), r.err.constData());

        QJsonObject broken = QJsonDocument::fromJson(m_inputBytes).object();
        broken.remove(QStringLiteral("subjects"));
        const QString missing = m_dir.filePath(QStringLiteral("missing.json"));
        QVERIFY(writeBytes(missing, QJsonDocument(broken).toJson()));
        r = runSare(
            {QStringLiteral("report"), QStringLiteral("--input"), missing, QStringLiteral("--pdf"), pdf});
        QCOMPARE(r.exitCode, 1);
        QVERIFY2(r.err.contains("missing.json") && r.err.contains("subjects"), r.err.constData());

        r = runSare({QStringLiteral("report"), QStringLiteral("--input"),
                     m_dir.filePath(QStringLiteral("nope.json")), QStringLiteral("--pdf"), pdf});
        QCOMPARE(r.exitCode, 1);
        QVERIFY(r.err.contains("nope.json"));
        QVERIFY(!QFileInfo::exists(pdf));

        QCOMPARE(runSare({QStringLiteral("report"), QStringLiteral("--pdf"), pdf}).exitCode, 2);
        QCOMPARE(runSare({QStringLiteral("report"), QStringLiteral("--input"), m_input,
                          QStringLiteral("--pdf"), pdf, QStringLiteral("--page-size"), QStringLiteral("a3")})
                     .exitCode,
                 2);
        QVERIFY(!QFileInfo::exists(pdf));
    }

    void testReportsARecordedSession()
    {
        QTemporaryDir tmp;
        QVERIFY(tmp.isValid());
        const QString protocol = writeShortProtocol(tmp);
        QVERIFY(!protocol.isEmpty());
        const QString db = tmp.filePath(QStringLiteral("studio.sqlite"));
        const QString run = tmp.filePath(QStringLiteral("run"));
        auto r = runSare({QStringLiteral("trial"), QStringLiteral("run"), QStringLiteral("--simulate"),
                          QStringLiteral("--subjects"), QStringLiteral("2"), QStringLiteral("--out"), run,
                          QStringLiteral("--protocol"), protocol, QStringLiteral("--db"), db,
                          QStringLiteral("--json")},
                         300000);
        QVERIFY2(r.exitCode == 0, r.err.constData());
        const QString session =
            QString::number(QJsonDocument::fromJson(r.out).object()["session"].toInteger());
        QVERIFY(session.toInt() >= 1);

        const QString out = tmp.filePath(QStringLiteral("report"));
        const QStringList args{QStringLiteral("report"),
                               QStringLiteral("--db"),
                               db,
                               QStringLiteral("--session"),
                               session,
                               QStringLiteral("--out"),
                               out};
        r = runSare(args + QStringList{QStringLiteral("--json")});
        QVERIFY2(r.exitCode == 0, r.err.constData());
        const QDir dir(out);
        QVERIFY(readBytes(dir.filePath(QStringLiteral("report.pdf"))).startsWith("%PDF-"));
        // The stored result is the one the run wrote, so the files are the run's, byte for byte.
        const QByteArray runJson = readBytes(QDir(run).filePath(QStringLiteral("results.json")));
        QVERIFY(!runJson.isEmpty());
        QCOMPARE(QJsonDocument::fromJson(readBytes(dir.filePath(QStringLiteral("results.json")))).object(),
                 QJsonDocument::fromJson(runJson).object());
        QCOMPARE(readBytes(dir.filePath(QStringLiteral("results.csv"))),
                 readBytes(QDir(run).filePath(QStringLiteral("results.csv"))));
        const QJsonObject o = QJsonDocument::fromJson(r.out).object();
        QCOMPARE(o["pdf"].toString(),
                 QFileInfo(dir.filePath(QStringLiteral("report.pdf"))).absoluteFilePath());
        QVERIFY(o["pages"].toInt() >= 2);
        QCOMPARE(o["result"].toObject()["subjects"].toArray().size(), 2);

        // Again: refused without --force, the report untouched; replaced with it.
        const QByteArray pdfBefore = readBytes(dir.filePath(QStringLiteral("report.pdf")));
        r = runSare(args);
        QCOMPARE(r.exitCode, 1);
        QVERIFY2(r.err.contains("report.pdf"), r.err.constData());
        QCOMPARE(readBytes(dir.filePath(QStringLiteral("report.pdf"))), pdfBefore);
        r = runSare(args + QStringList{QStringLiteral("--force")});
        QVERIFY2(r.exitCode == 0, r.err.constData());

        // A session the database does not hold: exit 1 naming it, nothing written.
        const QString none = tmp.filePath(QStringLiteral("none"));
        r = runSare({QStringLiteral("report"), QStringLiteral("--db"), db, QStringLiteral("--session"),
                     QStringLiteral("4242"), QStringLiteral("--out"), none});
        QCOMPARE(r.exitCode, 1);
        QVERIFY2(r.err.contains("session 4242"), r.err.constData());
        QVERIFY(!QFileInfo::exists(none));
        // No database, a missing --session, --db beside --input: refused.
        r = runSare({QStringLiteral("report"), QStringLiteral("--db"),
                     tmp.filePath(QStringLiteral("absent.sqlite")), QStringLiteral("--session"), session,
                     QStringLiteral("--out"), none});
        QCOMPARE(r.exitCode, 1);
        QVERIFY(r.err.contains("absent.sqlite"));
        QVERIFY(!QFileInfo::exists(tmp.filePath(QStringLiteral("absent.sqlite"))));
        QCOMPARE(
            runSare({QStringLiteral("report"), QStringLiteral("--db"), db, QStringLiteral("--out"), none})
                .exitCode,
            2);
        QCOMPARE(runSare({QStringLiteral("report"), QStringLiteral("--db"), db, QStringLiteral("--session"),
                          session, QStringLiteral("--out"), none, QStringLiteral("--input"), m_input})
                     .exitCode,
                 2);
        QVERIFY(!QFileInfo::exists(none));
    }

    void testRunsWithoutADisplay()
    {
        QProcess p;
        QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
        env.remove(QStringLiteral("DISPLAY"));
        env.remove(QStringLiteral("WAYLAND_DISPLAY"));
        env.insert(QStringLiteral("QT_QPA_PLATFORM"), QStringLiteral("xcb"));
        p.setProcessEnvironment(env);
        const QString pdf = m_dir.filePath(QStringLiteral("nodisplay.pdf"));
        p.start(QStringLiteral(SARE_CLI_PATH),
                {QStringLiteral("report"), QStringLiteral("--input"), m_input, QStringLiteral("--pdf"), pdf});
        QVERIFY(p.waitForFinished(60000));
        QVERIFY2(p.exitStatus() == QProcess::NormalExit && p.exitCode() == 0,
                 p.readAllStandardError().constData());
        QVERIFY(readBytes(pdf).startsWith("%PDF-"));
    }
};

QTEST_GUILESS_MAIN(TestReportCli)
#include "tst_reportcli.moc"
