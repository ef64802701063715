#include "ommgps/core/defect_tally.hpp"

namespace ommgps {

void DefectTally::add(const std::string& kind, long line) {
  Entry& e = entries_[kind];
  if (e.count++ == 0) e.first_line = line;
}

void DefectTally::merge(const DefectTally& other, const std::string& prefix) {
  for (const auto& [kind, e] : other.entries_) {
    Entry& mine = entries_[prefix + kind];
    if (mine.count == 0) mine.first_line = e.first_line;
    mine.count += e.count;
  }
}

long DefectTally::count(const std::string& kind) const {
  const auto it = entries_.find(kind);
  return it == entries_.end() ? 0 : it->second.count;
}

long DefectTally::total() const {
  long n = 0;
  for (const auto& [kind, e] : entries_) n += e.count;
  return n;
}

std::string DefectTally::summary() const {
  std::string out;
  for (const auto& [kind, e] : entries_) {
    if (!out.empty()) out += "; ";
    out += std::to_string(e.count) + " " + kind;
    if (e.first_line > 0) out += " (first at line " + std::to_string(e.first_line) + ")";
  }
  return out;
}

}  // namespace ommgps
