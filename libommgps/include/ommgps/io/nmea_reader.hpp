#pragma once
// NMEA 0183 position fixes from GGA (position, height, satellites, HDOP) and RMC (date, and
// the position where a log has no GGA). Any talker (GP, GN, GL, GA, GB, BD). Lines may carry
// a prefix or suffix around the sentence (Android GnssLogger "NMEA,$..*hh,ms"). Sentences
// that are binary, fail their checksum or are malformed are skipped and counted.

#include <deque>
#include <fstream>
#include <optional>
#include <string>

#include "ommgps/core/defect_tally.hpp"
#include "ommgps/gnss/position_fix.hpp"

namespace ommgps::io {

class NmeaReader {
 public:
  // utc_date: the day of the first fix, for logs whose sentences carry no date (GGA only);
  // RMC dates take over once seen.
  explicit NmeaReader(const std::string& path, std::optional<CalendarTime> utc_date = {});
  // The next fix in time order; false at the end. Times are UTC in NMEA, returned in GPST.
  bool next(gnss::PositionFix& out);
  const DefectTally& defects() const { return defects_; }

 private:
  void readSentence(const std::string& line);
  bool handleGga(const std::string& body, gnss::PositionFix& out);
  bool handleRmc(const std::string& body, gnss::PositionFix& out);
  std::optional<GpsTime> timeOfDay(const std::string& hhmmss);

  std::string path_;
  std::ifstream in_;
  long line_ = 0;
  std::optional<CalendarTime> date_;  // UTC date from the last RMC
  std::optional<double> last_seconds_of_day_;
  std::optional<GpsTime> last_emitted_;
  bool seen_gga_ = false;
  std::optional<gnss::PositionFix> pending_rmc_;
  std::deque<gnss::PositionFix> ready_;
  DefectTally defects_;
};

}  // namespace ommgps::io
