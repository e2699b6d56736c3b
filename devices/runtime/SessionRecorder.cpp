#include "devices/runtime/SessionRecorder.h"

#include "core/control/ControllerState.h"
#include "core/storage/EdfChannelSpec.h"

#include <QMutexLocker>
#include <algorithm>

namespace sare::runtime {

using control::ControllerState;
using control::TimeUs;

namespace {
constexpr TimeUs kFastPeriodUs = 2000; // 500 Hz channels
constexpr TimeUs kSlowPeriodUs = 5000; // 200 Hz channels
constexpr TimeUs kSettleUs = 20'000;   // host records this old are complete (SKS and status interleave)
constexpr const char *kFastLabels[] = {"SKS pressure", "Strain", "Curvature", "Lumbar flexion",
                                       "Controller state"};
constexpr const char *kSlowLabels[] = {"Actuator stroke", "Thrust", "Line pressure"};

} // namespace

SessionRecorder::SessionRecorder(SpscQueue<HostRecord> &host, SpscQueue<AuxRecord> *aux)
    : m_host(host), m_aux(aux)
{
    m_heldSks[0] = 300.0; // upright until the first sample
}

SessionRecorder::~SessionRecorder() = default;

std::vector<storage::EdfChannelSpec> truthChannels()
{
    const auto spec = [](const char *label, const char *unit, double min, double max,
                         const char *transducer) {
        storage::EdfChannelSpec s;
        s.label = QString::fromLatin1(label);
        s.physicalUnit = QString::fromUtf8(unit);
        s.sampleRateHz = 1000.0;
        s.physicalMin = min;
        s.physicalMax = max;
        s.transducer = QString::fromLatin1(transducer);
        return s;
    };
    return {spec("MSAM force", "N", -10, 200, "simulation truth: MSAM force on the back (eq. 2)"),
            spec("MSAM available", "N", -10, 200, "simulation truth: eq. 2 force released at this posture"),
            spec("LES force", "N", -10, 2000, "simulation truth: LES force with the assist (eq. 1)"),
            spec("LES demand", "N", -10, 2000, "simulation truth: LES force without the suit (eq. 1)"),
            spec("Passive moment", "Nm", -10, 300, "simulation truth: passive lumbar tissue moment")};
}

std::vector<storage::EdfChannelSpec> SessionRecorder::channelSpecs() const
{
    std::vector<storage::EdfChannelSpec> specs = storage::suitRecordingChannels(m_emgCount);
    // Which geometry the derived channels were computed with, in each channel's own header.
    for (storage::EdfChannelSpec &s : specs) {
        if (s.label == QLatin1String("Curvature"))
            s.transducer =
                QStringLiteral("strain / sensor height, h = %1 mm").arg(m_spine.sensorHeightMm, 0, 'f', 1);
        else if (s.label == QLatin1String("Lumbar flexion"))
            s.transducer = QStringLiteral("strain / h x L, h = %1 mm, L = %2 mm")
                               .arg(m_spine.sensorHeightMm, 0, 'f', 1)
                               .arg(m_spine.sensorLengthMm, 0, 'f', 1);
    }
    if (m_truth)
        for (const storage::EdfChannelSpec &s : truthChannels())
            specs.push_back(s);
    return specs;
}

int SessionRecorder::channel(const char *label) const
{
    const QString wanted = QLatin1String(label);
    const std::vector<storage::EdfChannelSpec> specs = channelSpecs();
    for (std::size_t i = 0; i < specs.size(); ++i)
        if (specs[i].label == wanted)
            return int(i);
    return -1;
}

bool SessionRecorder::start(const RecordingRequest &request, QString *error)
{
    auto edf = std::make_unique<storage::EdfRecorder>();
    m_emgCount = request.emgChannels;
    m_truth = request.groundTruth;
    m_spine = request.spine;
    m_spineSource = request.spineSource;
    m_strain = request.strain;
    storage::EdfRecorderOptions options;
    options.syncToDisk = request.syncToDisk;
    options.silentChannelLagS = request.silentChannelLagS;
    if (!edf->open(request.path, channelSpecs(), request.info, options)) {
        if (error)
            *error = edf->errorString();
        return false;
    }
    m_edf = std::move(edf);
    m_path = request.path;
    m_originUs = request.startUs;
    // A session records many files (one per trial scenario run): each starts its own grid at 0.
    m_failed = false;
    m_error.clear();
    m_newestHostUs = m_newestAuxUs = -1;
    m_sks.clear();
    m_status.clear();
    m_sksRead = m_statusRead = 0;
    m_heldSks = {};
    m_heldStatus = {};
    m_fastIndex = m_slowIndex = 0;
    m_emgChannel = -1;
    m_liftStartUs.clear();
    m_openLift = -1;
    m_fastChannels.clear();
    m_slowChannels.clear();
    for (const char *label : kFastLabels)
        m_fastChannels.push_back(channel(label));
    for (const char *label : kSlowLabels)
        m_slowChannels.push_back(channel(label));
    if (request.emgChannels > 0)
        m_emgChannel = channel("EMG 1");
    const std::vector<storage::EdfChannelSpec> truth = truthChannels();
    for (std::size_t i = 0; i < m_truthChannels.size(); ++i) {
        m_truthChannels[i] = m_truth ? channel(truth[i].label.toLatin1().constData()) : -1;
        m_truthPending[i].clear();
    }
    m_hostDroppedSeen = m_host.dropped();
    m_auxDroppedSeen = m_aux ? m_aux->dropped() : 0;
    annotate(m_originUs, 0, QStringLiteral("recording start"));
    // EDFlib keeps 40 bytes of an annotation: three short ones (the channels' headers say it too).
    annotate(m_originUs, 0,
             QStringLiteral("sensor h %1 mm, L %2 mm")
                 .arg(m_spine.sensorHeightMm, 0, 'f', 1)
                 .arg(m_spine.sensorLengthMm, 0, 'f', 1));
    annotate(m_originUs, 0,
             QStringLiteral("h from: %1")
                 .arg(m_spineSource.isEmpty() ? QStringLiteral("not given") : m_spineSource));
    annotate(m_originUs, 0, annotationText(m_strain));
    for (const QString &text : parameterAnnotations(request.controller))
        annotate(m_originUs, 0, text);
    for (const QString &text : request.startAnnotations)
        annotate(m_originUs, 0, text);
    return true;
}

void SessionRecorder::annotate(TimeUs timeUs, double durationS, const QString &text)
{
    if (!m_edf || m_failed)
        return;
    const double onsetS = double(std::max<TimeUs>(0, timeUs - m_originUs)) * 1e-6;
    if (!m_edf->annotate(onsetS, durationS, text)) {
        m_failed = true;
        m_error = m_edf->errorString();
    }
}

void SessionRecorder::mark(TimeUs timeUs, const QString &text)
{
    const QMutexLocker lock(&m_marksMutex);
    m_marks.emplace_back(timeUs, text);
}

void SessionRecorder::handleHost(const HostRecord &r)
{
    ++m_hostRecords;
    if (r.timeUs < m_originUs && r.kind != HostRecord::Kind::Transition)
        return; // from before the recording started
    switch (r.kind) {
    case HostRecord::Kind::Sks:
        m_sks.push_back(r);
        m_newestHostUs = std::max(m_newestHostUs, r.timeUs);
        break;
    case HostRecord::Kind::Status:
        m_status.push_back(r);
        m_newestHostUs = std::max(m_newestHostUs, r.timeUs);
        break;
    case HostRecord::Kind::Transition: {
        const control::StateTransition &t = r.transition;
        if (t.timeUs < m_originUs)
            break;
        if (control::isAssistActive(t.to) && t.from == ControllerState::Disarmed)
            annotate(t.timeUs, 0, QStringLiteral("assist on"));
        if (t.to == ControllerState::Fault || t.to == ControllerState::EStop)
            annotate(t.timeUs, 0, QStringLiteral("fault %1").arg(QLatin1String(control::toString(t.fault))));
        if (control::isAssistActive(t.from) && !control::isAssistActive(t.to))
            annotate(t.timeUs, 0, QStringLiteral("assist off"));
        break;
    }
    case HostRecord::Kind::HostStall:
        annotate(r.timeUs, r.v[0] / 1000.0, QStringLiteral("host stall %1 ms").arg(r.v[0], 0, 'f', 0));
        break;
    case HostRecord::Kind::Gap: break;
    }
}

void SessionRecorder::handleAux(const AuxRecord &r)
{
    ++m_auxRecords;
    if (r.timeUs < m_originUs)
        return;
    switch (r.kind) {
    case AuxRecord::Kind::Emg:
        m_newestAuxUs = std::max(m_newestAuxUs, r.timeUs);
        if (m_emgChannel >= 0 && m_edf && !m_failed) {
            m_emgMv.resize(r.emgV.size());
            for (std::size_t i = 0; i < r.emgV.size(); ++i)
                m_emgMv[i] = r.emgV[i] * 1000.0;
            if (!m_edf->append(m_emgChannel, m_emgMv.data(), m_emgMv.size())) {
                m_failed = true;
                m_error = m_edf->errorString();
            }
        }
        break;
    case AuxRecord::Kind::LiftStart:
        if (std::size_t(r.index) >= m_liftStartUs.size())
            m_liftStartUs.resize(std::size_t(r.index) + 1, r.timeUs);
        m_liftStartUs[std::size_t(r.index)] = r.timeUs;
        m_openLift = r.index;
        break;
    case AuxRecord::Kind::LiftEnd: {
        if (r.index == m_openLift)
            m_openLift = -1;
        const TimeUs start =
            std::size_t(r.index) < m_liftStartUs.size() ? m_liftStartUs[std::size_t(r.index)] : r.timeUs;
        // Simulation truth, named apart from a trial's "lift N" marks (a lift the runner counted),
        // so a reader of the file never takes one for the other.
        annotate(start, double(r.timeUs - start) * 1e-6, QStringLiteral("sim lift %1").arg(r.index + 1));
        break;
    }
    case AuxRecord::Kind::FaultInjected:
        annotate(r.timeUs, 0,
                 QStringLiteral("inject %1")
                     .arg(QString::fromLatin1(r.label.data(), qstrnlen(r.label.data(), r.label.size()))));
        break;
    case AuxRecord::Kind::Truth:
        if (!m_truth)
            break;
        for (std::size_t i = 0; i < m_truthPending.size(); ++i)
            m_truthPending[i].push_back(r.truth[i]);
        if (m_truthPending[0].size() >= 100)
            flushTruth();
        break;
    }
}

void SessionRecorder::flushTruth()
{
    for (std::size_t i = 0; i < m_truthPending.size(); ++i) {
        std::vector<double> &pending = m_truthPending[i];
        if (m_truthChannels[i] >= 0 && m_edf && !m_failed && !pending.empty() &&
            !m_edf->append(m_truthChannels[i], pending.data(), pending.size())) {
            m_failed = true;
            m_error = m_edf->errorString();
        }
        pending.clear();
    }
}

void SessionRecorder::checkDrops()
{
    const std::uint64_t host = m_host.dropped();
    if (host != m_hostDroppedSeen) {
        annotate(std::max(m_originUs, m_newestHostUs), 0,
                 QStringLiteral("gap: %1 host samples lost").arg(host - m_hostDroppedSeen));
        m_hostDroppedSeen = host;
    }
    if (m_aux && m_aux->dropped() != m_auxDroppedSeen) {
        annotate(std::max(m_originUs, m_newestHostUs), 0,
                 QStringLiteral("gap: %1 ms of EMG lost").arg(m_aux->dropped() - m_auxDroppedSeen));
        m_auxDroppedSeen = m_aux->dropped();
    }
}

void SessionRecorder::writeGrid(TimeUs upToUs)
{
    if (!m_edf || m_failed)
        return;
    const auto fill = [&](std::vector<HostRecord> &records, std::size_t &read, std::array<double, 5> &held,
                          std::int64_t &index, TimeUs period, const std::vector<int> &channels) {
        const std::int64_t first = index;
        std::vector<std::vector<double>> columns(channels.size());
        for (; m_originUs + index * period <= upToUs; ++index) {
            const TimeUs g = m_originUs + index * period;
            while (read < records.size() && records[read].timeUs <= g)
                held = records[read++].v;
            for (std::size_t c = 0; c < channels.size(); ++c)
                columns[c].push_back(held[c]);
        }
        if (index == first)
            return;
        for (std::size_t c = 0; c < channels.size() && !m_failed; ++c)
            if (channels[c] >= 0 && !m_edf->append(channels[c], columns[c].data(), columns[c].size())) {
                m_failed = true;
                m_error = m_edf->errorString();
            }
        if (read > 4096) { // keep memory bounded over long sessions
            records.erase(records.begin(), records.begin() + std::ptrdiff_t(read));
            read = 0;
        }
    };
    fill(m_sks, m_sksRead, m_heldSks, m_fastIndex, kFastPeriodUs, m_fastChannels);
    fill(m_status, m_statusRead, m_heldStatus, m_slowIndex, kSlowPeriodUs, m_slowChannels);
}

void SessionRecorder::drain(TimeUs notBeforeUs)
{
    m_host.consume([this](const HostRecord &r) { handleHost(r); });
    if (m_aux)
        m_aux->consume([this](const AuxRecord &r) { handleAux(r); });
    flushTruth();
    std::vector<std::pair<TimeUs, QString>> marks;
    {
        const QMutexLocker lock(&m_marksMutex);
        marks.swap(m_marks);
    }
    for (const auto &[t, text] : marks)
        annotate(t, 0, text);
    checkDrops();
    TimeUs upTo = m_newestHostUs - kSettleUs;
    if (m_emgChannel >= 0 && m_newestAuxUs >= 0)
        upTo = std::min(upTo, m_newestAuxUs); // keep the host grid beside the EMG
    writeGrid(std::max(upTo, notBeforeUs));
}

bool SessionRecorder::finish(TimeUs endUs, QString *error)
{
    m_host.consume([this](const HostRecord &r) { handleHost(r); });
    if (m_aux)
        m_aux->consume([this](const AuxRecord &r) { handleAux(r); });
    drain(endUs);
    // Up to the first grid point at or after the stop, so that every sample received by then is
    // in the file: a trial stops a run's recording right after the strain sample that ended its
    // last lift and marks the lift on that sample, which may lie between the last grid point
    // before the stop and the next one.
    writeGrid(endUs + kFastPeriodUs - 1);
    bool ok = !m_failed;
    if (m_edf) {
        // A trial stops a run's recording as the strain of its last lift falls under the lower
        // threshold, before the simulated movement ends: that lift is still in the file.
        if (m_openLift >= 0 && std::size_t(m_openLift) < m_liftStartUs.size()) {
            const TimeUs start = m_liftStartUs[std::size_t(m_openLift)];
            annotate(start, double(std::max<TimeUs>(0, endUs - start)) * 1e-6,
                     QStringLiteral("sim lift %1 (recording ended first)").arg(m_openLift + 1));
        }
        annotate(endUs, 0, QStringLiteral("recording end"));
        if (!m_edf->close() && ok) {
            ok = false;
            m_error = m_edf->errorString();
        }
        m_edf.reset();
    }
    if (!ok && error)
        *error = m_error;
    return ok;
}

RecordingStats SessionRecorder::stats() const
{
    RecordingStats s;
    s.hostRecords = m_hostRecords;
    s.auxRecords = m_auxRecords;
    s.hostDropped = m_host.dropped();
    s.auxDropped = m_aux ? m_aux->dropped() : 0;
    s.secondsWritten = m_edf ? m_edf->secondsWritten() : 0.0;
    return s;
}

} // namespace sare::runtime
