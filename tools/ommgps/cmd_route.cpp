// ommgps route: the route/terrain stage on its own. Reads the centre-line, offsets it to the
// left of travel, takes DTM heights at the vertices and writes the result as a GeoPackage.
#include <cmath>
#include <cstdio>
#include <iostream>
#include <optional>

#include "cli_args.hpp"
#include "commands.hpp"
#include "ommgps/geo/crs_transform.hpp"
#include "ommgps/geo/frames.hpp"
#include "ommgps/geo/route.hpp"
#include "ommgps/geo/terrain.hpp"
#include "ommgps/io/route_source.hpp"
#include "ommgps/io/vector_writer.hpp"

namespace ommgps::cli {
namespace {
const std::vector<OptionSpec> kOptions = {
    {"route", "ROUTE",
     "centre-line: any OGR line layer, or a GTFS feed (folder/.zip; --shape-id picks its line)"},
    {"layer", "NAME", "layer of ROUTE holding the line (default: the first line layer)"},
    {"where", "FILTER", "OGR attribute filter selecting the route's features, e.g. \"id = 7\""},
    {"shape-id", "ID", "GTFS shape_id of the route (needed where the feed has more than one)"},
    {"reverse", "", "travel against the digitised direction"},
    {"dtm", "DTM", "terrain raster GDAL reads (any CRS): vertex heights and 3D chainage"},
    {"offset", "M", "route line this far left of the centre-line, m (default 5; negative: right)"},
    {"crs", "CRS", "projected CRS for the route (EPSG:27700, WKT, ...; 'utm' picks the UTM zone)"},
    {"geoid", "GEOID", "auto | none | N in metres | geoid grid file (default auto)"},
    {"grids", "DIR", "folder PROJ searches first for datum and geoid grids", true},
    {"out", "OUT.gpkg", "GeoPackage to write (replaced atomically)"},
};

std::string fixed(double v, int decimals = 1) {
  char text[48];
  std::snprintf(text, sizeof text, "%.*f", decimals, v);
  return text;
}

std::string crsLabel(const std::string& wkt) {
  const geo::CrsInfo info = geo::describeCrs(wkt);
  return info.name + (info.id.empty() ? "" : " (" + info.id + ")");
}

std::size_t countHeights(const geo::Route& r) {
  std::size_t n = 0;
  for (const auto& h : r.heights()) n += h.has_value();
  return n;
}

std::string lengths(const geo::Route& r) {
  return std::to_string(r.vertices().size()) + " vertices, " + fixed(r.length2d()) + " m 2D, " +
         fixed(r.length3d()) + " m 3D";
}

io::FieldValue heightValue(const std::optional<double>& h) {
  return h ? io::FieldValue(*h) : io::FieldValue(std::monostate{});
}

std::vector<Vec3> flat(const geo::Polyline& v) {
  std::vector<Vec3> out;
  for (const auto& p : v) out.emplace_back(p.x(), p.y(), 0.0);
  return out;
}

void writeGeoPackage(const std::string& path, const std::string& crs, const geo::Route& centre,
                     const geo::Route& route, double offset_m) {
  io::VectorWriter w(path, crs);
  const std::vector<io::FieldDef> line_fields = {{"length_2d", io::FieldType::kReal},
                                                 {"length_3d", io::FieldType::kReal},
                                                 {"offset_m", io::FieldType::kReal}};
  const int off = w.addLayer("route_offset", io::GeometryType::kLineString, line_fields);
  w.addLine(off, flat(route.vertices()), {route.length2d(), route.length3d(), offset_m});
  const int cl = w.addLayer("route_centreline", io::GeometryType::kLineString, line_fields);
  w.addLine(cl, flat(centre.vertices()), {centre.length2d(), centre.length3d(), 0.0});
  const int vx = w.addLayer("route_vertices", io::GeometryType::kPoint,
                            {{"vertex", io::FieldType::kInteger},
                             {"chainage_2d", io::FieldType::kReal},
                             {"chainage_3d", io::FieldType::kReal},
                             {"height", io::FieldType::kReal}});
  for (std::size_t k = 0; k < route.vertices().size(); ++k) {
    const Vec2& p = route.vertices()[k];
    w.addPoint(vx, {p.x(), p.y(), 0.0},
               {static_cast<std::int64_t>(k), route.chainage2d(k), route.chainage3d(k),
                heightValue(route.heights()[k])});
  }
  w.commit();
}

int runRoute(int argc, char** argv) {
  const CliArgs args(kOptions, argc, argv);
  if (args.helpRequested()) {
    std::cout << "Usage: ommgps route --route ROUTE [--layer NAME] [--shape-id ID] [--reverse]\n"
                 "         [--dtm DTM] [--offset M] [--crs CRS] --out OUT.gpkg\n\n"
                 "Builds the route line (the centre-line offset left of travel), its vertex\n"
                 "heights from the DTM and its 2D/3D chainage, and writes layers route_offset,\n"
                 "route_centreline and route_vertices to OUT.gpkg.\n\n"
              << CliArgs::describe(kOptions);
    return 0;
  }
  io::RouteSourceOptions source;
  source.layer = args.get("layer").value_or("");
  source.where = args.get("where").value_or("");
  source.shape_id = args.get("shape-id").value_or("");
  source.reverse = args.has("reverse");
  source.crs = args.get("crs").value_or("");
  const std::string route_path = args.require("route");
  const std::string out = args.require("out");
  geo::RouteParameters params;
  params.offset_m = args.number("offset", params.offset_m);
  if (!std::isfinite(params.offset_m)) throw UsageError("--offset must be a finite number");

  const io::RouteLine line = io::readRouteLine(route_path, source);
  geo::FramesOptions frames_options;
  frames_options.geoid = geo::GeoidModel::parse(args.get("geoid").value_or("auto"));
  frames_options.search_paths = args.all("grids");
  const geo::Frames frames(line.crs, frames_options);

  std::optional<geo::Terrain> dtm;
  if (const auto path = args.get("dtm")) {
    geo::TerrainOptions t;
    t.search_paths = frames_options.search_paths;
    dtm.emplace(*path, line.crs, t);
  }
  const auto build = [&](geo::Polyline v) {
    return dtm ? geo::Route::withTerrain(std::move(v), *dtm) : geo::Route(std::move(v));
  };
  const geo::Route centre = build(line.vertices);
  const geo::Route route = build(geo::offsetLeft(line.vertices, params.offset_m, params.offset));
  writeGeoPackage(out, line.crs, centre, route, params.offset_m);

  std::cout << "route:       " << line.description << "\n";
  for (const auto& n : line.notes) std::cout << "note:        " << n << "\n";
  std::cout << "CRS:         " << crsLabel(line.crs) << "\n"
            << "datum:       WGS84 -> grid by " << frames.horizontalOperation() << "\n"
            << "geoid:       " << frames.geoidDescription()
            << ", N = " << fixed(frames.geoidSeparation(route.vertices().front()), 2)
            << " m at the start (h = H + N)\n";
  for (const auto& w : frames.warnings()) std::cout << "warning:     " << w << "\n";
  std::cout << "centre-line: " << lengths(centre) << "\n"
            << "route line:  " << fixed(params.offset_m) << " m left of travel, " << lengths(route)
            << "\n";
  if (dtm) {
    std::cout << "DTM:         " << dtm->path() << " (" << dtm->crsName() << ", " << dtm->columns()
              << " x " << dtm->rows() << " nodes at " << fixed(dtm->cellSize().x()) << " m"
              << (dtm->reprojects() ? ", queries reprojected" : "") << "): heights at "
              << countHeights(route) << "/" << route.vertices().size() << " route vertices, "
              << route.segmentsWithout3d() << " segment(s) 2D only\n";
  } else {
    std::cout << "DTM:         none (--dtm): 3D chainage equals 2D\n";
  }
  std::cout << "wrote:       " << out
            << " (layers route_offset, route_centreline, route_vertices)\n";
  return 0;
}

const CommandRegistrar kRegistered{
    {"route", "build the offset route line, DTM heights and chainage; write a GeoPackage",
     runRoute}};
}  // namespace
}  // namespace ommgps::cli
