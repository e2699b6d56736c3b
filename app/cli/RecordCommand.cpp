// sare record: a headless recording of a suit session on any connection (a suit on can0, a bench
// emulator, the simulated suit): the same channels, annotations and recovery journal as the GUI's
// recordings, progress on stderr, SIGINT/SIGTERM/SIGHUP close the file cleanly (docs/cli.md).

#include "app/cli/CommandLine.h"
#include "app/cli/Commands.h"
#include "app/cli/Output.h"
#include "app/cli/SafeOutputFile.h"
#include "app/cli/SessionReport.h"
#include "app/cli/StopSignals.h"
#include "app/session/ComposedSuitSession.h"

#include "core/storage/EdfAnnotationJournal.h"

#include <QElapsedTimer>
#include <QEventLoop>
#include <QFileInfo>
#include <QJsonObject>
#include <QTimer>
#include <cstdio>
#include <unistd.h>

namespace sare::cli {

namespace {

const char *const kRecordUsage =
    R"(usage: sare record --connect URL --out FILE.edf [--duration S] [--frame-log LOG] [--arm]
                   [--subject CODE] [--sensor-height-mm H] [--sensor-length-mm L]
                   [--connect-timeout S] [--json]

  --connect URL       the suit: socketcan:can0, virtualcan:tcp://127.0.0.1:PORT/can0, sim (the
                      simulated suit), or PLUGIN:INTERFACE of another installed Qt CAN plugin
  --out FILE.edf      EDF+ recording to write (refuses to overwrite); its journal FILE.edf.journal
                      lets `sare recover` repair it after a kill
  --duration S        stop after S seconds (default: until SIGINT/SIGTERM, e.g. Ctrl+C)
  --frame-log LOG     also write every CAN frame the host saw, in can-utils candump -L format
  --arm               arm the assist controller once both nodes are online (the suit assists);
                      it is disarmed again at the end, and the recording goes on until the
                      actuator is home (about 7 s from the full stroke)
  --subject CODE      pseudonymous subject code for the EDF+ header
  --sensor-height-mm H  the wearer's SKS height above the spine's bending axis, for curvature and
                      lumbar flexion (default: 60 mm on a suit, the subject model's with sim)
  --sensor-length-mm L  the SKS length over the lumbar spine (default 300 mm)
  --connect-timeout S give up when the link is not connected within S seconds (default 5)
  --json              print the session's link, node, frame and controller report as one JSON object

Progress goes to stderr; a link or node that drops out is annotated in the recording. Exit 1 when
the link never connected, the SKS node was never heard, or the recording failed.)";

struct RecordOptions {
    QString connection;
    QString outPath;
    QString frameLogPath;
    QString subject;
    double durationS = 0.0; // 0: until a signal
    double connectTimeoutS = 5.0;
    bool arm = false;
    bool json = false;
    std::optional<composition::WearerGeometry> wearer;
};

QStringList outputsOf(const RecordOptions &o)
{
    QStringList outputs{o.outPath, storage::EdfAnnotationJournal::pathFor(o.outPath)};
    if (!o.frameLogPath.isEmpty()) {
        const QString log = QFileInfo(o.frameLogPath).absoluteFilePath();
        for (const QString &output : outputs)
            if (QFileInfo(output).absoluteFilePath() == log)
                throw OutputFileError(QStringLiteral("%1: --frame-log names the recording %2 itself")
                                          .arg(o.frameLogPath, output));
        outputs << o.frameLogPath;
    }
    return outputs;
}

// Runs the event loop for ms milliseconds, or until done() holds (checked every 20 ms).
template <typename Done> bool pumpUntil(Done done, int ms)
{
    QElapsedTimer t;
    t.start();
    while (!done()) {
        if (t.elapsed() >= ms || StopSignals::received())
            return false;
        QEventLoop loop;
        QTimer::singleShot(20, &loop, &QEventLoop::quit);
        loop.exec();
    }
    return true;
}

// Follows the link and both nodes while the recording runs: annotates each drop-out and return
// (so a gap in the file says why), keeps the controller armed when asked, prints progress.
class RecordingWatch {
public:
    RecordingWatch(runtime::SuitSession &session, const RecordOptions &options)
        : m_session(session), m_options(options), m_tty(isatty(STDERR_FILENO) == 1)
    {
    }

