#pragma once
// Column names of the trip CSV files (odometer, beacons, truth): one place for the writers
// and the readers. A `time` is ISO 8601; without a zone it is GPS time (GpsTime::iso()).

namespace ommgps::io::trip_csv {

inline constexpr const char* kTime = "time";
// Odometer: time plus one of these, cumulative.
inline constexpr const char* kDistance = "distance_m";  // metres
inline constexpr const char* kCount = "count";          // pulses (pulses per metre elsewhere)
// Beacons: id, detection time, position in the route's CRS.
inline constexpr const char* kId = "id";
inline constexpr const char* kX = "x";
inline constexpr const char* kY = "y";
// Truth: time, x, y, z (road surface height) in the route's CRS, then the simulator's extras.
inline constexpr const char* kZ = "z";
inline constexpr const char* kChainage = "chainage_m";  // along the offset route line
inline constexpr const char* kSpeed = "speed_mps";
inline constexpr const char* kOdometerScale =
    "odometer_scale";  // true C: metres per odometer metre

}  // namespace ommgps::io::trip_csv
