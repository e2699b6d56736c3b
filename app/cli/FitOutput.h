#pragma once
// What `sare fit` stores and prints for a completed fitting: the worker's new fitting and the
// parameter set suggested from it, written together in one transaction (a new worker with them, so
// a refused or interrupted fitting leaves no half-made worker behind), and the report as one JSON
// object, whose text form says the same.

#include "core/control/ControllerParameters.h"
#include "core/fitting/FittedWorkerStore.h"
#include "core/fitting/FittingProcedure.h"
#include "core/storage/StudioDatabase.h"

#include <QDateTime>
#include <QJsonObject>
#include <QString>
#include <optional>

namespace sare::cli {

using fitting::StoredFitting;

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