    void poll(double elapsedS)
    {
        const runtime::SessionStatus st = m_session.status();
        const bool connected = st.linkState == devices::SuitLink::State::Connected;
        if (connected != m_connected) {
            m_session.mark(connected ? QStringLiteral("link back: %1").arg(st.linkText)
                                     : QStringLiteral("link lost: %1").arg(st.linkText));
            m_connected = connected;
        }
        noteNode(st, devices::NodeId::Sks, QStringLiteral("SKS node"), m_sksOnline);
        noteNode(st, devices::NodeId::Actuator, QStringLiteral("actuator node"), m_actuatorOnline);
        m_sksEverOnline = m_sksEverOnline || m_sksOnline;
        for (std::size_t i = m_faultsSeen; i < m_session.faults().size(); ++i) {
            const runtime::SessionFault &f = m_session.faults()[i];
            std::fprintf(stderr, "%srecord: fault %s: %s\n", m_tty ? "\n" : "", qUtf8Printable(f.code),
                         qUtf8Printable(f.description));
        }
        m_faultsSeen = m_session.faults().size();
        if (m_options.arm)
            keepArmed(st, elapsedS);
        progress(st, elapsedS);
    }

    bool sksEverOnline() const { return m_sksEverOnline; }
    void finishLine() const
    {
        if (m_tty && m_printed)
            std::fputc('\n', stderr);
    }

private:
    void noteNode(const runtime::SessionStatus &st, devices::NodeId node, const QString &name, bool &was)
    {
        const bool online = st.statistics.online(node);
        if (online == was)
            return;
        if (online || m_sksEverOnline || node != devices::NodeId::Sks)
            m_session.mark(QStringLiteral("%1 %2").arg(name, online ? QStringLiteral("online")
                                                                    : QStringLiteral("offline")));
        was = online;
    }

    void keepArmed(const runtime::SessionStatus &st, double elapsedS)
    {
        // Arming is refused until both nodes are heard and the wearer is upright: asked again.
        if (st.controllerState != control::ControllerState::Disarmed || !m_sksOnline || !m_actuatorOnline ||
            st.latchedFault != control::FaultCode::None || elapsedS - m_lastArmS < 0.25)
            return;
        m_lastArmS = elapsedS;
        if (st.lastRefusal == control::OperatorRefusal::NotAtHome)
            m_session.disarm(); // a disarm takes an actuator off home back home first
        else
            m_session.arm();
    }

    void progress(const runtime::SessionStatus &st, double elapsedS)
    {
        const double every = m_tty ? 0.5 : 10.0;
        if (elapsedS - m_lastProgressS < every)
            return;
        m_lastProgressS = elapsedS;
        m_printed = true;
        std::fprintf(stderr, "%srecord: %.1f s, link %s, SKS %s, actuator %s, controller %s, %s",
                     m_tty ? "\r\033[K" : "", elapsedS,
                     st.linkState == devices::SuitLink::State::Connected ? "connected" : "DOWN",
                     m_sksOnline ? "online" : "OFFLINE", m_actuatorOnline ? "online" : "OFFLINE",
                     control::toString(st.controllerState),
                     qUtf8Printable(QFileInfo(m_options.outPath).fileName()));
        if (!m_tty)
            std::fputc('\n', stderr);
        std::fflush(stderr);
    }

