#pragma once
// Counts of recoverable input defects (a record skipped, a value clamped), by kind, with the
// first place each kind was seen, so readers never skip silently and callers can report.

#include <map>
#include <string>

namespace ommgps {

class DefectTally {
 public:
  struct Entry {
    long count = 0;
    long first_line = 0;  // 0 where lines do not apply
  };

  void add(const std::string& kind, long line = 0);
  // Adds every entry of other, its kinds prefixed (e.g. "odometer: ").
  void merge(const DefectTally& other, const std::string& prefix = "");
  long count(const std::string& kind) const;
  long total() const;
  bool empty() const { return entries_.empty(); }
  const std::map<std::string, Entry>& entries() const { return entries_; }
  // "3 repeated time (first at line 17); 1 odometer reset (first at line 90)"
  std::string summary() const;

 private:
  std::map<std::string, Entry> entries_;
};

}  // namespace ommgps
