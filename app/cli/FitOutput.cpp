#include "app/cli/FitOutput.h"

#include "core/control/ParameterSetJson.h"
#include "core/storage/SqlSupport.h"

#include <QJsonArray>
#include <QTextStream>

namespace sare::cli {

QJsonObject fitReportJson(const fitting::FittingProcedure &procedure,
                          const control::ControllerParameters &metadata,
                          const control::ParameterValues &current, const StoredFitting &stored,
                          const FitRun &run)
{
    const fitting::BaselineResult &baseline = *procedure.baseline();
    const model::SksCalibration &cal = procedure.calibration();
    const fitting::FittingRange &range = procedure.range();
    const fitting::ThresholdSuggestion &suggestion = *procedure.suggestion();

    QJsonArray stoops;
    int full = 0;
    for (const fitting::Stoop &s : procedure.stoops()->stoops()) {
        full += s.deepEnough ? 1 : 0;
        stoops.append(QJsonObject{{QStringLiteral("start_s"), s.startS},
                                  {QStringLiteral("end_s"), s.endS},
                                  {QStringLiteral("min_kpa"), s.minPressureKpa},
                                  {QStringLiteral("depth_kpa"), s.depthKpa},
                                  {QStringLiteral("full"), s.deepEnough}});
    }
    QJsonArray cubic;
    for (double c : cal.cubic().coefficients)
        cubic.append(c);
    QJsonArray thresholds;
    for (auto it = suggestion.suggested.cbegin(); it != suggestion.suggested.cend(); ++it) {
        const control::ParameterInfo *info = metadata.find(it.key());
        thresholds.append(QJsonObject{{QStringLiteral("key"), it.key()},
                                      {QStringLiteral("name"), info ? info->name : it.key()},
                                      {QStringLiteral("unit"), info ? info->unit : QString()},
                                      {QStringLiteral("suggested"), it.value()},
                                      {QStringLiteral("current"), current.value(it.key())},
                                      {QStringLiteral("reason"), suggestion.reasons.value(it.key())}});
    }
    QJsonObject values;
    for (auto it = stored.parameterSetValues.cbegin(); it != stored.parameterSetValues.cend(); ++it)
        values.insert(it.key(), it.value());
    const storage::WorkerRecord &w = stored.worker;
    return QJsonObject{
        {QStringLiteral("worker"), QJsonObject{{QStringLiteral("id"), double(w.id)},
                                               {QStringLiteral("code"), w.code},
                                               {QStringLiteral("height_m"), w.heightM},
                                               {QStringLiteral("mass_kg"), w.massKg},
                                               {QStringLiteral("created"), stored.workerCreated}}},
        {QStringLiteral("connection"), run.connection},
        {QStringLiteral("operator"), run.operatorName},
        {QStringLiteral("baseline"), QJsonObject{{QStringLiteral("mean_kpa"), baseline.meanKpa},
                                                 {QStringLiteral("sd_kpa"), baseline.sdKpa},
                                                 {QStringLiteral("samples"), baseline.sampleCount},
                                                 {QStringLiteral("duration_s"), baseline.durationS}}},
        {QStringLiteral("full_stoops"), full},
        {QStringLiteral("stoops"), stoops},
        {QStringLiteral("calibration"),
         QJsonObject{{QStringLiteral("r_squared"), cal.rSquared()},
                     {QStringLiteral("min_kpa"), cal.minPressureKpa()},
                     {QStringLiteral("max_kpa"), cal.maxPressureKpa()},
                     {QStringLiteral("samples"), cal.sampleCount()},
                     {QStringLiteral("cubic"), cubic},
                     {QStringLiteral("centre_kpa"), cal.cubic().pressureCentreKpa},
                     {QStringLiteral("scale_kpa"), cal.cubic().pressureScaleKpa}}},
        {QStringLiteral("flexed_min_kpa"), range.flexedMinKpa},
        {QStringLiteral("max_strain_pct"), range.maxStrainPct},
        {QStringLiteral("thresholds"), thresholds},
        {QStringLiteral("fitting_id"), double(stored.fittingId)},
        {QStringLiteral("parameter_set"), QJsonObject{{QStringLiteral("id"), double(stored.parameterSetId)},
                                                      {QStringLiteral("name"), stored.parameterSetName},
                                                      {QStringLiteral("values"), values}}},
        {QStringLiteral("session_s"), run.sessionS},
        {QStringLiteral("wall_s"), run.wallS},
        {QStringLiteral("lockstep_stalls"), double(run.stalls)}};
}

QString fitReportText(const QJsonObject &r)
{
    QString text;
    QTextStream out(&text);
    const auto n = [](const QJsonValue &v, int decimals) {
        return QString::number(v.toDouble(), 'f', decimals);
    };
    const QJsonObject worker = r.value(QStringLiteral("worker")).toObject();
    const QJsonObject baseline = r.value(QStringLiteral("baseline")).toObject();
    const QJsonObject cal = r.value(QStringLiteral("calibration")).toObject();
    const QJsonObject set = r.value(QStringLiteral("parameter_set")).toObject();
    out << "worker " << worker.value(QStringLiteral("code")).toString() << " (id "
        << worker.value(QStringLiteral("id")).toInteger() << ", "
        << n(worker.value(QStringLiteral("height_m")), 2) << " m, "
        << n(worker.value(QStringLiteral("mass_kg")), 1) << " kg"
        << (worker.value(QStringLiteral("created")).toBool() ? ", new" : "") << ") on "
        << r.value(QStringLiteral("connection")).toString() << ", operator ";
    const QString operatorName = r.value(QStringLiteral("operator")).toString();
    out << (operatorName.isEmpty() ? QStringLiteral("not given") : operatorName) << "\n";
    out << "baseline:      " << n(baseline.value(QStringLiteral("mean_kpa")), 1) << " kPa, SD "
        << n(baseline.value(QStringLiteral("sd_kpa")), 2) << " kPa over "
        << n(baseline.value(QStringLiteral("duration_s")), 1) << " s\n";
    out << "stoops:        " << r.value(QStringLiteral("full_stoops")).toInt() << " full of "
        << r.value(QStringLiteral("stoops")).toArray().size() << " (depths";
    for (const QJsonValue &s : r.value(QStringLiteral("stoops")).toArray())
        out << " " << n(s.toObject().value(QStringLiteral("depth_kpa")), 1);
    out << " kPa)\n";
    out << "calibration:   R\u00b2 = " << n(cal.value(QStringLiteral("r_squared")), 4) << " over "
        << n(cal.value(QStringLiteral("min_kpa")), 1) << " .. " << n(cal.value(QStringLiteral("max_kpa")), 1)
        << " kPa from " << cal.value(QStringLiteral("samples")).toInt() << " samples\n";
    out << "max strain:    " << n(r.value(QStringLiteral("max_strain_pct")), 1) << " %\n";
    out << "suggested thresholds (current in brackets):\n";
    for (const QJsonValue &v : r.value(QStringLiteral("thresholds")).toArray()) {
        const QJsonObject t = v.toObject();
        const QString unit = t.value(QStringLiteral("unit")).toString();
        const QString suffix = unit.isEmpty() ? QString() : QStringLiteral(" ") + unit;
        out << "  " << t.value(QStringLiteral("name")).toString().leftJustified(28) << " "
            << control::formatNumber(t.value(QStringLiteral("suggested")).toDouble()) << suffix << " ("
            << control::formatNumber(t.value(QStringLiteral("current")).toDouble()) << suffix
            << "): " << t.value(QStringLiteral("reason")).toString() << "\n";
    }
    out << "stored:        fitting " << r.value(QStringLiteral("fitting_id")).toInteger()
        << ", parameter set " << set.value(QStringLiteral("id")).toInteger() << " \""
        << set.value(QStringLiteral("name")).toString() << "\"";
    return text;
}

} // namespace sare::cli
