#pragma once
// What `sare fit` stores and prints for a completed fitting: the worker's new fitting and the
// parameter set suggested from it, written together in one transaction (a new worker with them, so
// a refused or interrupted fitting leaves no half-made worker behind), and the report as one JSON
// object, whose text form says the same.

#include "core/control/ControllerParameters.h"
#include "core/fitting/FittingProcedure.h"
#include "core/storage/StudioDatabase.h"

#include <QDateTime>
#include <QJsonObject>
#include <QString>
#include <optional>

namespace sare::cli {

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
                                          fitting::FittingProcedure &procedure, const QString &operatorName,
                                          const QDateTime &whenUtc, QString *error);

// "fitted 2026-12-24 05:10", local time: what the operator reads in the set list.
QString fittedSetName(const QDateTime &whenUtc);

struct FitRun {
    QString connection; // as given ("sim (lockstep)" for --simulate)
    QString operatorName;
    double sessionS = 0.0; // the suit's time from connecting to the end of the stoops
    double wallS = 0.0;
    std::int64_t stalls = 0;
};

QJsonObject fitReportJson(const fitting::FittingProcedure &procedure,
                          const control::ControllerParameters &metadata,
                          const control::ParameterValues &current, const StoredFitting &stored,
                          const FitRun &run);
QString fitReportText(const QJsonObject &report);

} // namespace sare::cli
