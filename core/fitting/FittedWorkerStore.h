#pragma once
// A completed fitting as the studio keeps it (docs/fitting.md), for every front end (the Fitting
// screen, `sare fit`): the worker's new fitting and the whole controller parameter set with the
// suggested thresholds applied, as that worker's set, written in one transaction (a new worker
// with them, so a refused or interrupted fitting leaves no half-made worker behind).

#include "core/control/ControllerParameters.h"
#include "core/fitting/FittingProcedure.h"
#include "core/storage/StudioDatabase.h"

#include <QDateTime>
#include <QString>
#include <optional>

namespace sare::fitting {

struct StoredFitting {
    storage::WorkerRecord worker; // as stored (its id)
    bool workerCreated = false;
    qint64 fittingId = 0;
    qint64 parameterSetId = 0;
    QString parameterSetName;
    control::ParameterValues parameterSetValues;
};

// worker.id == 0: a new worker, stored first. The procedure must be in Review with valid
// thresholds; marks it saved. nullopt with *error, and nothing stored, when any write fails.
std::optional<StoredFitting> storeFitting(storage::StudioDatabase &db, const storage::WorkerRecord &worker,
                                          FittingProcedure &procedure, const QString &operatorName,
                                          const QDateTime &whenUtc, QString *error);

// "fitted 2026-12-24 05:10", local time: what the operator reads in the set list.
QString fittedSetName(const QDateTime &whenUtc);

} // namespace sare::fitting
