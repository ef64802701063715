#pragma once
// libommgps's output tables (io::positionColumns(), rawFixColumns(), postprocessedFields(),
// beaconFields()) as QGIS fields and feature attributes, so the column names and types stay
// defined once, in libommgps, and the plugin's sinks carry exactly the columns of
// `ommgps match`.

// libommgps first: Qt's `signals` macro would rewrite a gnss member of that name.
#include "ommgps/io/match_output.hpp"

#include <qgsfeature.h>
#include <qgsfields.h>

#include <vector>

namespace ommgps::plugin {

// kTime becomes a string field: ISO text in GPS time, as libommgps writes it (a QDateTime
// would be read as UTC, 18 s off).
QgsFields qgsFields(const std::vector<io::FieldDef>& fields);

// A feature of `fields` with the values (in field order; monostate is NULL) and geometry.
QgsFeature tableFeature(const QgsFields& fields, const std::vector<io::FieldValue>& values,
                        const QgsGeometry& geometry);
// The same into an existing feature of the fields, its storage reused.
void setTableRow(QgsFeature& feature, const std::vector<io::FieldValue>& values,
                 const QgsGeometry& geometry);

}  // namespace ommgps::plugin
