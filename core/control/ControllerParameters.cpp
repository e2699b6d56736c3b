#include "core/control/ControllerParameters.h"

#include "core/control/SettingsFields.h"
#include "resources/ResourcePaths.h"

#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QJsonParseError>
#include <QSet>
#include <cmath>

namespace sare::control {

namespace {

[[noreturn]] void fail(const QString &source, const QString &what)
{
    throw ParameterError(QStringLiteral("%1: %2").arg(source, what));
}

QString requiredString(const QJsonObject &entry, const QString &field, const QString &where)
{
    const QJsonValue v = entry.value(field);
    if (!v.isString() || v.toString().trimmed().isEmpty())
        throw ParameterError(
            QStringLiteral("%1: field '%2' is missing or not a non-empty string").arg(where, field));
    return v.toString();
}

double requiredNumber(const QJsonObject &entry, const QString &field, const QString &where)
{
    const QJsonValue v = entry.value(field);
    if (!v.isDouble())
        throw ParameterError(QStringLiteral("%1: field '%2' is missing or not a number").arg(where, field));
    return v.toDouble();
}

ParameterInfo parseEntry(const QJsonObject &entry, const QString &where)
{
    ParameterInfo info;
    info.key = requiredString(entry, QStringLiteral("key"), where);
    const QString at = QStringLiteral("%1 (%2)").arg(where, info.key);
    info.name = requiredString(entry, QStringLiteral("name"), at);
    const QString type = requiredString(entry, QStringLiteral("type"), at);
    if (type == QLatin1String("double"))
        info.type = ParameterType::Double;
    else if (type == QLatin1String("int"))
        info.type = ParameterType::Integer;
    else
        throw ParameterError(
            QStringLiteral("%1: field 'type' is '%2', expected 'double' or 'int'").arg(at, type));
    if (!entry.value(QStringLiteral("unit")).isString())
        throw ParameterError(QStringLiteral("%1: field 'unit' is missing or not a string").arg(at));
    info.unit = entry.value(QStringLiteral("unit")).toString();
    info.defaultValue = requiredNumber(entry, QStringLiteral("default"), at);
    info.minimum = requiredNumber(entry, QStringLiteral("min"), at);
    info.maximum = requiredNumber(entry, QStringLiteral("max"), at);
    info.description = requiredString(entry, QStringLiteral("description"), at);
    const QJsonValue disarmed = entry.value(QStringLiteral("requiresDisarmed"));
    if (!disarmed.isBool())
        throw ParameterError(
            QStringLiteral("%1: field 'requiresDisarmed' is missing or not true/false").arg(at));
    info.requiresDisarmed = disarmed.toBool();
    const QString role = requiredString(entry, QStringLiteral("role"), at);
    const auto parsedRole = parseParameterRole(role);
    if (!parsedRole)
        throw ParameterError(
            QStringLiteral("%1: field 'role' is '%2', expected operator, clinician or engineer")
                .arg(at, role));
    info.role = *parsedRole;

    if (!(info.minimum < info.maximum))
        throw ParameterError(QStringLiteral("%1: min %2 is not below max %3")
                                 .arg(at, formatNumber(info.minimum), formatNumber(info.maximum)));
    if (info.defaultValue < info.minimum || info.defaultValue > info.maximum)
        throw ParameterError(QStringLiteral("%1: default %2 is outside [%3, %4]")
                                 .arg(at, formatNumber(info.defaultValue), formatNumber(info.minimum),
                                      formatNumber(info.maximum)));
    if (info.type == ParameterType::Integer &&
        (std::trunc(info.defaultValue) != info.defaultValue || std::trunc(info.minimum) != info.minimum ||
         std::trunc(info.maximum) != info.maximum))
        throw ParameterError(QStringLiteral("%1: an int parameter needs whole default, min and max").arg(at));
    return info;
}

} // namespace

const char *toString(ParameterRole role)
{
    switch (role) {
    case ParameterRole::Operator: return "operator";
    case ParameterRole::Clinician: return "clinician";
    case ParameterRole::Engineer: return "engineer";
    }
    return "unknown";
}

std::optional<ParameterRole> parseParameterRole(const QString &text)
{
    if (text == QLatin1String("operator"))
        return ParameterRole::Operator;
    if (text == QLatin1String("clinician"))
        return ParameterRole::Clinician;
    if (text == QLatin1String("engineer"))
        return ParameterRole::Engineer;
    return std::nullopt;
}

QString formatNumber(double value)
{
    return QString::number(value, 'g', 12);
}

ControllerParameters ControllerParameters::loadBuiltIn()
{
    const QString path = resources::controllerParametersPath();
    const QByteArray json = resources::readResource(path);
    if (json.isEmpty())
        fail(path, QStringLiteral("resource is missing or empty"));
    return fromJson(json, path);
}

ControllerParameters ControllerParameters::fromJson(const QByteArray &json, const QString &sourceName)
{
    QJsonParseError error{};
    const QJsonDocument doc = QJsonDocument::fromJson(json, &error);
    if (error.error != QJsonParseError::NoError)
        fail(sourceName,
             QStringLiteral("invalid JSON at offset %1: %2").arg(error.offset).arg(error.errorString()));
    if (!doc.isObject() || !doc.object().value(QStringLiteral("parameters")).isArray())
        fail(sourceName, QStringLiteral("expected an object with a 'parameters' array"));

    ControllerParameters result;
    const QJsonArray entries = doc.object().value(QStringLiteral("parameters")).toArray();
    const QStringList known = settingKeys();
    QSet<QString> seen;
    for (qsizetype i = 0; i < entries.size(); ++i) {
        const QString where = QStringLiteral("%1: parameters[%2]").arg(sourceName).arg(i);
        if (!entries.at(i).isObject())
            throw ParameterError(QStringLiteral("%1: not an object").arg(where));
        ParameterInfo info = parseEntry(entries.at(i).toObject(), where);
        if (!known.contains(info.key))
            throw ParameterError(QStringLiteral("%1: unknown key '%2'").arg(where, info.key));
        if (seen.contains(info.key))
            throw ParameterError(QStringLiteral("%1: key '%2' is defined twice").arg(where, info.key));
        seen.insert(info.key);
        result.m_parameters.append(info);
    }
    for (const QString &key : known) {
        if (!seen.contains(key))
            fail(sourceName,
                 QStringLiteral("parameter '%1' is required by the controller but not defined").arg(key));
    }
    return result;
}

const ParameterInfo *ControllerParameters::find(const QString &key) const
{
    for (const ParameterInfo &info : m_parameters) {
        if (info.key == key)
            return &info;
    }
    return nullptr;
}

ParameterValues ControllerParameters::defaults() const
{
    ParameterValues values;
    for (const ParameterInfo &info : m_parameters)
        values.insert(info.key, info.defaultValue);
    return values;
}

QString ControllerParameters::formatValue(const QString &key, double value) const
{
    const ParameterInfo *info = find(key);
    if (!info || info->unit.isEmpty())
        return formatNumber(value);
    return QStringLiteral("%1 %2").arg(formatNumber(value), info->unit);
}

std::optional<QString> ControllerParameters::validateValue(const QString &key, double value) const
{
    const ParameterInfo *info = find(key);
    if (!info)
        return QStringLiteral("unknown parameter '%1'").arg(key);
    if (!std::isfinite(value))
        return QStringLiteral("%1: %2 is not a finite number").arg(key, formatNumber(value));
    if (info->type == ParameterType::Integer && std::trunc(value) != value)
        return QStringLiteral("%1: %2 is not a whole number").arg(key, formatNumber(value));
    if (value < info->minimum)
        return QStringLiteral("%1: %2 is below the minimum %3")
            .arg(key, formatNumber(value), formatValue(key, info->minimum));
    if (value > info->maximum)
        return QStringLiteral("%1: %2 is above the maximum %3")
            .arg(key, formatNumber(value), formatValue(key, info->maximum));
    return std::nullopt;
}

QStringList ControllerParameters::validate(const ParameterValues &values, const SubjectContext &subject) const
{
    QStringList errors;
    for (const ParameterInfo &info : m_parameters) {
        if (!values.contains(info.key))
            errors << QStringLiteral("%1: no value given").arg(info.key);
    }
    for (auto it = values.cbegin(); it != values.cend(); ++it) {
        if (const auto error = validateValue(it.key(), it.value()))
            errors << *error;
    }
    if (errors.isEmpty())
        errors << crossCheck(values, subject);
    return errors;
}

QStringList ControllerParameters::crossCheck(const ParameterValues &values,
                                             const SubjectContext &subject) const
{
    const auto v = [&values](const char *key) { return values.value(QLatin1String(key)); };
    const auto kpa = [](double x) { return QStringLiteral("%1 kPa").arg(formatNumber(x)); };
    QStringList errors;
    const double baseline = subject.baselinePressureKpa;
    const double activation = v("activation_pressure_kpa");
    const double hysteresis = v("activation_hysteresis_kpa");
    const double validMin = v("sensor_valid_min_kpa");
    const double validMax = v("sensor_valid_max_kpa");

    if (!std::isfinite(baseline) || baseline <= 0.0)
        errors << QStringLiteral("subject baseline pressure %1 is not a positive number")
                      .arg(formatNumber(baseline));
    if (!(activation < baseline))
        errors << QStringLiteral(
                      "activation_pressure_kpa: %1 must be below the subject's upright baseline %2")
                      .arg(formatNumber(activation), kpa(baseline));
    if (!(hysteresis > 0.0))
        errors
            << QStringLiteral("activation_hysteresis_kpa: %1 must be positive").arg(formatNumber(hysteresis));
    else if (activation < baseline && !(hysteresis < baseline - activation))
        errors << QStringLiteral(
                      "activation_hysteresis_kpa: %1 must be smaller than baseline - activation (%2), "
                      "else the upright subject never releases")
                      .arg(formatNumber(hysteresis), kpa(baseline - activation));
    if (!(v("max_stroke_mm") <= v("stroke_hardware_limit_mm")))
        errors << QStringLiteral(
                      "max_stroke_mm: %1 exceeds the hardware limit stroke_hardware_limit_mm %2 mm")
                      .arg(formatNumber(v("max_stroke_mm")), formatNumber(v("stroke_hardware_limit_mm")));
    if (!(validMin < validMax))
        errors << QStringLiteral("sensor_valid_min_kpa: %1 must be below sensor_valid_max_kpa %2")
                      .arg(formatNumber(validMin), kpa(validMax));
    if (!(activation > validMin && activation + hysteresis < validMax))
        errors << QStringLiteral(
                      "activation_pressure_kpa: %1 (release at %2) must lie inside the valid sensor "
                      "range %3 .. %4")
                      .arg(formatNumber(activation), kpa(activation + hysteresis), formatNumber(validMin),
                           kpa(validMax));
    if (!(baseline > validMin && baseline < validMax))
        errors << QStringLiteral("sensor_valid_min_kpa/sensor_valid_max_kpa: the subject's baseline %1 lies "
                                 "outside the valid sensor range %2 .. %3")
                      .arg(kpa(baseline), formatNumber(validMin), kpa(validMax));
    if (!(v("home_speed_mm_per_s") <= v("follow_speed_limit_mm_per_s")))
        errors << QStringLiteral(
                      "home_speed_mm_per_s: %1 must not exceed follow_speed_limit_mm_per_s %2 mm/s")
                      .arg(formatNumber(v("home_speed_mm_per_s")),
                           formatNumber(v("follow_speed_limit_mm_per_s")));
    if (!(v("home_tolerance_mm") < v("max_stroke_mm")))
        errors << QStringLiteral("home_tolerance_mm: %1 must be below max_stroke_mm %2 mm")
                      .arg(formatNumber(v("home_tolerance_mm")), formatNumber(v("max_stroke_mm")));
    return errors;
}

QStringList ControllerParameters::settingKeys()
{
    QStringList keys;
    for (const SettingField &b : settingFields())
        keys << QLatin1String(b.key);
    return keys;
}

ControllerSettings ControllerParameters::toSettings(const ParameterValues &values)
{
    ControllerSettings settings;
    for (const SettingField &b : settingFields()) {
        const QString key = QLatin1String(b.key);
        const auto it = values.constFind(key);
        if (it == values.cend())
            throw ParameterError(QStringLiteral("%1: no value given").arg(key));
        if (b.real)
            settings.*b.real = it.value();
        else
            settings.*b.integer = int(std::lround(it.value()));
    }
    return settings;
}

ParameterValues ControllerParameters::fromSettings(const ControllerSettings &settings)
{
    ParameterValues values;
    for (const SettingField &b : settingFields())
        values.insert(QLatin1String(b.key), b.real ? settings.*b.real : double(settings.*b.integer));
    return values;
}

} // namespace sare::control
