#include "ommgps/geo/polyline.hpp"

#include <algorithm>
#include <limits>

namespace ommgps::geo {
namespace {
// Where the next part goes: at the chain's head or tail, flipped or not, and how far it is.
struct Attachment {
  std::size_t part = 0;
  bool at_tail = true;
  bool flip = false;
  double gap = std::numeric_limits<double>::infinity();
};

Attachment nearestAttachment(const std::vector<Polyline>& parts, const std::vector<bool>& used,
                             const Polyline& chain) {
  Attachment best;
  for (std::size_t p = 0; p < parts.size(); ++p) {
    if (used[p]) continue;
    const Vec2& first = parts[p].front();
    const Vec2& last = parts[p].back();
    const Attachment options[] = {{p, true, false, (first - chain.back()).norm()},
                                  {p, true, true, (last - chain.back()).norm()},
                                  {p, false, false, (last - chain.front()).norm()},
                                  {p, false, true, (first - chain.front()).norm()}};
    for (const auto& o : options) {
      if (o.gap < best.gap) best = o;
    }
  }
  return best;
}

// Appends `part` to `chain`, merging a joint vertex the two share.
void appendPart(Polyline& chain, const Polyline& part) {
  auto begin = part.begin();
  if (!chain.empty() && chain.back() == *begin) ++begin;
  chain.insert(chain.end(), begin, part.end());
}
}  // namespace

JoinedLine joinInTravelOrder(const std::vector<Polyline>& input, bool reverse) {
  std::vector<Polyline> parts;
  for (const auto& p : input) {
    if (!p.empty()) parts.push_back(p);
  }
  JoinedLine out;
  out.parts = parts.size();
  if (parts.empty()) return out;
  std::vector<bool> used(parts.size(), false);
  used[0] = true;
  out.vertices = parts[0];
  for (std::size_t n = 1; n < parts.size(); ++n) {
    const Attachment a = nearestAttachment(parts, used, out.vertices);
    used[a.part] = true;
    Polyline part = parts[a.part];
    if (a.flip) {
      std::reverse(part.begin(), part.end());
      ++out.reversed_parts;
    }
    out.max_gap_m = std::max(out.max_gap_m, a.gap);
    if (a.at_tail) {
      appendPart(out.vertices, part);
    } else {
      appendPart(part, out.vertices);
      out.vertices = std::move(part);
    }
  }
  if (reverse) std::reverse(out.vertices.begin(), out.vertices.end());
  return out;
}

double length2d(const Polyline& line) {
  double total = 0.0;
  for (std::size_t k = 1; k < line.size(); ++k) total += (line[k] - line[k - 1]).norm();
  return total;
}

}  // namespace ommgps::geo
