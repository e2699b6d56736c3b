#include "devices/runtime/RecordingSetup.h"

namespace sare::runtime {

QString annotationText(const StrainCalibration &c)
{
    return QStringLiteral("strain: %1, %2 kPa, %3 kPa/%")
        .arg(c.model)
        .arg(c.baselinePressureKpa, 0, 'f', 0)
        .arg(c.sensitivityKpaPerPct, 0, 'f', 2);
}

storage::StoredSensorSetup storedSensorSetup(const RecordingSetup &setup)
{
    storage::StoredSensorSetup s;
    s.sensorHeightMm = setup.spine.sensorHeightMm;
    s.sensorLengthMm = setup.spine.sensorLengthMm;
    s.geometrySource = setup.spineSource;
    s.strainModel = setup.strain.model;
    s.strainBaselineKpa = setup.strain.baselinePressureKpa;
    s.strainSensitivityKpaPerPct = setup.strain.sensitivityKpaPerPct;
    return s;
}

} // namespace sare::runtime
