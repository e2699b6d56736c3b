// readEdfSession (RecordedSessionFile.h): the SKS pressure channel at its 500 Hz grid, the
// controller state channel beside it, and the annotations that state the parameters, the strain
// calibration and the scenario.
#include "devices/replay/RecordedSessionFile.h"

#include "core/control/ControllerParameters.h"
#include "core/storage/EdfReader.h"
#include "core/storage/ImportError.h"
#include "devices/runtime/RecordingSetup.h"

#include <QFileInfo>
#include <QRegularExpression>

#include <cmath>

namespace sare::replay {

namespace {

using control::ControllerState;
using control::TimeUs;

TimeUs micros(double s)
{
    return TimeUs(std::llround(s * 1e6));
}

const char *const kPressureLabel = "SKS pressure";
const char *const kStateLabel = "Controller state";

QStringList channelNames(const storage::Recording &r)
{
    QStringList names;
    for (const storage::Channel &c : r.channels)
        names << QLatin1Char('"') + c.name + QLatin1Char('"');
    return names;
}

void readStates(const storage::Channel &state, RecordedSession &s, const QString &name)
{
    int previous = -1;
    for (std::size_t k = 0; k < state.samples.size(); ++k) {
        const double v = state.samples[k];
        if (!std::isfinite(v))
            continue;
        const int code = int(std::lround(v));
        if (code < 0 || code >= control::kControllerStateCount)
            throw ReplayInputError(
                QStringLiteral("%1: channel \"%2\", sample %3: %4 is not a controller state")
                    .arg(name, QLatin1String(kStateLabel))
                    .arg(k + 1)
                    .arg(v));
        if (previous >= 0 && code != previous)
            s.states.push_back({micros(state.startOffsetS + double(k) / state.sampleRateHz),
                                ControllerState(previous), ControllerState(code)});
        previous = code;
    }
}

void readAnnotations(const storage::Recording &r, RecordedSession &s, const QString &name)
{
    static const QRegularExpression strain(
        QStringLiteral("^strain: linear, ([0-9.]+) kPa, ([0-9.]+) kPa/%$"));
    static const QRegularExpression sensor(QStringLiteral("^sensor h ([0-9.]+) mm, L ([0-9.]+) mm$"));
    static const QRegularExpression scenario(
        QStringLiteral("\\b((?:un)?loaded-(?:un)?assisted|(?:un)?loaded-sham)\\b"));
    const control::ControllerParameters meta = control::ControllerParameters::loadBuiltIn();
    bool sham = false;
    for (const storage::Event &e : r.events) {
        QString key;
        double value = 0.0;
        if (runtime::parseParameterAnnotation(e.text, &key, &value)) {
            if (!meta.find(key))
                throw ReplayInputError(
                    QStringLiteral("%1: annotation \"%2\" at %3 s: no controller parameter is called %4")
                        .arg(name, e.text)
                        .arg(e.timeS, 0, 'f', 3)
                        .arg(key));
            const TimeUs t = micros(e.timeS);
            if (s.parameterChanges.empty() && (s.pressure.empty() || t <= s.pressure.front().timeUs))
                s.parameters.insert(key, value);
            else if (!s.parameterChanges.empty() && s.parameterChanges.back().timeUs == t)
                s.parameterChanges.back().values.insert(key, value);
            else
                s.parameterChanges.push_back({t, {{key, value}}});
            continue;
        }
        if (const QRegularExpressionMatch m = strain.match(e.text); m.hasMatch()) {
            s.baselinePressureKpa = m.captured(1).toDouble();
            s.sensitivityKpaPerPct = m.captured(2).toDouble();
        }
        if (e.text == QLatin1String("recording end") || e.text == QLatin1String("data end")) {
            // The last data record is padded past the end with held values, which would look
            // like a frozen sensor: the samples stop here.
            const TimeUs end = micros(e.timeS);
            while (!s.pressure.empty() && s.pressure.back().timeUs > end)
                s.pressure.pop_back();
            while (!s.states.empty() && s.states.back().timeUs > end)
                s.states.pop_back();
        }
        if (const QRegularExpressionMatch m = sensor.match(e.text); m.hasMatch()) {
            s.sensorHeightMm = m.captured(1).toDouble();
            s.sensorLengthMm = m.captured(2).toDouble();
        }
        if (const QRegularExpressionMatch m = scenario.match(e.text); m.hasMatch() && s.scenario.isEmpty())
            s.scenario = m.captured(1);
        if (e.text.contains(QLatin1String("sham"), Qt::CaseInsensitive))
            sham = true;
    }
    s.actions = operatorActionsOf(s.states, sham);
}

} // namespace

RecordedSession readEdfSession(const QString &path)
{
    const QString name = QFileInfo(path).fileName();
    storage::Recording recording;
    try {
        recording = storage::EdfReader().read(path);
    } catch (const storage::ImportError &e) {
        throw ReplayInputError(e.text());
    }
    const storage::Channel *pressure = recording.findChannel(QLatin1String(kPressureLabel));
    if (!pressure || pressure->sampleRateHz <= 0)
        throw ReplayInputError(QStringLiteral("%1: no \"%2\" channel (channels: %3); a replay needs the SKS "
                                              "pressure a suit session records")
                                   .arg(name, QLatin1String(kPressureLabel),
                                        recording.channels.empty() ? QStringLiteral("none")
                                                                   : channelNames(recording).join(", ")));
    RecordedSession s;
    s.path = path;
    s.kind = QStringLiteral("EDF+");
    s.framePeriodS = 1.0 / pressure->sampleRateHz;
    s.pressure.reserve(pressure->samples.size());
    for (std::size_t k = 0; k < pressure->samples.size(); ++k)
        if (std::isfinite(pressure->samples[k]))
            s.pressure.push_back(
                {micros(pressure->startOffsetS + double(k) / pressure->sampleRateHz), pressure->samples[k]});
    // Grid points before the session's first SKS sample hold 0 kPa (the recorder has nothing to
    // hold yet); no sensor reads 0, so they are left out rather than replayed as a sensor fault.
    std::size_t leading = 0;
    while (leading < s.pressure.size() && s.pressure[leading].pressureKpa == 0.0)
        ++leading;
    if (leading > 0 && leading < s.pressure.size()) {
        s.pressure.erase(s.pressure.begin(), s.pressure.begin() + std::ptrdiff_t(leading));
        s.notes << QStringLiteral("%1 sample(s) of 0 kPa before the first SKS sample left out").arg(leading);
    }
    if (s.pressure.empty())
        throw ReplayInputError(
            QStringLiteral("%1: channel \"%2\" holds no samples").arg(name, kPressureLabel));
    if (const storage::Channel *state = recording.findChannel(QLatin1String(kStateLabel)))
        readStates(*state, s, name);
    else
        s.notes << QStringLiteral("no \"%1\" channel: the arm is assumed at the first sample it is accepted, "
                                  "and there is nothing to validate against")
                       .arg(QLatin1String(kStateLabel));
    readAnnotations(recording, s, name);
    if (!s.states.empty() && s.states.front().from == ControllerState::Disarmed &&
        s.states.front().timeUs <= s.pressure.front().timeUs + micros(s.framePeriodS)) {
        s.armedAtStart = true;
        s.notes << QStringLiteral(
            "the arm was under way as the recording started: the first re-pressurisation "
            "is replayed but not compared");
    }
    if (s.parameters.isEmpty()) {
        s.parameters = control::ControllerParameters::loadBuiltIn().defaults();
        s.parametersSource = QStringLiteral("defaults: the file records no parameters");
    } else {
        // Keys a recording from before a parameter existed lacks take their defaults.
        const control::ParameterValues defaults = control::ControllerParameters::loadBuiltIn().defaults();
        for (auto it = defaults.begin(); it != defaults.end(); ++it)
            if (!s.parameters.contains(it.key())) {
                s.parameters.insert(it.key(), it.value());
                s.notes << QStringLiteral("%1 not recorded: its default %2").arg(it.key()).arg(it.value());
            }
        s.parametersSource = QStringLiteral("recorded in the file");
    }
    return s;
}

} // namespace sare::replay
