#pragma once
// Records a closed-loop run: the suit's EMG (10 kHz) as the suit steps, and what
// the host saw (SKS pressure, strain, curvature, flexion, controller state at
// 500 Hz; stroke, thrust, line pressure at 200 Hz) resampled onto each
// channel's grid by simulated time (sample and hold), into an EDF+ file
// (storage::EdfRecorder, channels of storage::suitRecordingChannels) with
// annotations for the scenario, each lift, assist on/off, injected and detected
// faults. Without a path it records nothing but still keeps the EMG summary.
// Lives on the suit's thread (it is the suit's observer).

#include "core/control/ControllerState.h"
#include "core/storage/EdfRecorder.h"
#include "devices/sim/ControlLoopHost.h"
#include "devices/sim/SimulatedSuit.h"

#include <QString>
#include <memory>
#include <vector>

namespace sare::sim {

struct EmgSummary {
    double iemgVs = 0.0;         // ∫|EMG| dt over the run (V·s)
    double peakRmsV = 0.0;       // largest 50 ms RMS window
    double meanActivation = 0.0; // the subject's LES activation, time average
    double peakActivation = 0.0;
    double meanLesForceN = 0.0; // LES force still demanded, time average
    double peakAssistForceN = 0.0;
    double meanAssistForceN = 0.0;
};

class ClosedLoopRecorder : public SuitObserver {
public:
    ClosedLoopRecorder(HostSignalQueue &queue, double emgRateHz);
    ~ClosedLoopRecorder() override;

    // Opens the EDF+ file (refuses to overwrite). Returns false with errorString().
    bool open(const QString &path, const QString &subjectCode, const QString &scenario);
    void annotate(control::TimeUs timeUs, double durationS, const QString &text);
    // Host transitions (assist on/off and faults become annotations).
    void addTransitions(const std::vector<control::StateTransition> &transitions);
    // Writes what remains up to endUs and closes the file.
    bool finish(control::TimeUs endUs);
    QString errorString() const { return m_error; }
    QString path() const { return m_path; }

    void onStep(const SuitStep &step) override;
    void onFaultInjected(const ScheduledFault &fault, control::TimeUs timeUs) override;
    void onLiftStarted(int index, control::TimeUs timeUs) override;
    void onLiftEnded(int index, control::TimeUs timeUs) override;

    EmgSummary emgSummary() const;
    int liftsCompleted() const { return m_liftsEnded; }
    // Injection times as the suit applied them (fault, clock time of the step).
    const std::vector<std::pair<ScheduledFault, control::TimeUs>> &injected() const { return m_injected; }
    // Per injection: simulated time from which the actuator held to the end of the run (-1: never).
    control::TimeUs actuatorHeldSinceUs(std::size_t injection) const;

private:
    void pumpHost(control::TimeUs upToUs);
    void appendGrid(control::TimeUs upToUs);

    HostSignalQueue &m_queue;
    double m_emgRateHz;
    std::unique_ptr<storage::EdfRecorder> m_recorder;
    QString m_path;
    QString m_error;
    bool m_failed = false;

    std::vector<HostSksRecord> m_sks;
    std::vector<HostStatusRecord> m_status;
    std::size_t m_sksRead = 0, m_statusRead = 0;
    HostSksRecord m_heldSks;
    HostStatusRecord m_heldStatus;
    control::TimeUs m_originUs = -1; // clock time of the first step: the file's zero
    control::TimeUs m_lastPumpUs = -1;
    std::int64_t m_fastIndex = 0; // next 500 Hz grid sample
    std::int64_t m_slowIndex = 0; // next 200 Hz grid sample
    std::vector<double> m_fastBlock[5];
    std::vector<double> m_slowBlock[3];
    std::vector<double> m_emgMv;

    // Summary.
    double m_iemg = 0.0;
    double m_windowSquares = 0.0;
    int m_windowCount = 0;
    double m_peakRms = 0.0;
    double m_activationSum = 0.0, m_lesSum = 0.0, m_assistSum = 0.0;
    double m_peakActivation = 0.0, m_peakAssist = 0.0;
    std::int64_t m_steps = 0;

    std::vector<control::TimeUs> m_liftStartUs;
    int m_liftsEnded = 0;
    std::vector<std::pair<ScheduledFault, control::TimeUs>> m_injected;
    std::vector<control::TimeUs> m_heldSinceUs;
};

} // namespace sare::sim
