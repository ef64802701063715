#pragma once
// The one rule for time order in streamed trip files: times must increase; a repeated time
// is skipped and counted, a time going backwards is an error naming the line.

#include <optional>

#include "ommgps/core/defect_tally.hpp"
#include "ommgps/io/csv_table.hpp"

namespace ommgps::io {

// True if the row at time t is to be used; updates last. Throws InputError when t < last.
bool acceptNextTime(const CsvTable& table, const GpsTime& t, std::optional<GpsTime>& last,
                    DefectTally& defects);

}  // namespace ommgps::io
