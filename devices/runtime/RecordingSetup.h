#pragma once
// What every recording of a suit session states it was made with (docs/architecture.md,
// "Recording"): the sensor geometry curvature and lumbar flexion were computed with, who
// measured it, and the controller's strain calibration. The EDF+ header and its first
// annotations (SessionRecorder) and the recording's row in the studio database
// (storage::StoredSensorSetup, written by the trial service) both come from it, so the two
// cannot disagree.

#include "core/control/ControllerSettings.h"
#include "core/control/StrainFunction.h"
#include "core/model/SpineCurvature.h"
#include "core/storage/TrialStoreRecords.h"

#include <QString>
#include <QStringList>

namespace sare::runtime {

// strain(pressure) as recordings state it. Every session's controller uses the paper's linear
// calibration (ControlLoop builds its AssistController with control::linearStrain()'s defaults;
// a fitted cubic does not reach the controller yet), so that is the only one there is.
struct StrainCalibration {
    QString model = QStringLiteral("linear");
    double baselinePressureKpa = control::kDefaultBaselinePressureKpa;
    double sensitivityKpaPerPct = control::kDefaultSensitivityKpaPerPct;
};

// "strain: linear, 300 kPa, 4.50 kPa/%" (EDFlib keeps 40 bytes of an annotation).
QString annotationText(const StrainCalibration &calibration);

// "param activation_pressure_kpa=280": what a recording carries per controller parameter at its
// zero and per change applied while recording, so `sare replay` knows what it ran with (EDFlib
// keeps 40 bytes of an annotation; the longest is 36). Values in their shortest exact form.
QString parameterAnnotation(const QString &key, double value);
QStringList parameterAnnotations(const control::ControllerSettings &settings);
// The annotations for the fields that differ between two settings.
QStringList parameterChangeAnnotations(const control::ControllerSettings &before,
                                       const control::ControllerSettings &after);
// Key and value of such an annotation; false for any other text.
bool parseParameterAnnotation(const QString &text, QString *key, double *value);

struct RecordingSetup {
    model::SpineCurvatureParameters spine;
    QString spineSource; // "default, not measured", "simulated subject model", ...
    StrainCalibration strain;
};

// The studio database's row of a recording made with this setup.
storage::StoredSensorSetup storedSensorSetup(const RecordingSetup &setup);

} // namespace sare::runtime
