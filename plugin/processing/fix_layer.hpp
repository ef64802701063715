#pragma once
// A point layer of GPS fixes (FIXES, with its time field) as libommgps reads fixes: the
// features QGIS hands over (only the selected ones where the user asked) are written to a
// temporary GeoPackage that io::FixLayerReader then reads, so the time parsing, the checks
// and the defect counts are libommgps's and the same as `ommgps match --fixes`.

#include <string>

#include <QString>

class QgsFeatureSource;
class QgsProcessingContext;

namespace ommgps::plugin {

class FeedbackProgress;

// Writes the time field and, where the layer has them, nsat (or sat), hdop and pdop, with
// the points (with their Z, which the datum shift to WGS84 uses) in the layer's CRS, to `path` (a
// .gpkg). Throws ommgps::InputError naming the layer for a missing time field, a layer without
// points or CRS, or a failed write.
void writeFixesForReader(QgsFeatureSource& source, const QString& time_field, const QString& path,
                         QgsProcessingContext& context, FeedbackProgress& progress);

}  // namespace ommgps::plugin
