#include "ommgps/simulation/urban_canyon.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>

namespace ommgps::sim {
namespace {

constexpr double kLeft = 1.0, kRight = -1.0;  // lateral sign of each street side
constexpr double kMargin = 150.0;  // m of buildings beyond both route ends, for rays looking out

// A horizontal direction in the street frame and the rise per metre of horizontal range.
struct Ray {
  double along = 0.0, lateral = 0.0, tan_el = 0.0;
};

struct Hit {
  const Block* block = nullptr;
  double range = 0.0;  // horizontal distance from the ray's origin to the facade
};

// The nearest facade of one side that a ray from (s0, y0) crosses.
std::optional<Hit> firstFacade(const std::vector<Block>& side, double sign, double s0, double y0,
                               const Ray& ray) {
  const double toward = ray.lateral * sign;
  if (toward <= 1e-12) return std::nullopt;
  std::optional<Hit> best;
  for (const Block& b : side) {
    const double range = (b.setback_m - sign * y0) / toward;
    if (range <= 0.0 || (best && range >= best->range)) continue;
    const double along = s0 + range * ray.along;
    if (along >= b.start_m && along <= b.end_m) best = Hit{&b, range};
  }
  return best;
}

// True when a side's first facade on the ray stands above the ray where it is crossed.
bool stops(const std::optional<Hit>& hit, double z0, const Ray& ray) {
  return hit && z0 + hit->range * ray.tan_el < hit->block->height_m;
}

// The street a chainage is on (the first or last beyond the route's ends); streets non-empty.
size_t streetIndex(const std::vector<Street>& streets, double s) {
  size_t i = 0;
  while (i + 1 < streets.size() && s >= streets[i].end_m) ++i;
  return i;
}

// True where the end wall ahead (or behind) of the ray's street stops it within max_range:
// the far facade of the next (previous) street, across this street's width.
bool endWallStops(const std::vector<Street>& streets, double s0, double y0, double z0,
                  const Ray& ray, double max_range) {
  if (streets.size() < 2 || std::fabs(ray.along) < 1e-12) return false;
  const size_t i = streetIndex(streets, s0);
  const bool ahead = ray.along > 0.0;
  if (ahead ? i + 1 == streets.size() : i == 0) return false;
  const Street& here = streets[i];
  const Street& beyond = streets[ahead ? i + 1 : i - 1];
  const double wall_s = ahead ? here.end_m + beyond.setback_m : here.start_m - beyond.setback_m;
  const double range = (wall_s - s0) / ray.along;
  if (range <= 0.0 || range >= max_range) return false;
  return std::fabs(y0 + range * ray.lateral) <= here.setback_m &&
         z0 + range * ray.tan_el < beyond.height_m;
}

std::vector<Street> randomStreets(const CanyonOptions& o, double length_m,
                                  std::vector<double> turns, Rng& rng) {
  turns.erase(std::remove_if(turns.begin(), turns.end(),
                             [&](double s) { return s <= 0.0 || s >= length_m; }),
              turns.end());
  turns.push_back(length_m);
  std::vector<Street> streets;
  double start = 0.0;
  for (const double end : turns) {
    const double height =
        std::max(o.wall_height_min_m, rng.normal(o.wall_height_mean_m, o.street_height_sd_m));
    const double setback =
        std::max(o.setback_min_m, rng.normal(o.setback_mean_m, o.street_setback_sd_m));
    streets.push_back({start, end, height, setback});
    start = end;
  }
  return streets;
}

std::vector<Block> randomSide(const CanyonOptions& o, double length_m,
                              const std::vector<Street>& streets,
                              const std::vector<double>& junctions, Rng& rng) {
  std::vector<Block> side;
  const double half_gap = 0.5 * o.junction_gap_m;
  auto next_junction = junctions.begin();
  for (double s = -kMargin; s < length_m + kMargin;) {
    double end =
        s + std::max(o.block_length_min_m, rng.normal(o.block_length_mean_m, o.block_length_sd_m));
    double next = end + (rng.chance(o.side_street_probability) ? o.junction_gap_m : 0.0);
    while (next_junction != junctions.end() && *next_junction + half_gap <= s) ++next_junction;
    if (next_junction != junctions.end() && *next_junction - half_gap < end) {
      end = *next_junction - half_gap;
      next = *next_junction + half_gap;
    }
    const Street& street = streets[streetIndex(streets, s)];
    const double height =
        std::max(o.wall_height_min_m, rng.normal(street.height_m, o.wall_height_sd_m));
    const double setback = std::max(o.setback_min_m, rng.normal(street.setback_m, o.setback_sd_m));
    if (end > s) side.push_back({s, end, height, setback});
    s = next;
  }
  return side;
}

}  // namespace

UrbanCanyon::UrbanCanyon(std::vector<Block> left, std::vector<Block> right, bool reflections,
                         std::vector<Street> streets)
    : left_(std::move(left)),
      right_(std::move(right)),
      reflections_(reflections),
      streets_(std::move(streets)) {}

UrbanCanyon UrbanCanyon::generate(const CanyonOptions& options, double length_m,
                                  const std::vector<double>& turn_chainages_m,
                                  const std::vector<double>& junction_chainages_m, Rng& rng) {
  std::vector<double> turns = turn_chainages_m, junctions = junction_chainages_m;
  std::sort(turns.begin(), turns.end());
  junctions.insert(junctions.end(), turns.begin(), turns.end());
  std::sort(junctions.begin(), junctions.end());
  Rng street_rng = rng.fork("streets");
  auto streets = randomStreets(options, length_m, turns, street_rng);
  auto left = randomSide(options, length_m, streets, junctions, rng);
  auto right = randomSide(options, length_m, streets, junctions, rng);
  return UrbanCanyon(std::move(left), std::move(right), options.reflections > 0.5,
                     std::move(streets));
}

SignalPath UrbanCanyon::trace(const AntennaPose& pose, double azimuth, double elevation) const {
  const double rel = azimuth - pose.street_azimuth;
  const Ray ray{std::cos(rel), -std::sin(rel), std::tan(elevation)};
  const double s0 = pose.chainage_m, y0 = pose.lateral_m, z0 = pose.height_m;
  const bool toward_left = ray.lateral > 0.0;
  const auto& near_side = toward_left ? left_ : right_;
  const auto& far_side = toward_left ? right_ : left_;
  const double near_sign = toward_left ? kLeft : kRight;
  const auto near = firstFacade(near_side, near_sign, s0, y0, ray);
  const bool near_stops = stops(near, z0, ray);
  const double near_range = near_stops ? near->range : std::numeric_limits<double>::infinity();
  if (endWallStops(streets_, s0, y0, z0, ray, near_range)) return {PathKind::Blocked, 0.0};
  if (!near_stops) return {};
  if (!reflections_) return {PathKind::Blocked, 0.0};

  // The wave reaches the antenna off the far facade: the same elevation, mirrored azimuth.
  const Ray mirrored{ray.along, -ray.lateral, ray.tan_el};
  const auto mirror = firstFacade(far_side, -near_sign, s0, y0, mirrored);
  if (!mirror || !stops(mirror, z0, mirrored)) return {PathKind::Blocked, 0.0};
  // Its incoming leg is the direct ray of the antenna's mirror image in that facade.
  const double facade_y = -near_sign * mirror->block->setback_m;
  const double image_y = 2.0 * facade_y - y0;
  if (stops(firstFacade(near_side, near_sign, s0, image_y, ray), z0, ray)) {
    return {PathKind::Blocked, 0.0};
  }
  const double extra =
      2.0 * std::fabs(facade_y - y0) * std::fabs(ray.lateral) * std::cos(elevation);
  return {PathKind::Reflected, extra};
}

}  // namespace ommgps::sim
