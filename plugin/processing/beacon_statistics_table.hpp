#pragma once
// The statistics table of "Evaluate accuracy at beacons" (Tables 2-3 of the paper): rows
// ommgps, ommgps_95 and gps_only, each with n, mean, sd, range, min and max in metres.

// libommgps first: Qt's `signals` keyword macro would rewrite a gnss member of that name.
#include "ommgps/evaluation/beacon_evaluation.hpp"

#include <qgsattributes.h>
#include <qgsfields.h>

#include <vector>

namespace ommgps::plugin {

// The column names, in field order.
const std::vector<const char*>& statisticsColumns();
QgsFields statisticsFields();
// The three rows of a report, in the fields' order (a non-finite value is NULL).
std::vector<QgsAttributes> statisticsRows(const evaluation::BeaconReport& report);
// A number as an attribute: NULL where it is not finite.
QVariant finiteOrNull(double v);

}  // namespace ommgps::plugin
