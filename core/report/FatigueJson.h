#pragma once
// results.json's spectral fatigue (docs/reports.md, "Fatigue"; issue 24): the root's "spectral"
// settings, a lift's "mdf_hz", "mnf_hz" and "spectral_problem", a run's "fatigue" trend and
// the group's "fatigue" comparison. Written only where the result has them, so a result made
// without the spectral stage reads back to the same bytes; read strictly, naming the field.

#include "core/report/TrialResult.h"

#include <QJsonObject>

namespace sare::report {

void insertSpectralSettings(QJsonObject &root, const TrialResult &result);
void insertLiftSpectral(QJsonObject &lift, const LiftResult &l, bool resultHasSpectral);
void insertScenarioFatigue(QJsonObject &scenario, const ScenarioResult &r);
void insertGroupFatigue(QJsonObject &group, const GroupResult &g);

// Readers; `where` names the object in errors ("subjects[0].scenarios[1]"). Throw
// std::invalid_argument naming the field.
void readSpectralSettings(const QJsonObject &root, TrialResult &result);
void readLiftSpectral(const QJsonObject &lift, const QString &where, LiftResult &l);
void readScenarioFatigue(const QJsonObject &scenario, const QString &where, double confidenceLevel,
                         ScenarioResult &r);
void readGroupFatigue(const QJsonObject &group, const QString &where, double confidenceLevel, GroupResult &g);

} // namespace sare::report
