#pragma once
// The controller's own table of its settings: each field's metadata key and
// whether the controller lets it change while it is armed. The controller,
// not its caller, decides from the diff of two settings which changes need
// it disarmed (docs/architecture.md, "Parameters"). resources/params/
// controller.json states the same rule for the editor (requiresDisarmed);
// tst_settingsfields pins the two together.
//
// Tunable while armed: the stroke mapping and extension detection, which
// shape the assistance but cannot weaken a safety check. Everything that
// supervises (timeouts, limits, valid ranges) or moves the activation point
// needs the controller disarmed.

#include "core/control/ControllerSettings.h"

#include <cstdint>
#include <span>

namespace sare::control {

struct SettingField {
    const char *key;
    double ControllerSettings::*real; // exactly one of the two pointers is set
    int ControllerSettings::*integer;
    bool tunableWhileArmed;
};

using SettingsMask = std::uint32_t; // one bit per field, in table order

std::span<const SettingField> settingFields();
// Fields whose values differ between a and b.
SettingsMask changedSettings(const ControllerSettings &a, const ControllerSettings &b);
// Fields that may only change while the controller is disarmed.
SettingsMask settingsNeedingDisarm();
double settingValue(const ControllerSettings &settings, const SettingField &field);

} // namespace sare::control
