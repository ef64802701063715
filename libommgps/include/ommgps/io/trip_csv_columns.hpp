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
inline constexpr const char* kChainage = "chainage_m";  // 3D, along the offset route line
inline constexpr const char* kSpeed = "speed_mps";
// The true odometer factor C: truth metres per odometer metre.
inline constexpr const char* kOdometerScale = "odometer_scale";
// The antenna in WGS84 ECEF (m), to score GNSS solutions without a CRS transform.
inline constexpr const char* kAntennaEcef[3] = {"antenna_ecef_x", "antenna_ecef_y",
                                                "antenna_ecef_z"};

}  // namespace ommgps::io::trip_csv
