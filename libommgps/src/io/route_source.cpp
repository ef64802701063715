#include "ommgps/io/route_source.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <sstream>

#include <ogrsf_frmts.h>

#include "gdal_vector.hpp"
#include "ommgps/core/input_error.hpp"
#include "ommgps/geo/crs_transform.hpp"
#include "ommgps/io/gtfs_shapes.hpp"

namespace ommgps::io {
namespace {
using geo::Polyline;

// The route's parts as read, in the source CRS, and how to name them in messages.
struct SourceParts {
  std::vector<Polyline> parts;
  std::string crs;  // WKT; empty if the source has none
  std::string label;
  std::string description;
  std::string shape_id;  // GTFS
  std::optional<double> accuracy_m;
};

bool isLineLayer(OGRLayer* l) {
  const auto t = wkbFlatten(l->GetGeomType());
  return t == wkbLineString || t == wkbMultiLineString;
}

std::string layerNames(GDALDataset& ds) {
  std::string names;
  for (auto* l : ds.GetLayers())
    names += (names.empty() ? "'" : ", '") + std::string(l->GetName()) + "'";
  return names.empty() ? "none" : names;
}

OGRLayer* chooseLayer(GDALDataset& ds, const std::string& path, const std::string& name) {
  if (!name.empty()) {
    OGRLayer* l = ds.GetLayerByName(name.c_str());
    if (!l)
      throw InputError(path, "has no layer '" + name + "' (its layers: " + layerNames(ds) + ")");
    return l;
  }
  for (auto* l : ds.GetLayers()) {
    if (isLineLayer(l)) return l;
  }
  if (ds.GetLayerCount() == 0) throw InputError(path, "holds no vector layer");
  return ds.GetLayer(0);  // a layer of unknown geometry type: its features decide
}

void addParts(const OGRGeometry* g, const std::string& feature, std::vector<Polyline>& parts) {
  if (!g) throw InputError(feature, "has no geometry");
  const auto type = wkbFlatten(g->getGeometryType());
  if (type == wkbMultiLineString) {
    for (const auto* part : *g->toMultiLineString()) addParts(part, feature, parts);
    return;
  }
  if (type != wkbLineString) {
    throw InputError(feature, std::string("is a ") + OGRGeometryTypeToName(type) + ", not a line");
  }
  const auto* line = g->toLineString();
  if (line->getNumPoints() < 2) throw InputError(feature, "is a line with fewer than 2 points");
  Polyline part;
  for (const auto& p : *line) part.emplace_back(p.getX(), p.getY());
  parts.push_back(std::move(part));
}

SourceParts readLayer(const std::string& path, const RouteSourceOptions& o) {
  requireFile(path);
  const detail::DatasetPtr ds = detail::openVector(path);
  if (!ds) {
    const std::string why = CPLGetLastErrorMsg();
    throw InputError(path,
                     "cannot be read as a vector file" + (why.empty() ? "" : " (" + why + ")"));
  }
  OGRLayer* layer = chooseLayer(*ds, path, o.layer);
  SourceParts s;
  s.label = path + " layer '" + layer->GetName() + "'";
  if (!o.where.empty()) {
    CPLPushErrorHandler(CPLQuietErrorHandler);  // the reason goes into the InputError instead
    const OGRErr err = layer->SetAttributeFilter(o.where.c_str());
    CPLPopErrorHandler();
    if (err != OGRERR_NONE) {
      throw InputError(s.label,
                       "cannot apply the filter '" + o.where + "': " + CPLGetLastErrorMsg());
    }
  }
  std::size_t features = 0;
  const int accuracy = layer->GetLayerDefn()->GetFieldIndex(kRouteAccuracyField);
  for (const auto& f : *layer) {
    ++features;
    const std::string feature = "feature " + std::to_string(f->GetFID()) + " of " + s.label;
    addParts(f->GetGeometryRef(), feature, s.parts);
    if (accuracy < 0 || !f->IsFieldSetAndNotNull(accuracy)) continue;
    if (f->GetFieldDefnRef(accuracy)->GetType() == OFTString) {
      addRouteAccuracyText(s.accuracy_m, f->GetFieldAsString(accuracy), feature);
    } else {
      addRouteAccuracy(s.accuracy_m, f->GetFieldAsDouble(accuracy), feature);
    }
  }
  if (features == 0) {
    throw InputError(s.label, o.where.empty() ? "has no features"
                                              : "has no features matching '" + o.where + "'");
  }
  if (const OGRSpatialReference* srs = layer->GetSpatialRef()) {
    char* wkt = nullptr;
    const char* options[] = {"FORMAT=WKT2_2019", nullptr};
    srs->exportToWkt(&wkt, options);
    s.crs = wkt ? wkt : "";
    CPLFree(wkt);
  }
  s.description = "layer '" + std::string(layer->GetName()) + "' of " + path + ", " +
                  std::to_string(features) + " feature(s), " + std::to_string(s.parts.size()) +
                  " part(s)";
  return s;
}

SourceParts readGtfs(const std::string& feed, const std::string& shape_id) {
  const GtfsShape shape = readGtfsShape(feed, shape_id);
  SourceParts s;
  s.parts = {shape.lonlat};
  s.crs = "EPSG:4326";
  s.label = gtfsShapesPath(feed) + " shape '" + shape.shape_id + "'";
  s.shape_id = shape.shape_id;
  s.description = "GTFS shape '" + shape.shape_id + "' of " + feed + ", " +
                  std::to_string(shape.lonlat.size()) + " points";
  return s;
}

// The UTM zone of the parts' mean position.
int utmZoneOf(const SourceParts& s) {
  Vec2 sum = Vec2::Zero();
  std::size_t n = 0;
  for (const auto& part : s.parts) {
    for (const auto& p : part) sum += p, ++n;
  }
  const geo::CrsTransform to_lonlat(s.crs, "EPSG:4326");
  const auto ll = to_lonlat.forward(Vec2(sum / static_cast<double>(n)));
  if (!ll) throw InputError(s.label, "its position cannot be converted to longitude/latitude");
  return geo::utmEpsg(ll->x(), ll->y());
}

// The projected CRS the route is worked in: as given (text) and as PROJ describes it, with a
// note where it was not the source's own. Each CRS is described once.
struct TargetCrs {
  std::string text;
  geo::CrsInfo info;
};

TargetCrs targetCrs(const SourceParts& s, const std::string& requested, bool gtfs,
                    std::vector<std::string>& notes) {
  if (requested == "utm" || (gtfs && requested.empty())) {
    const std::string utm = geo::utmDescription(utmZoneOf(s));
    notes.push_back(std::string(gtfs ? "GTFS is WGS84 longitude/latitude: " : "") +
                    "route projected to " + utm + ", the UTM zone picked for its centroid");
    const std::string code = utm.substr(0, utm.find(' '));
    return {code, geo::describeCrs(code)};
  }
  if (!requested.empty()) {
    TargetCrs t{requested, geo::describeCrs(requested)};
    if (t.info.horizontal != geo::CrsKind::kProjected) {
      throw InputError("--crs " + requested,
                       "is not a projected CRS (easting, northing in metres)");
    }
    return t;
  }
  TargetCrs t{s.crs, geo::describeCrs(s.crs)};
  if (t.info.horizontal == geo::CrsKind::kGeographic) {
    throw InputError(s.label,
                     "is in a geographic CRS (degrees); the route needs a projected CRS "
                     "in metres: use --crs " +
                         geo::utmDescription(utmZoneOf(s)) + " or --crs utm");
  }
  return t;
}

std::vector<Polyline> project(const std::vector<Polyline>& parts, const std::string& from,
                              const std::string& to, const std::string& label) {
  if (from == to) return parts;
  const geo::CrsTransform t(from, to);
  std::vector<Polyline> out;
  for (const auto& part : parts) {
    Polyline p;
    for (const auto& v : part) {
      const auto q = t.forward(v);
      if (!q) throw InputError(label, "a vertex cannot be transformed into the route CRS");
      p.push_back(*q);
    }
    out.push_back(std::move(p));
  }
  return out;
}
}  // namespace

void addRouteAccuracy(std::optional<double>& accuracy_m, double value, const std::string& feature) {
  if (!(value >= 0.0) || !std::isfinite(value)) {
    std::ostringstream text;
    text << "has " << kRouteAccuracyField << " " << value
         << ": expected the line's own error in metres, 0 or more";
    throw InputError(feature, text.str());
  }
  accuracy_m = std::max(accuracy_m.value_or(0.0), value);
}

void addRouteAccuracyText(std::optional<double>& accuracy_m, const std::string& text,
                          const std::string& feature) {
  char* end = nullptr;
  const double value = std::strtod(text.c_str(), &end);
  if (text.empty() || *end != '\0') {
    throw InputError(
        feature, std::string("has ") + kRouteAccuracyField + " '" + text + "': expected metres");
  }
  addRouteAccuracy(accuracy_m, value, feature);
}

RouteLine readRouteLine(const std::string& path, const RouteSourceOptions& o) {
  const bool gtfs = !o.shape_id.empty() || isGtfsFeed(path);
  SourceParts s = gtfs ? readGtfs(path, o.shape_id) : readLayer(path, o);
  if (s.crs.empty()) {
    if (o.crs.empty() || o.crs == "utm") {
      throw InputError(s.label, "has no CRS; give the CRS of its coordinates with --crs");
    }
    s.crs = o.crs;  // coordinates without a CRS are taken to be in the one given
  }
  RouteLine r;
  r.description = s.description;
  r.shape_id = s.shape_id;
  r.accuracy_m = s.accuracy_m;
  const TargetCrs target = targetCrs(s, o.crs, gtfs, r.notes);
  const geo::JoinedLine joined =
      geo::joinInTravelOrder(project(s.parts, s.crs, target.text, s.label), o.reverse);
  r.vertices = joined.vertices;
  r.max_gap_m = joined.max_gap_m;
  if (joined.reversed_parts > 0) {
    r.notes.push_back(std::to_string(joined.reversed_parts) +
                      " part(s) reversed to follow the travel order");
  }
  if (joined.parts > 1) {
    r.notes.push_back(std::to_string(joined.parts) + " parts joined, largest gap " +
                      std::to_string(joined.max_gap_m) + " m");
  }
  if (o.reverse) r.notes.push_back("travel direction reversed (--reverse)");
  r.crs = target.info.wkt;
  r.crs_name = target.info.name;
  return r;
}

}  // namespace ommgps::io
