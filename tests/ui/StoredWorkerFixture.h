#pragma once
// A worker as the Fitting and Thresholds screens leave them in the studio database, for the
// tests of one thread from worker to report (issue 18): W-7 with a fitting and two parameter
// sets, "first try" (older) and "fitted" (newer, kFittedValues over the defaults).

#include "core/control/ParameterSetJson.h"
#include "core/storage/StudioDatabase.h"

#include <QDateTime>

namespace sare::testing {

inline const control::ParameterValues kFittedValues = {
    {"follow_gain_mm_per_pct", 1.6}, {"max_stroke_mm", 32.0}, {"assist_speed_mm_per_s", 35.0}};

struct StoredWorker {
    qint64 workerId = 0;
    qint64 olderSet = 0;
    qint64 newerSet = 0;
};

inline qint64 saveWorkerSet(storage::StudioDatabase &db, qint64 workerId, const QString &name,
                            const control::ParameterValues &values, const QDateTime &when)
{
    control::ParameterSet set;
    set.name = name;
    set.workerCode = QStringLiteral("W-7");
    set.savedUtc = when;
    set.savedBy = QStringLiteral("fitter");
    set.values = values;
    storage::ParameterSetRecord r;
    r.workerId = workerId;
    r.name = name;
    r.savedUtc = when;
    r.savedBy = set.savedBy;
    r.json = control::toParameterSetJson(set);
    QString error;
    const auto id = db.saveParameterSet(r, &error);
    if (!id)
        qFatal("cannot save a parameter set: %s", qPrintable(error));
    return *id;
}

inline StoredWorker storeFittedWorker(storage::StudioDatabase &db)
{
    QString error;
    storage::WorkerRecord w;
    w.code = QStringLiteral("W-7");
    w.heightM = 1.78;
    w.massKg = 75.0;
    StoredWorker out;
    const auto id = db.addWorker(w, &error);
    if (!id)
        qFatal("cannot add the worker: %s", qPrintable(error));
    out.workerId = *id;
    storage::FittingRecord f;
    f.workerId = out.workerId;
    f.whenUtc = QDateTime(QDate(2026, 12, 15), QTime(10, 0), Qt::UTC);
    f.operatorName = QStringLiteral("fitter");
    f.baselineMeanKpa = 300.0;
    f.baselineSdKpa = 0.4;
    f.flexedMinKpa = 231.5;
    f.maxStrainPct = 15.3;
    f.cubic = {0.1, -4.5, 0.02, -0.001};
    f.cubicCentreKpa = 265;
    f.cubicScaleKpa = 35;
    f.calibrationMinKpa = 230;
    f.calibrationMaxKpa = 302;
    f.rSquared = 0.9987;
    f.sampleCount = 1500;
    if (!db.saveFitting(f, &error))
        qFatal("cannot save the fitting: %s", qPrintable(error));
    const QDateTime now = QDateTime::currentDateTimeUtc();
    out.olderSet = saveWorkerSet(db, out.workerId, QStringLiteral("first try"),
                                 {{"follow_gain_mm_per_pct", 1.2}}, now.addSecs(-3600));
    out.newerSet = saveWorkerSet(db, out.workerId, QStringLiteral("fitted"), kFittedValues, now);
    return out;
}

} // namespace sare::testing
