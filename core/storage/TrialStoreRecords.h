#pragma once
// Rows of the studio database's trial tables (schema v3-v6, docs/trials.md):
// a session of subjects' trials, each trial's scenario runs with their counted
// lifts, the files written for them, and the session's results. Plain values
// with scenario names as text, so core/storage does not depend on core/trial.

#include <QByteArray>
#include <QDateTime>
#include <QString>
#include <QStringList>

#include <optional>
#include <vector>

namespace sare::storage {

enum class TrialState { Running, Complete, Interrupted, Aborted };
QString trialStateName(TrialState state); // "running", "complete", ...
std::optional<TrialState> parseTrialState(const QString &name);

enum class ScenarioRunState { Running, Done, Repeated, Invalid, Interrupted };
QString scenarioRunStateName(ScenarioRunState state); // "running", "done", ...
std::optional<ScenarioRunState> parseScenarioRunState(const QString &name);

enum class TrialFileKind { Edf, LabChart, Csv, FrameLog };
QString trialFileKindName(TrialFileKind kind); // "edf", "labchart", "csv", "frame-log"
std::optional<TrialFileKind> parseTrialFileKind(const QString &name);

struct TrialSessionRecord {
    qint64 id = 0; // 0 until stored
    QDateTime startedUtc;
    QString operatorName;
    QString kind = QStringLiteral("simulated"); // or "hardware"
    QString protocolName;
    QByteArray protocolJson; // the protocol file as run, so a resume runs the same one
    QString subjects;        // as asked for, e.g. "1-3"
    qint64 seed = 1;
    bool skipRelaxation = false;
    QString outDir;
    QString notes;
};

struct StoredTrial {
    qint64 id = 0;
    qint64 sessionId = 0;
    std::optional<qint64> workerId;
    QString subject; // pseudonymous code
    int subjectNumber = 1;
    QStringList order; // scenario names in the subject's order
    TrialState state = TrialState::Running;
    qint64 ownerPid = 0; // the process writing it while Running
    QString ownerHost;
    QDateTime startedUtc;
    std::optional<QDateTime> endedUtc;
    QString note;
    // (v6) What the trial ran with: the stored parameter set the controller held, the audit
    // trail's head seq at the start (the applied state, named by the hash chain) and who ran it.
    // None / empty: not known (an anonymous subject, a row from before v6), stored as NULL.
    std::optional<qint64> parameterSetId;
    std::optional<qint64> auditSeq;
    QString operatorName;
};

struct StoredLift {
    int index = 0;
    double startS = 0.0; // recording time
    double endS = 0.0;
    double peakStrainPct = 0.0;
    bool valid = true;
    QString invalidReason;
};

struct StoredScenarioRun {
    qint64 id = 0;
    qint64 trialId = 0;
    int position = 0; // in the subject's order
    QString scenario;
    int attempt = 1;
    QString recording;
    ScenarioRunState state = ScenarioRunState::Running;
    QDateTime startedUtc;
    std::optional<QDateTime> endedUtc;
    std::vector<StoredLift> lifts;
    int validLifts = 0;
    QString note;
};

// What a suit recording was made with (schema v5), as its EDF+ header says: the sensor
// geometry curvature and lumbar flexion were computed with, who measured it, and the
// controller's strain(pressure). Each part is none (empty text) when not known (a file of the
// lab's, a row from before v5) and is then stored as NULL, never as 0.
struct StoredSensorSetup {
    std::optional<double> sensorHeightMm; // h
    std::optional<double> sensorLengthMm; // L
    QString geometrySource;               // "fitting of W-017", "simulated subject model", ...
    QString strainModel;                  // "linear"
    std::optional<double> strainBaselineKpa;
    std::optional<double> strainSensitivityKpaPerPct;
    bool operator==(const StoredSensorSetup &) const = default;
    bool isKnown() const { return *this != StoredSensorSetup{}; }
};

struct StoredFile {
    qint64 id = 0;
    qint64 trialId = 0;
    std::optional<qint64> scenarioRunId; // none: the trial's baseline or a trial-wide file
    QString path;
    TrialFileKind kind = TrialFileKind::Edf;
    std::optional<qint64> sizeBytes; // none while being written
    QString sha256;                  // hex; empty while being written
    QDateTime registeredUtc;
    StoredSensorSetup sensor; // a suit recording's; unknown for the lab's files
};

struct StoredResult {
    qint64 id = 0;
    qint64 sessionId = 0;
    QDateTime computedUtc;
    int formatVersion = 1;
    QByteArray json; // the TrialResult as core/report's toJson wrote it
    int subjects = 0;
    // The headline: group mean E (paper eq. 9); none without a group.
    std::optional<double> peakLoaded, peakUnloaded, iemgLoaded, iemgUnloaded;
};

// An external EMG file attached to a scenario run (schema v4): suit recording
// time = the file's time + offsetS. The newest row of a run is the one in force.
struct StoredEmgAttachment {
    qint64 id = 0;
    qint64 scenarioRunId = 0;
    qint64 fileId = 0; // the external file's row in files
    QString channel;   // its EMG channel as the operator mapped it
    double offsetS = 0.0;
    QString alignment = QStringLiteral("offset"); // or "annotation:<label>"
    QString operatorName;
    QDateTime attachedUtc;
};

// The lifts column: a JSON array of {index, start_s, end_s, peak_strain_pct, valid, invalid_reason}.
QByteArray liftsToJson(const std::vector<StoredLift> &lifts);
std::vector<StoredLift> liftsFromJson(const QByteArray &json);

} // namespace sare::storage
