#pragma once
// A route line layer as libommgps takes it: the parts of its line features (only the
// selected ones where the user asked, as parameterAsSource already decided), in feature and
// part order, in the layer's CRS. libommgps measures offsets and chainage in metres, so the
// CRS must be projected and metric; anything else is refused with the fix to apply.

#include <qgscoordinatereferencesystem.h>
#include <qgsrectangle.h>

#include <optional>
#include <vector>

#include "ommgps/geo/polyline.hpp"
#include "ommgps/io/route_source.hpp"

class QgsFeatureSource;

namespace ommgps::plugin {

class FeedbackProgress;

struct RouteLayerLines {
  std::vector<geo::Polyline> parts;
  QgsCoordinateReferenceSystem crs;
  long long features = 0;            // features read
  std::optional<double> accuracy_m;  // the features' accuracy_m, the largest (io::RouteLine)
};

// Throws ommgps::InputError naming the layer (and feature) for an invalid, geographic or
// non-metric CRS, a layer without features, or a feature whose line has under 2 vertices.
RouteLayerLines readRouteLayer(QgsFeatureSource& source, FeedbackProgress& progress);

// The layer as the route line libommgps's trip functions take: its parts joined in travel
// order (geo::joinInTravelOrder; reverse flips it), in the layer's CRS, with notes on what
// the joining did. Throws as readRouteLayer.
io::RouteLine readRouteLine(QgsFeatureSource& source, bool reverse, FeedbackProgress& progress);

// The same CRS check alone (e.g. for a layer whose features are read elsewhere). extent is
// in the CRS's units and locates the layer, so the message can name its UTM zone.
void requireMetricProjectedCrs(const QgsCoordinateReferenceSystem& crs, const QString& layer,
                               const QgsRectangle& extent);

}  // namespace ommgps::plugin
