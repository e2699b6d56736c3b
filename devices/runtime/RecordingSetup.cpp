#include "devices/runtime/RecordingSetup.h"

#include "core/control/ControllerParameters.h"

#include <QLocale>

namespace sare::runtime {

QString annotationText(const StrainCalibration &c)
{
    return QStringLiteral("strain: %1, %2 kPa, %3 kPa/%")
        .arg(c.model)
        .arg(c.baselinePressureKpa, 0, 'f', 0)
        .arg(c.sensitivityKpaPerPct, 0, 'f', 2);
}

QString parameterAnnotation(const QString &key, double value)
{
    return QStringLiteral("param %1=%2")
        .arg(key, QString::number(value, 'g', QLocale::FloatingPointShortest));
}

QStringList parameterAnnotations(const control::ControllerSettings &settings)
{
    QStringList out;
    const control::ParameterValues values = control::ControllerParameters::fromSettings(settings);
    for (const QString &key : control::ControllerParameters::settingKeys())
        out << parameterAnnotation(key, values.value(key));
    return out;
}

QStringList parameterChangeAnnotations(const control::ControllerSettings &before,
                                       const control::ControllerSettings &after)
{
    QStringList out;
    const control::ParameterValues a = control::ControllerParameters::fromSettings(before);
    const control::ParameterValues b = control::ControllerParameters::fromSettings(after);
    for (const QString &key : control::ControllerParameters::settingKeys())
        if (a.value(key) != b.value(key))
            out << parameterAnnotation(key, b.value(key));
    return out;
}

bool parseParameterAnnotation(const QString &text, QString *key, double *value)
{
    if (!text.startsWith(QLatin1String("param ")))
        return false;
    const qsizetype eq = text.indexOf(QLatin1Char('='));
    if (eq < 7)
        return false;
    bool ok = false;
    const double v = text.mid(eq + 1).toDouble(&ok);
    if (!ok)
        return false;
    *key = text.mid(6, eq - 6);
    *value = v;
    return true;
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
