#pragma once
// The files row's sensor columns (schema v5, docs/trials.md) for TrialStore: what a suit
// recording was made with, written and read back. Not a public API: TrialStore's files use it.

#include "core/storage/TrialStoreRecords.h"

#include <QSqlQuery>
#include <QVariantList>

namespace sare::storage::sensorcolumns {

// The column names, in the order of values() and read().
QString names(); // "sensor_height_mm, sensor_length_mm, ..."
// The values to bind: NULL for every part not known, and for a height, length or sensitivity
// that is not a positive number or a baseline that is not a number (what a broken caller would
// otherwise store as a plausible-looking value or a zero).
QVariantList values(const StoredSensorSetup &setup);
// Reads the columns of names() starting at firstColumn.
StoredSensorSetup read(const QSqlQuery &q, int firstColumn);

} // namespace sare::storage::sensorcolumns
