#pragma once
// The four lifting scenarios of the paper (DESIGN §9): with or without the 5 kg
// load, with or without the suit's assistance.

#include <QString>
#include <QStringList>

namespace sare::sim {

enum class Scenario { UnloadedUnassisted, LoadedUnassisted, UnloadedAssisted, LoadedAssisted };

inline constexpr double kScenarioLoadKg = 5.0;

const char *toString(Scenario scenario); // "loaded-assisted", ...
bool scenarioFromString(const QString &name, Scenario &scenario);
QStringList scenarioNames();
inline bool isLoaded(Scenario s)
{
    return s == Scenario::LoadedUnassisted || s == Scenario::LoadedAssisted;
}
inline bool isAssisted(Scenario s)
{
    return s == Scenario::UnloadedAssisted || s == Scenario::LoadedAssisted;
}

} // namespace sare::sim
