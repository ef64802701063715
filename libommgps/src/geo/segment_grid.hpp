#pragma once
// Private to geo: a uniform grid of segment buckets, so that finding the segment nearest to
// a point visits only the cells around it (sub-linear in the route's length).

#include <cstddef>
#include <functional>
#include <vector>

#include "ommgps/geo/polyline.hpp"

namespace ommgps::geo::detail {

class SegmentGrid {
 public:
  SegmentGrid() = default;
  // Indexes segments k = (v[k], v[k+1]) of non-zero length.
  explicit SegmentGrid(const Polyline& v);

  // Calls visit(k) for the segments in rings of cells around p, nearest rings first, until
  // the best distance visit returns is no larger than the distance to any cell not yet
  // visited. visit returns the best distance found so far (infinity while there is none).
  // A segment spanning several cells may be visited more than once.
  void search(const Vec2& p, const std::function<double(std::size_t)>& visit) const;

 private:
  void visitCell(int i, int j, const std::function<double(std::size_t)>& visit, double& best) const;

  Vec2 origin_{0.0, 0.0};
  double cell_ = 1.0;
  int nx_ = 0, ny_ = 0;
  std::vector<std::vector<std::size_t>> cells_;
};

}  // namespace ommgps::geo::detail
