#pragma once
// Recoverable defects met while reading a RINEX file: each is skipped, counted here and
// reported by the caller, never silently dropped. Structural errors throw InputError.

#include <map>
#include <string>
#include <string_view>

namespace ommgps::gnss {

enum class RinexDefect {
  UnknownObservationCode,    // a header code that is no RINEX 2 name or RINEX 3 code
  CodeNotForSystem,          // a RINEX 2 value under a name that means nothing for its system
  BadObservationValue,       // an observation field that is not a number (signal skipped)
  UnknownSatelliteSystem,    // a satellite whose system letter is not known (satellite skipped)
  SystemWithoutObsTypes,     // a RINEX 3 satellite of a system the header lists no types for
  DuplicateSatellite,        // the same satellite twice in one epoch (first kept)
  EpochOutOfOrder,           // an epoch not later than the one before (kept, as read)
  UnsupportedNavigationSystem,  // SBAS / NavIC broadcast records (skipped)
  BadNavigationRecord,       // a navigation record with a field that is not a number (skipped)
  TruncatedNavigationRecord, // a navigation record with too few lines (skipped)
};

// Plain-words name of a kind, e.g. "epochs out of order".
const char* describe(RinexDefect kind);

class RinexDefectTally {
 public:
  struct Entry {
    long count = 0;
    long first_line = 0;       // line of the first occurrence in the file
    std::string first_detail;  // what was found there, e.g. "code 'L9'"
  };

  void record(RinexDefect kind, long line, std::string_view detail);

  long count(RinexDefect kind) const;
  long firstLine(RinexDefect kind) const;  // 0 where the kind never occurred
  long total() const;
  bool empty() const { return entries_.empty(); }
  const std::map<RinexDefect, Entry>& entries() const { return entries_; }

  // One line per kind: "<source>: 3 epochs out of order (first at line 120: ...)".
  std::string summary(const std::string& source) const;

 private:
  std::map<RinexDefect, Entry> entries_;
};

}  // namespace ommgps::gnss