    runtime::SuitSession &m_session;
    const RecordOptions &m_options;
    const bool m_tty;
    bool m_connected = true; // the recording starts on a connected link
    bool m_sksOnline = false, m_actuatorOnline = false, m_sksEverOnline = false;
    std::size_t m_faultsSeen = 0;
    double m_lastArmS = -1e9, m_lastProgressS = -1e9;
    bool m_printed = false;
};

RecordOptions parse(const QStringList &args, bool *help)
{
    const CommandLine cl(args,
                         {QStringLiteral("connect"), QStringLiteral("out"), QStringLiteral("duration"),
                          QStringLiteral("frame-log"), QStringLiteral("subject"),
                          QStringLiteral("connect-timeout"), QStringLiteral("sensor-height-mm"),
                          QStringLiteral("sensor-length-mm")},
                         {QStringLiteral("arm"), QStringLiteral("json"), QStringLiteral("help")});
    *help = cl.flag(QStringLiteral("help"));
    RecordOptions o;
    if (*help)
        return o;
    if (!cl.positional().isEmpty())
        throw UsageError(QStringLiteral("unexpected argument '%1'").arg(cl.positional().first()));
    o.connection = cl.requiredText(QStringLiteral("connect"));
    o.outPath = cl.requiredText(QStringLiteral("out"));
    o.frameLogPath = cl.text(QStringLiteral("frame-log"));
    o.subject = cl.text(QStringLiteral("subject"));
    if (o.subject.size() > 40)
        throw UsageError(QStringLiteral("--subject: at most 40 characters"));
    if (cl.has(QStringLiteral("duration")))
        o.durationS = cl.number(QStringLiteral("duration"), 0.1, 30.0 * 24 * 3600);
    o.connectTimeoutS = cl.number(QStringLiteral("connect-timeout"), 5.0, 0.1, 600.0);
    if (cl.has(QStringLiteral("sensor-height-mm")) || cl.has(QStringLiteral("sensor-length-mm"))) {
        composition::WearerGeometry w;
        w.spine.sensorHeightMm =
            cl.number(QStringLiteral("sensor-height-mm"), w.spine.sensorHeightMm, 10.0, 300.0);
        w.spine.sensorLengthMm =
            cl.number(QStringLiteral("sensor-length-mm"), w.spine.sensorLengthMm, 50.0, 800.0);
        w.source = QStringLiteral("given on the command line");
        o.wearer = w;
    }
    o.arm = cl.flag(QStringLiteral("arm"));
    o.json = cl.flag(QStringLiteral("json"));
    return o;
}

} // namespace

