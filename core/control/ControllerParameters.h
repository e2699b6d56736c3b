#pragma once
// Parameter metadata of the assist controller (DESIGN §6), in the manner of
// QGroundControl's Facts: each parameter has a type, unit, default, min, max,
// description, the role allowed to change it and whether a change needs the
// controller disarmed. The metadata lives in resources/params/controller.json
// (compiled in as ":/params/controller.json"); values travel as a key -> value
// map and become the typed ControllerSettings the controller reads.

#include "core/control/ControllerSettings.h"

#include <QList>
#include <QMap>
#include <QString>
#include <QStringList>
#include <optional>
#include <stdexcept>

namespace sare::control {

// Who may change a parameter; each role may also change what the roles before it may.
enum class ParameterRole : std::uint8_t { Operator = 0, Clinician = 1, Engineer = 2 };
const char *toString(ParameterRole role);
std::optional<ParameterRole> parseParameterRole(const QString &text);
inline bool mayChange(ParameterRole actor, ParameterRole required)
{
    return static_cast<int>(actor) >= static_cast<int>(required);
}

enum class ParameterType : std::uint8_t { Double, Integer };

struct ParameterInfo {
    QString key;  // e.g. "activation_pressure_kpa"
    QString name; // e.g. "Activation pressure"
    ParameterType type = ParameterType::Double;
    QString unit; // e.g. "kPa"; empty for counts
    double defaultValue = 0.0;
    double minimum = 0.0;
    double maximum = 0.0;
    QString description;
    bool requiresDisarmed = true;
    ParameterRole role = ParameterRole::Engineer;
};

using ParameterValues = QMap<QString, double>;

// What the cross-checks need to know about the fitted subject.
struct SubjectContext {
    double baselinePressureKpa = 300.0; // SKS pressure upright, captured while fitting
};

class ParameterError : public std::runtime_error {
public:
    explicit ParameterError(const QString &message) : std::runtime_error(message.toStdString()) {}
    QString message() const { return QString::fromStdString(what()); }
};

class ControllerParameters {
public:
    // The compiled-in metadata; throws ParameterError when missing or malformed.
    static ControllerParameters loadBuiltIn();
    // Parses metadata; errors name sourceName, the entry and the field.
    static ControllerParameters fromJson(const QByteArray &json, const QString &sourceName);

    const QList<ParameterInfo> &parameters() const { return m_parameters; }
    const ParameterInfo *find(const QString &key) const;

    ParameterValues defaults() const;
    // Empty when valid, else e.g. "activation_pressure_kpa: 350 is above the maximum 320 kPa".
    std::optional<QString> validateValue(const QString &key, double value) const;
    // Rules across parameters and the subject (activation below the baseline, ...).
    QStringList crossCheck(const ParameterValues &values, const SubjectContext &subject) const;
    // Missing and unknown keys, every value, then the cross-checks.
    QStringList validate(const ParameterValues &values, const SubjectContext &subject) const;

    // Values -> typed settings; throws ParameterError naming a missing key.
    static ControllerSettings toSettings(const ParameterValues &values);
    static ParameterValues fromSettings(const ControllerSettings &settings);
    // The keys ControllerSettings binds, in declaration order.
    static QStringList settingKeys();

    QString formatValue(const QString &key, double value) const; // "280 kPa"

private:
    QList<ParameterInfo> m_parameters;
};

QString formatNumber(double value); // shortest round-trip-ish text ("280", "1.805")

} // namespace sare::control
