#pragma once
// The layers "Evaluate accuracy at beacons" reads, as libommgps records: the positions and
// raw fixes of "Match trip to route" (or any points with the same fields) and a beacon point
// layer. Bad input is an InputError naming the layer or feature.

// libommgps first: Qt's `signals` keyword macro would rewrite a gnss member of that name.
#include "ommgps/evaluation/beacon_evaluation.hpp"
#include "ommgps/io/beacon_csv_reader.hpp"

#include <qgsfeaturesource.h>

#include <string>
#include <vector>

namespace ommgps::plugin {

// "layer '<name>'" and "feature <id> of layer '<name>'", as error messages name them.
std::string layerName(const QgsFeatureSource& source);
std::string featureName(const QgsFeatureSource& source, const QgsFeature& f);

// A time attribute: ISO text (GPS time without a zone) or a date-time.
GpsTime timeOf(const QVariant& value, const std::string& where);
// The feature's point; InputError where it has none.
Vec2 pointOf(const QgsFeatureSource& source, const QgsFeature& f);

// The OMMGPS track: the positioned epochs of a positions layer (fields time, chainage,
// source), in time order; at least 2.
std::vector<evaluation::TrackEpoch> readTrack(QgsFeatureSource& source);
// The located fixes of a raw-fixes layer (field time), in time order.
std::vector<evaluation::RawFix> readRaw(QgsFeatureSource& source);

// The beacon detections and what names them in error messages (the CSV, the layer).
struct Detections {
  std::vector<io::BeaconDetection> beacons;
  std::string source;
};
// The detections of a beacon point layer, with its id and time fields.
Detections readDetections(QgsFeatureSource& layer, const QString& id_field,
                          const QString& time_field);

}  // namespace ommgps::plugin
