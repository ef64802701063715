#include "ommgps/simulation/urban_canyon.hpp"

#include <algorithm>
#include <cmath>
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

std::vector<Block> randomSide(const CanyonOptions& o, double length_m,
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
    const double height =
        std::max(o.wall_height_min_m, rng.normal(o.wall_height_mean_m, o.wall_height_sd_m));
    const double setback = std::max(o.setback_min_m, rng.normal(o.setback_mean_m, o.setback_sd_m));
    if (end > s) side.push_back({s, end, height, setback});
    s = next;
  }
  return side;
}

}  // namespace

UrbanCanyon::UrbanCanyon(std::vector<Block> left, std::vector<Block> right, bool reflections)
    : left_(std::move(left)), right_(std::move(right)), reflections_(reflections) {}

UrbanCanyon UrbanCanyon::generate(const CanyonOptions& options, double length_m,
                                  const std::vector<double>& junction_chainages_m, Rng& rng) {
  std::vector<double> junctions = junction_chainages_m;
  std::sort(junctions.begin(), junctions.end());
  auto left = randomSide(options, length_m, junctions, rng);
  auto right = randomSide(options, length_m, junctions, rng);
  return UrbanCanyon(std::move(left), std::move(right), options.reflections > 0.5);
}

SignalPath UrbanCanyon::trace(const AntennaPose& pose, double azimuth, double elevation) const {
  const double rel = azimuth - pose.street_azimuth;
  const Ray ray{std::cos(rel), -std::sin(rel), std::tan(elevation)};
  const double s0 = pose.chainage_m, y0 = pose.lateral_m, z0 = pose.height_m;
  const bool toward_left = ray.lateral > 0.0;
  const auto& near_side = toward_left ? left_ : right_;
  const auto& far_side = toward_left ? right_ : left_;
  const double near_sign = toward_left ? kLeft : kRight;
  if (!stops(firstFacade(near_side, near_sign, s0, y0, ray), z0, ray)) return {};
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
