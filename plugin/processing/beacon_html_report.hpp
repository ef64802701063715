#pragma once
// The HTML report of "Evaluate accuracy at beacons": the statistics table and a line on
// the beacons counted and the cut-off rule.

// libommgps first: Qt's `signals` keyword macro would rewrite a gnss member of that name.
#include "ommgps/evaluation/beacon_evaluation.hpp"

#include <qgsattributes.h>

#include <QString>
#include <vector>

namespace ommgps::plugin {

// rows: statisticsRows(r), in the columns of statisticsColumns().
QString htmlReport(const std::vector<QgsAttributes>& rows, const evaluation::BeaconReport& r);

}  // namespace ommgps::plugin
