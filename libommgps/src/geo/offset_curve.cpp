// offsetLeft: the route line at a distance left of the centre-line, through GEOS's
// single-sided offset curve, which trims inside-corner loops and mitres (or bevels) corners.
#include <geos_c.h>

#include <algorithm>
#include <stdexcept>
#include <string>

#include "ommgps/geo/polyline.hpp"

namespace ommgps::geo {
namespace {
void captureMessage(const char* message, void* userdata) {
  *static_cast<std::string*>(userdata) = message;
}

// A GEOS context and the geometries made in it, released together.
class Geos {
 public:
  Geos() : h_(GEOS_init_r()) { GEOSContext_setErrorMessageHandler_r(h_, captureMessage, &error_); }
  ~Geos() {
    for (GEOSGeometry* g : owned_) GEOSGeom_destroy_r(h_, g);
    GEOS_finish_r(h_);
  }
  Geos(const Geos&) = delete;
  Geos& operator=(const Geos&) = delete;

  GEOSContextHandle_t handle() const { return h_; }
  GEOSGeometry* own(GEOSGeometry* g) {
    if (!g) throw std::invalid_argument("GEOS failed: " + error_);
    owned_.push_back(g);
    return g;
  }

  GEOSGeometry* line(const Polyline& v) {
    GEOSCoordSequence* seq = GEOSCoordSeq_create_r(h_, static_cast<unsigned>(v.size()), 2);
    for (std::size_t i = 0; i < v.size(); ++i) {
      GEOSCoordSeq_setXY_r(h_, seq, static_cast<unsigned>(i), v[i].x(), v[i].y());
    }
    return own(GEOSGeom_createLineString_r(h_, seq));
  }

  Polyline vertices(const GEOSGeometry* g) const {
    const GEOSCoordSequence* seq = GEOSGeom_getCoordSeq_r(h_, g);
    unsigned n = 0;
    GEOSCoordSeq_getSize_r(h_, seq, &n);
    Polyline out(n);
    for (unsigned i = 0; i < n; ++i) GEOSCoordSeq_getXY_r(h_, seq, i, &out[i].x(), &out[i].y());
    return out;
  }

  Vec2 pointAlong(const GEOSGeometry* line, double distance) {
    const GEOSGeometry* p = own(GEOSInterpolate_r(h_, line, distance));
    double x = 0, y = 0;
    GEOSGeomGetX_r(h_, p, &x);
    GEOSGeomGetY_r(h_, p, &y);
    return {x, y};
  }

  // Chainage of the point of `line` nearest to p.
  double project(const GEOSGeometry* line, const Vec2& p) {
    return GEOSProject_r(h_, line, own(GEOSGeom_createPointFromXY_r(h_, p.x(), p.y())));
  }

 private:
  GEOSContextHandle_t h_;
  std::string error_;
  std::vector<GEOSGeometry*> owned_;
};

// A piece of the offset with where it lies along the centre-line, in travel order.
struct Piece {
  Polyline vertices;
  double chainage = 0.0;
};

// GEOS's direction convention for offset curves has changed between versions, so each piece
// is oriented by where its middle and a point just after project onto the centre-line (the
// middle, not the ends, so that closed routes are not ambiguous at their seam).
Piece orientAlong(Geos& geos, const GEOSGeometry* centre, Polyline v) {
  const double len = length2d(v);
  GEOSGeometry* g = geos.line(v);
  const double step = std::min(1.0, 0.1 * len);
  const double s_mid = geos.project(centre, geos.pointAlong(g, 0.5 * len));
  const double s_next = geos.project(centre, geos.pointAlong(g, 0.5 * len + step));
  if (s_next < s_mid) std::reverse(v.begin(), v.end());
  return {v, geos.project(centre, v.front())};
}

// GEOS builds an offset curve from a buffer, which drops the parts of a route that come back
// within the offset distance of themselves (a bus doubling back along a street). Offsetting
// short runs separately keeps them; the runs are cut at segment midpoints, where consecutive
// offsets meet exactly.
constexpr std::size_t kRunSegments = 8;

std::vector<Polyline> runs(const Polyline& line) {
  std::vector<Polyline> out;
  Polyline run{line.front()};
  for (std::size_t k = 0; k + 1 < line.size(); ++k) {
    const bool cut = (k + 1) % kRunSegments == 0 && k + 2 < line.size();
    if (!cut) {
      run.push_back(line[k + 1]);
      continue;
    }
    const Vec2 mid = 0.5 * (line[k] + line[k + 1]);
    run.push_back(mid);
    out.push_back(std::move(run));
    run = {mid, line[k + 1]};
  }
  out.push_back(std::move(run));
  return out;
}

Polyline offsetRun(const Polyline& line, double left_m, const OffsetOptions& options) {
  Geos geos;
  GEOSGeometry* centre = geos.line(line);
  GEOSGeometry* offset =
      geos.own(GEOSOffsetCurve_r(geos.handle(), centre, left_m, options.quadrant_segments,
                                 GEOSBUF_JOIN_MITRE, options.miter_limit));
  std::vector<Piece> pieces;
  const int n = GEOSGetNumGeometries_r(geos.handle(), offset);
  for (int i = 0; i < n; ++i) {
    Polyline v = geos.vertices(GEOSGetGeometryN_r(geos.handle(), offset, i));
    if (v.size() >= 2 && length2d(v) > 0.0) pieces.push_back(orientAlong(geos, centre, v));
  }
  std::sort(pieces.begin(), pieces.end(),
            [](const Piece& a, const Piece& b) { return a.chainage < b.chainage; });
  Polyline out;
  for (const auto& p : pieces) out.insert(out.end(), p.vertices.begin(), p.vertices.end());
  return out;
}
}  // namespace

Polyline offsetLeft(const Polyline& line, double left_m, const OffsetOptions& options) {
  if (line.size() < 2 || length2d(line) <= 0.0) {
    throw std::invalid_argument("an offset needs a line with 2 distinct vertices");
  }
  if (left_m == 0.0) return line;  // the centre-line itself (GEOS returns nothing for 0)
  Polyline out;
  for (const auto& run : runs(line)) {
    if (length2d(run) <= 0.0) continue;
    for (const auto& p : offsetRun(run, left_m, options)) {
      if (out.empty() || (p - out.back()).norm() > 1e-6) out.push_back(p);
    }
  }
  if (out.size() < 2) throw std::invalid_argument("GEOS returned an empty offset line");
  return out;
}

}  // namespace ommgps::geo
