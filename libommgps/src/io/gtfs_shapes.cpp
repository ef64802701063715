#include "ommgps/io/gtfs_shapes.hpp"

#include <cpl_vsi.h>
#include <ogrsf_frmts.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <set>

#include "gdal_vector.hpp"
#include "ommgps/core/input_error.hpp"

namespace ommgps::io {
namespace {
struct ShapePoint {
  double seq = 0.0;
  Vec2 lonlat;
  std::optional<double> dist;
  long line = 0;
};

// A feature of GDAL's CSV driver is data row FID, i.e. file line FID + 1 (after the header).
long lineOf(const OGRFeature& f) {
  return static_cast<long>(f.GetFID()) + 1;
}

double number(const std::string& path, const OGRFeature& f, int field, const char* name) {
  const char* text = f.GetFieldAsString(field);
  char* end = nullptr;
  const double v = std::strtod(text, &end);
  if (end == text || *end != '\0' || !std::isfinite(v)) {
    throw InputError(path, lineOf(f), std::string(name) + " '" + text + "' is not a number");
  }
  return v;
}

ShapePoint readPoint(const std::string& path, const OGRFeature& f, const int col[5]) {
  ShapePoint p;
  p.line = lineOf(f);
  const double lat = number(path, f, col[1], "shape_pt_lat");
  const double lon = number(path, f, col[2], "shape_pt_lon");
  if (std::fabs(lat) > 90.0 || std::fabs(lon) > 180.0) {
    throw InputError(path, p.line, "shape_pt_lat/shape_pt_lon outside [-90, 90] x [-180, 180]");
  }
  p.lonlat = {lon, lat};
  p.seq = number(path, f, col[3], "shape_pt_sequence");
  if (col[4] >= 0 && f.GetFieldAsString(col[4])[0] != '\0') {
    p.dist = number(path, f, col[4], "shape_dist_traveled");
  }
  return p;
}

std::string someIds(const std::set<std::string>& ids) {
  std::string list;
  std::size_t n = 0;
  for (const auto& id : ids) {
    if (n++ == 10) return list + ", ...";
    list += (list.empty() ? "" : ", ") + id;
  }
  return list.empty() ? "none" : list;
}
}  // namespace

std::string gtfsShapesPath(const std::string& feed) {
  namespace fs = std::filesystem;
  if (fs::is_directory(feed)) return (fs::path(feed) / "shapes.txt").string();
  if (fs::path(feed).extension() == ".zip") {
    if (!fs::exists(feed)) throw InputError(feed, "GTFS feed not found");
    return "/vsizip/" + fs::absolute(feed).string() + "/shapes.txt";
  }
  if (fs::path(feed).filename() == "shapes.txt") return feed;
  throw InputError(feed, "is not a GTFS feed (a folder or a .zip holding shapes.txt)");
}

bool isGtfsFeed(const std::string& path) {
  namespace fs = std::filesystem;
  const fs::path p(path);
  const bool feed_like =
      fs::is_directory(p) ||
      (fs::is_regular_file(p) && (p.extension() == ".zip" || p.filename() == "shapes.txt"));
  VSIStatBufL stat;
  return feed_like && VSIStatL(gtfsShapesPath(path).c_str(), &stat) == 0;
}

GtfsShape readGtfsShape(const std::string& feed, const std::string& shape_id) {
  const std::string path = gtfsShapesPath(feed);
  // The CSV driver takes a .txt file only with its "CSV:" prefix.
  const detail::DatasetPtr ds = detail::openVector("CSV:" + path, {"CSV"});
  if (!ds || ds->GetLayerCount() < 1) throw InputError(path, "cannot be read as a CSV file");
  OGRLayer* layer = ds->GetLayer(0);
  const char* names[5] = {"shape_id", "shape_pt_lat", "shape_pt_lon", "shape_pt_sequence",
                          "shape_dist_traveled"};
  int col[5];
  for (int i = 0; i < 5; ++i) {
    col[i] = layer->GetLayerDefn()->GetFieldIndex(names[i]);
    if (col[i] < 0 && i < 4) {
      throw InputError(path, 1,
                       std::string("has no column '") + names[i] +
                           "' (GTFS shapes.txt needs shape_id, shape_pt_lat, "
                           "shape_pt_lon, shape_pt_sequence)");
    }
  }
  std::vector<ShapePoint> points;
  std::set<std::string> ids;
  for (const auto& f : *layer) {
    const std::string id = f->GetFieldAsString(col[0]);
    if (id != shape_id) {
      ids.insert(id);
      continue;
    }
    points.push_back(readPoint(path, *f, col));
  }
  if (shape_id.empty()) {  // unnamed: the feed's only shape
    if (ids.size() == 1) return readGtfsShape(feed, *ids.begin());
    throw InputError(path, "holds " + std::to_string(ids.size()) +
                               " shapes: name the route's shape_id (it has " + someIds(ids) + ")");
  }
  if (points.empty()) {
    throw InputError(path, "has no shape_id '" + shape_id + "' (it has " + someIds(ids) + ")");
  }
  std::stable_sort(points.begin(), points.end(),
                   [](const ShapePoint& a, const ShapePoint& b) { return a.seq < b.seq; });
  GtfsShape shape;
  shape.shape_id = shape_id;
  for (std::size_t i = 0; i < points.size(); ++i) {
    if (i > 0 && points[i].seq == points[i - 1].seq) {
      throw InputError(
          path, points[i].line,
          "shape_pt_sequence repeats that of line " + std::to_string(points[i - 1].line));
    }
    shape.lonlat.push_back(points[i].lonlat);
    shape.dist_traveled.push_back(points[i].dist);
  }
  if (shape.lonlat.size() < 2)
    throw InputError(path, "shape '" + shape_id + "' has only one point");
  return shape;
}

}  // namespace ommgps::io
