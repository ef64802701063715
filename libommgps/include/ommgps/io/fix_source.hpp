#pragma once
// A stream of position fixes from a file, whatever its format: NMEA (.nmea, .log, .txt),
// CSV with time,lat,lon (.csv), or any point layer OGR reads with a time field (GPX track
// points, GeoPackage, GeoJSON ...).

#include <memory>
#include <string>

#include "ommgps/core/defect_tally.hpp"
#include "ommgps/gnss/position_fix.hpp"

namespace ommgps::io {

class FixSource {
 public:
  virtual ~FixSource() = default;
  virtual bool next(gnss::PositionFix& out) = 0;
  virtual const DefectTally& defects() const = 0;
};

// Picks the reader by extension. time_field: for vector layers, the field holding the time
// ("time" by default, as in GPX). InputError for an unreadable file or unknown format.
std::unique_ptr<FixSource> openFixSource(const std::string& path,
                                         const std::string& time_field = "time");

}  // namespace ommgps::io
