#pragma once
// results.json's form of a SampleSummary, {n, mean, sd, ci_low, ci_high} (sd
// and the interval null when absent), written in one place for every part of
// the file that carries one, and read back by the JsonFields readers.

#include "core/emg/SampleStatistics.h"
#include "core/report/JsonFields.h"

#include <QJsonObject>
#include <QJsonValue>

#include <optional>

namespace sare::report {

QJsonObject sampleSummaryJson(const emg::SampleSummary &s);
QJsonValue sampleSummaryJson(const std::optional<emg::SampleSummary> &s); // null when absent

// The summary in `field` of `parent` (nullopt for null), at confidence
// `level`. Throws std::invalid_argument naming the field that is wrong.
std::optional<emg::SampleSummary> readSampleSummary(const JsonFields &parent, const QString &field,
                                                    double level);
// The same of a value at `where` (an array element, say).
std::optional<emg::SampleSummary> readSampleSummary(const QJsonValue &v, const QString &where, double level);

} // namespace sare::report
