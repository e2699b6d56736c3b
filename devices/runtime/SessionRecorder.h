#pragma once
// Recording as a service (docs/architecture.md, "Recording"): turns the
// control thread's recorder ring (and, for a simulated suit, its EMG and event
// ring) into an EDF+ file through storage::EdfRecorder, with the annotation
// journal that `sare recover` merges after a crash. Runs on the session's
// writer thread: drain() is called there periodically and never blocks the
// producers. Host signals are resampled onto each channel's grid by time
// (sample and hold); channels are looked up by label, not index. Ring losses
// become "gap" annotations with their count: nothing is lost silently.

#include "core/model/SpineCurvature.h"
#include "core/storage/EdfRecorder.h"
#include "devices/runtime/RecordingSetup.h"
#include "devices/runtime/SessionRecords.h"
#include "devices/runtime/SpscQueue.h"

#include <QMutex>
#include <QString>
#include <QStringList>
#include <memory>
#include <vector>

namespace sare::runtime {

struct RecordingRequest {
    QString path;
    storage::EdfRecordingInfo info;
    int emgChannels = 0;      // 1 when a simulated suit feeds EMG through the aux ring
    bool groundTruth = false; // a simulated suit also feeds MSAM/LES force truth (truthChannels())
    bool syncToDisk = true;   // fdatasync per data record (off for fast simulated runs)
    // A channel this far behind is taken as silent and padded (EdfRecorderOptions); a lockstep
    // run, whose streams arrive in bursts, sets it high.
    double silentChannelLagS = 1.0;
    control::TimeUs startUs = 0; // session time of the file's zero
    // What curvature and lumbar flexion were computed with, written into the file (channel
    // transducer fields and the first annotation) so a reader knows which height was used.
    model::SpineCurvatureParameters spine;
    QString spineSource;
    StrainCalibration strain; // the controller's, in the third annotation
    // The controller's parameters as the file starts: one "param key=value" annotation each.
    control::ControllerSettings controller;
    // More annotations at the file's zero, after those: the studio database's audit trail head
    // when a trial records with one (storage::auditHeadAnnotations, docs/architecture.md "Audit trail").
    QStringList startAnnotations;
};

struct RecordingStats {
    qint64 hostRecords = 0;
    qint64 auxRecords = 0;
    std::uint64_t hostDropped = 0; // ring full: counted and annotated
    std::uint64_t auxDropped = 0;
    int annotations = 0;
    double secondsWritten = 0.0;
};

// The simulator's ground truth at 1 kHz, so efficiency can be audited from a file
// (DESIGN §7): MSAM force on the back and what it could give released at that posture, LES
// force still demanded, the LES force the same
// posture would demand without the suit, and the passive tissues' moment.
std::vector<storage::EdfChannelSpec> truthChannels();

class SessionRecorder {
public:
    SessionRecorder(SpscQueue<HostRecord> &host, SpscQueue<AuxRecord> *aux);
    ~SessionRecorder();

    // Writer thread.
    bool start(const RecordingRequest &request, QString *error);
    // Right after start: records the writer drained while idle that may belong to this file (those
    // at or after its zero) or hold a channel's value at it; taken as if they came from the rings.
    template <typename HostRange, typename AuxRange> void replay(const HostRange &host, const AuxRange &aux)
    {
        for (const HostRecord &r : host)
            handleHost(r);
        for (const AuxRecord &r : aux)
            handleAux(r);
    }
    // Writes what the rings hold; host data up to the newest record minus a settling lag,
    // or up to notBeforeUs when nothing arrives (a silent bus still advances the file).
    void drain(control::TimeUs notBeforeUs);
    // Drains everything and closes the file, its grid up to the first point at or after endUs
    // (every sample received by then is in it); false with *error when any write failed.
    bool finish(control::TimeUs endUs, QString *error);
    bool isRecording() const { return bool(m_edf); }
    QString path() const { return m_path; }
    RecordingStats stats() const;

    // Any thread: an operator mark at session time timeUs.
    void mark(control::TimeUs timeUs, const QString &text);

private:
    void handleHost(const HostRecord &r);
    void handleAux(const AuxRecord &r);
    void writeGrid(control::TimeUs upToUs);
    void annotate(control::TimeUs timeUs, double durationS, const QString &text);
    void checkDrops();
    int channel(const char *label) const;
    std::vector<storage::EdfChannelSpec> channelSpecs() const;
    void flushTruth();

    SpscQueue<HostRecord> &m_host;
    SpscQueue<AuxRecord> *m_aux;
    std::unique_ptr<storage::EdfRecorder> m_edf;
    QString m_path;
    QString m_error;
    bool m_failed = false;
    control::TimeUs m_originUs = 0;
    control::TimeUs m_newestHostUs = -1;
    control::TimeUs m_newestAuxUs = -1; // EMG: host channels never run ahead of it

    std::vector<HostRecord> m_sks, m_status; // received, not yet on the grid
    std::size_t m_sksRead = 0, m_statusRead = 0;
    std::array<double, 5> m_heldSks{};
    std::array<double, 5> m_heldStatus{};
    std::int64_t m_fastIndex = 0, m_slowIndex = 0;
    std::vector<int> m_fastChannels, m_slowChannels;
    int m_emgChannel = -1;
    int m_emgCount = 0;
    std::vector<double> m_block, m_emgMv;
    bool m_truth = false;
    model::SpineCurvatureParameters m_spine;
    QString m_spineSource;
    StrainCalibration m_strain;
    std::array<int, 5> m_truthChannels{-1, -1, -1, -1, -1};
    std::array<std::vector<double>, 5> m_truthPending;
    std::vector<control::TimeUs> m_liftStartUs;
    int m_openLift = -1; // the simulated lift begun in this file and not yet ended; -1: none

    std::uint64_t m_hostDroppedSeen = 0, m_auxDroppedSeen = 0;
    qint64 m_hostRecords = 0, m_auxRecords = 0;

    mutable QMutex m_marksMutex; // operator marks come from the GUI/CLI thread
    std::vector<std::pair<control::TimeUs, QString>> m_marks;
};

} // namespace sare::runtime
