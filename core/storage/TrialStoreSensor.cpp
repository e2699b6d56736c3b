#include "core/storage/TrialStoreSensor.h"

#include <QVariant>

#include <cmath>

namespace sare::storage::sensorcolumns {

namespace {

const QVariant kNullReal{QMetaType(QMetaType::Double)};
const QVariant kNullText{QMetaType(QMetaType::QString)};

QVariant real(const std::optional<double> &v, bool positive)
{
    if (!v || !std::isfinite(*v) || (positive && *v <= 0.0))
        return kNullReal;
    return *v;
}

QVariant text(const QString &v)
{
    return v.trimmed().isEmpty() ? kNullText : QVariant(v);
}

std::optional<double> realAt(const QSqlQuery &q, int i)
{
    return q.value(i).isNull() ? std::nullopt : std::optional(q.value(i).toDouble());
}

} // namespace

QString names()
{
    return QStringLiteral("sensor_height_mm, sensor_length_mm, geometry_source, strain_model, "
                          "strain_baseline_kpa, strain_sensitivity_kpa_per_pct");
}

QVariantList values(const StoredSensorSetup &s)
{
    return {real(s.sensorHeightMm, true),     real(s.sensorLengthMm, true),
            text(s.geometrySource),           text(s.strainModel),
            real(s.strainBaselineKpa, false), real(s.strainSensitivityKpaPerPct, true)};
}

StoredSensorSetup read(const QSqlQuery &q, int first)
{
    StoredSensorSetup s;
    s.sensorHeightMm = realAt(q, first);
    s.sensorLengthMm = realAt(q, first + 1);
    s.geometrySource = q.value(first + 2).toString();
    s.strainModel = q.value(first + 3).toString();
    s.strainBaselineKpa = realAt(q, first + 4);
    s.strainSensitivityKpaPerPct = realAt(q, first + 5);
    return s;
}

} // namespace sare::storage::sensorcolumns