int runRecord(const QStringList &args)
{
    quietVirtualCan();
    RecordOptions o;
    if (const auto exit = parseCommand(parse, args, QString::fromUtf8(kRecordUsage), o))
        return *exit;
    try {
        for (const QString &output : outputsOf(o))
            SafeOutputFile::checkNew(output, {});
    } catch (const OutputFileError &e) {
        return runtimeFailure(e.message());
    }

    StopSignals::install();
    composition::ComposedSuitSession composed(o.connection, control::ControllerSettings{}, nullptr, {},
                                              o.wearer);
    runtime::SuitSession &session = composed.session();
    QString error;
    if (!session.connectSuit(&error))
        return runtimeFailure(QStringLiteral("record: cannot connect to %1: %2").arg(o.connection, error));
    const auto connected = [&] { return session.status().linkState == devices::SuitLink::State::Connected; };
    if (!pumpUntil(connected, int(o.connectTimeoutS * 1000))) {
        const QString why = session.status().linkText;
        session.disconnectSuit();
        if (StopSignals::received())
            return runtimeFailure(QStringLiteral("record: stopped by a signal before the link connected"));
        return runtimeFailure(QStringLiteral("record: %1 did not connect within %2 s: %3")
                                  .arg(o.connection)
                                  .arg(o.connectTimeoutS)
                                  .arg(why));
    }
    std::fprintf(stderr, "record: %s\n", qUtf8Printable(session.status().linkText));

    runtime::RecordingRequest request;
    request.path = o.outPath;
    request.info.subjectCode = o.subject;
    request.info.adminCode = QStringLiteral("sare record");
    // The header holds 40 characters; the whole connection string is the first annotation.
    request.info.recordingNote =
        QStringLiteral("recorded from %1").arg(session.linkSettings().plugin).left(40);
    if (!session.startRecording(request, &error)) {
        session.disconnectSuit();
        return runtimeFailure(QStringLiteral("record: cannot record to %1: %2").arg(o.outPath, error));
    }
    const control::TimeUs originUs = session.nowUs();
    session.mark(QStringLiteral("recording start (%1)").arg(o.connection));
    if (!o.frameLogPath.isEmpty() && !session.startFrameLog(o.frameLogPath, &error)) {
        session.stopRecording(nullptr);
        session.disconnectSuit();
        return runtimeFailure(QStringLiteral("record: %1").arg(error));
    }

    RecordingWatch watch(session, o);
    QElapsedTimer wall;
    wall.start();
    const auto elapsedS = [&] { return double(session.nowUs() - originUs) * 1e-6; };
    pumpUntil(
        [&] {
            watch.poll(elapsedS());
            return o.durationS > 0 && elapsedS() >= o.durationS;
        },
        o.durationS > 0 ? int(o.durationS * 1000) + 60'000 : 2'000'000'000);
    watch.finishLine();
    const int signal = StopSignals::received();

    // Never leave the suit assisting behind us: disarm and let it reach home, recorded (from the
    // full stroke at the return speed that takes about 7 s; give up after 15 s).
    if (session.status().controllerState != control::ControllerState::Disarmed) {
        session.disarm();
        const auto settled = [&] {
            session.pollEvents();
            const auto s = session.status().controllerState;
            return s == control::ControllerState::Disarmed || s == control::ControllerState::Fault ||
                   s == control::ControllerState::EStop;
        };
        QElapsedTimer t;
        t.start();
        if (!settled())
            std::fprintf(stderr, "record: disarmed; recording until the actuator is home\n");
        while (!settled() && t.elapsed() < 15000) {
            QEventLoop loop;
            QTimer::singleShot(20, &loop, &QEventLoop::quit);
            loop.exec();
        }
    }
    const double seconds = elapsedS();
    if (signal) // the recorder writes "recording end" itself
        session.mark(QStringLiteral("interrupted by signal %1").arg(signal));
    QString recordError, logError;
    const bool recorded = session.stopRecording(&recordError);
    if (!o.frameLogPath.isEmpty())
        session.stopFrameLog(&logError);
    session.pollEvents();
    QJsonObject report = sessionReportJson(session, originUs);
    report[QStringLiteral("recording")] = QJsonObject{{QStringLiteral("path"), o.outPath},
                                                      {QStringLiteral("seconds"), seconds},
                                                      {QStringLiteral("ok"), recorded}};
    if (!o.frameLogPath.isEmpty())
        report[QStringLiteral("frame_log")] = o.frameLogPath;
    report[QStringLiteral("interrupted_by_signal")] = signal;
    session.disconnectSuit();

    if (o.json)
        printJson(report);
    else
        printText(sessionReportText(report) +
                  QStringLiteral("\nrecording: %1, %2 s").arg(o.outPath).arg(seconds, 0, 'f', 1));
    if (!recorded)
        return runtimeFailure(QStringLiteral("record: the recording %1 failed: %2 (what was written is kept; "
                                             "`sare recover %1` repairs it)")
                                  .arg(o.outPath, recordError));
    if (!logError.isEmpty())
        return runtimeFailure(QStringLiteral("record: the frame log failed: %1").arg(logError));
    if (!watch.sksEverOnline())
        return runtimeFailure(QStringLiteral("record: the SKS node was never heard on %1 (is the suit "
                                             "powered and on this bus?)")
                                  .arg(o.connection));
    return ExitOk;
}

} // namespace sare::cli
