#pragma once
// Position fixes from a point layer OGR reads (GPX track points, GeoPackage, GeoJSON,
// shapefile ...): the point geometry, transformed to WGS84, and a time field. Features are
// read in their stored order, which must be increasing in time.

#include <memory>
#include <optional>
#include <string>

#include "ommgps/core/defect_tally.hpp"
#include "ommgps/gnss/position_fix.hpp"

namespace ommgps::io {

class FixLayerReader {
 public:
  // GPX files read their "track_points" layer; other files their first point layer.
  // InputError naming the file and layer for an unreadable file, no point layer, no time
  // field, a layer without CRS.
  FixLayerReader(const std::string& path, const std::string& time_field = "time");
  ~FixLayerReader();
  FixLayerReader(FixLayerReader&&) noexcept;

  bool next(gnss::PositionFix& out);
  const DefectTally& defects() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace ommgps::io
