#include "segment_grid.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace ommgps::geo::detail {

SegmentGrid::SegmentGrid(const Polyline& v) {
  Vec2 lo = v.front(), hi = v.front();
  for (const auto& p : v) {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  const std::size_t segments = v.size() - 1;
  // Cells about one mean segment long, but no more than ~4 per segment so memory stays linear.
  const Vec2 size = hi - lo;
  cell_ = std::max({length2d(v) / static_cast<double>(segments),
                    std::sqrt(size.x() * size.y() / (4.0 * static_cast<double>(segments))), 1e-3});
  origin_ = lo;
  nx_ = static_cast<int>(size.x() / cell_) + 1;
  ny_ = static_cast<int>(size.y() / cell_) + 1;
  cells_.resize(static_cast<std::size_t>(nx_) * ny_);
  for (std::size_t k = 0; k < segments; ++k) {
    if (v[k] == v[k + 1]) continue;
    const Vec2 a = (v[k].cwiseMin(v[k + 1]) - origin_) / cell_;
    const Vec2 b = (v[k].cwiseMax(v[k + 1]) - origin_) / cell_;
    for (int j = static_cast<int>(a.y()); j <= std::min(static_cast<int>(b.y()), ny_ - 1); ++j) {
      for (int i = static_cast<int>(a.x()); i <= std::min(static_cast<int>(b.x()), nx_ - 1); ++i) {
        cells_[static_cast<std::size_t>(j) * nx_ + i].push_back(k);
      }
    }
  }
}

void SegmentGrid::visitCell(int i, int j, const std::function<double(std::size_t)>& visit,
                            double& best) const {
  if (i < 0 || j < 0 || i >= nx_ || j >= ny_) return;
  for (std::size_t k : cells_[static_cast<std::size_t>(j) * nx_ + i]) best = visit(k);
}

void SegmentGrid::search(const Vec2& p, const std::function<double(std::size_t)>& visit) const {
  const Vec2 q = (p - origin_) / cell_;
  const int ci = static_cast<int>(std::floor(q.x())), cj = static_cast<int>(std::floor(q.y()));
  // The first ring that reaches the grid, visited as a full block.
  const int r0 = std::max({0, ci - (nx_ - 1), -ci, cj - (ny_ - 1), -cj});
  double best = std::numeric_limits<double>::infinity();
  for (int j = std::max(0, cj - r0); j <= std::min(ny_ - 1, cj + r0); ++j) {
    for (int i = std::max(0, ci - r0); i <= std::min(nx_ - 1, ci + r0); ++i) {
      visitCell(i, j, visit, best);
    }
  }
  for (int r = r0;; ++r) {
    if (r > r0) {
      for (int i = ci - r; i <= ci + r; ++i) {
        visitCell(i, cj - r, visit, best);
        visitCell(i, cj + r, visit, best);
      }
      for (int j = cj - r + 1; j <= cj + r - 1; ++j) {
        visitCell(ci - r, j, visit, best);
        visitCell(ci + r, j, visit, best);
      }
    }
    const bool covers_all = ci - r <= 0 && cj - r <= 0 && ci + r >= nx_ - 1 && cj + r >= ny_ - 1;
    // Distance from p to the outside of the block of cells visited so far.
    const double margin = cell_ * std::min({q.x() - (ci - r), (ci + r + 1) - q.x(),
                                            q.y() - (cj - r), (cj + r + 1) - q.y()});
    if (covers_all || best <= margin) return;
  }
}

}  // namespace ommgps::geo::detail
