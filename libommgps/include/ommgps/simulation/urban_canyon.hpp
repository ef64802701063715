#pragma once
// Building walls along both sides of the route's streets, per block, and what they do to a
// satellite signal: pass it (line of sight), stop it, or let it through as a reflection off
// the opposite wall (non-line-of-sight, with the extra path the mirror geometry gives).
//
// The walls follow the route: the route is a chain of streets, one per straight stretch
// between its turns, each with a height and a width of its own around which its blocks vary.
// At the antenna the street is taken as locally straight, in the direction of travel there
// (AntennaPose::street_azimuth): facades are vertical planes parallel to the centre-line at a
// setback per block, blocks cover chainage intervals of the centre-line, and gaps between
// blocks are junctions and side streets. A signal is judged by its azimuth relative to the
// street: one arriving along the street passes between the walls, one from across it meets a
// facade. So where the route turns, the satellites it sees change. Where a street ends at a
// turn, the far facade of the street it turns into closes the view ahead (and likewise
// behind, at its start): an end wall that blocks, and never reflects.

#include <vector>

#include "ommgps/simulation/random.hpp"

namespace ommgps::sim {

struct CanyonOptions {
  double wall_height_mean_m = 26.0;      // m, mean building height (central London) [R]
  double wall_height_sd_m = 5.0;         // m, block-to-block height spread in a street [R]
  double wall_height_min_m = 10.0;       // m, lowest block [R]
  double setback_mean_m = 10.0;          // m, centre-line to facade (Oxford St ~ 20 m wide) [R]
  double setback_sd_m = 1.0;             // m, block-to-block setback spread in a street [R]
  double setback_min_m = 6.0;            // m, narrowest half-width (must clear the bus) [R]
  double block_length_mean_m = 100.0;    // m, facade length between gaps [R]
  double block_length_sd_m = 40.0;       // m [R]
  double block_length_min_m = 15.0;      // m [R]
  double side_street_probability = 0.2;  // share of block ends that open on a side street [R]
  double junction_gap_m = 14.0;          // m, width of a side street or junction opening [R]
  double reflections = 1.0;              // 1 = model NLOS reflections off the opposite wall [R]
  double street_height_sd_m = 6.0;       // m, street-to-street spread of the mean height [R]
  double street_setback_sd_m = 2.5;      // m, street-to-street spread of the half-width [R]
};

// One straight stretch of the route between turns: its blocks' mean height and setback.
struct Street {
  double start_m = 0.0, end_m = 0.0;  // centre-line chainage
  double height_m = 0.0;              // m, mean building height
  double setback_m = 0.0;             // m, mean centre-line to facade distance
};

struct Block {
  double start_m = 0.0;    // centre-line chainage where the facade starts
  double end_m = 0.0;      // ... and ends (> start)
  double height_m = 0.0;   // above the road surface
  double setback_m = 0.0;  // perpendicular distance of the facade from the centre-line
};

// Where the antenna is in the street: along-street chainage of the centre-line, lateral
// offset (positive to the left of travel), height above the road, street azimuth.
struct AntennaPose {
  double chainage_m = 0.0;
  double lateral_m = 0.0;
  double height_m = 0.0;
  double street_azimuth = 0.0;  // rad, clockwise from grid north, direction of travel
};

enum class PathKind { LineOfSight, Reflected, Blocked };

struct SignalPath {
  PathKind kind = PathKind::LineOfSight;
  double extra_path_m = 0.0;  // reflected only: reflected minus direct path length
};

class UrbanCanyon {
 public:
  UrbanCanyon() = default;  // open sky
  // Blocks of each side, in any order; they must not overlap within a side. streets: in
  // chainage order, each ending where the next starts; their ends between two streets are
  // the turns that carry end walls (none with fewer than two streets).
  UrbanCanyon(std::vector<Block> left, std::vector<Block> right, bool reflections = true,
              std::vector<Street> streets = {});

  // Seeded random streets between the turn chainages, and blocks over [0, length_m] around
  // each street's height and setback, with gaps forced at the turns and junction chainages.
  static UrbanCanyon generate(const CanyonOptions& options, double length_m,
                              const std::vector<double>& turn_chainages_m,
                              const std::vector<double>& junction_chainages_m, Rng& rng);

  // azimuth (clockwise from north) and elevation of the satellite, rad.
  SignalPath trace(const AntennaPose& pose, double azimuth, double elevation) const;

  const std::vector<Block>& left() const { return left_; }
  const std::vector<Block>& right() const { return right_; }
  const std::vector<Street>& streets() const { return streets_; }

 private:
  std::vector<Block> left_, right_;
  bool reflections_ = true;
  std::vector<Street> streets_;
};

}  // namespace ommgps::sim
