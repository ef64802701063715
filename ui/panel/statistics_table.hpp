#pragma once
// The paper's Tables 2-3 as the panel shows them: the beacon accuracy of OMMGPS, of OMMGPS
// after the 95 % cut-off, and of GPS alone (columns), by statistic (rows), copied from the
// STATISTICS table of Evaluate beacons; and the epochs placed by GPS, by the odometer and
// not at all, from Match trip's numeric outputs.

#include <QVariantMap>

class QgsVectorLayer;
class QTableWidget;

namespace ommgps::plugin {

struct EpochCounts {
  long long gps = 0, odometer = 0, none = 0, total = 0;
};

// From Match trip's outputs GPS_EPOCHS, ODOMETER_EPOCHS, NONE_EPOCHS, TOTAL_EPOCHS.
EpochCounts epochCounts(const QVariantMap& match_results);

// Sets up the accuracy table (3 columns ommgps / ommgps_95 / gps_only, rows n, mean, sd,
// range, min, max) and fills it from the statistics layer (fields set, n, mean, sd, range,
// min, max). Throws InputError if a field is missing; a NULL value shows as a dash.
void fillAccuracyTable(QTableWidget& table, const QgsVectorLayer& statistics);
// Sets up the table without values (before a run, or a run without beacons).
void clearAccuracyTable(QTableWidget& table);

// Rows GPS, odometer, none, total; columns epochs and share of all (%).
void fillEpochTable(QTableWidget& table, const EpochCounts& counts);

}  // namespace ommgps::plugin
