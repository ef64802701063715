#pragma once
// The broadcast records of one or more navigation files, indexed by satellite, and the
// choice of the record to use at a given time (ALGORITHMS.md 7.2 "Ephemeris selection").

#include <map>
#include <optional>
#include <string>
#include <vector>

#include "ommgps/gnss/ephemeris.hpp"

namespace ommgps::gnss {

struct EphemerisSelection {
  double gps_max_age_s = 7200.0;       // s, |t - toe| limit, GPS/QZSS (2 h fit) [S]
  double galileo_max_age_s = 14400.0;  // s, Galileo nominal validity 4 h [S]
  double beidou_max_age_s = 21600.0;   // s, BeiDou (hourly updates, RTKLIB limit 6 h) [S]
  double glonass_max_age_s = 1800.0;   // s, GLONASS tb spacing 30 min [S]
  bool require_healthy = true;         // skip records with non-zero health [S]
  bool galileo_prefer_inav = true;     // E1 users take I/NAV clocks before F/NAV [S]
};

// A closed interval of GPST.
struct TimeSpan {
  GpsTime first, last;
};

class NavigationStore {
 public:
  explicit NavigationStore(EphemerisSelection selection = {});
  explicit NavigationStore(const NavigationData& data, EphemerisSelection selection = {});

  // Adds the records and header parameters of another file; the first Klobuchar set wins.
  void add(const NavigationData& data);

  // The record to use at GPST t, or nullptr where none is healthy and young enough.
  const KeplerEphemeris* kepler(const SatId& sat, const GpsTime& t) const;
  const GlonassEphemeris* glonass(const SatId& sat, const GpsTime& t) const;

  const std::optional<KlobucharParameters>& klobuchar() const { return klobuchar_; }
  const std::optional<KlobucharParameters>& beidouKlobuchar() const { return beidou_klobuchar_; }
  // GLONASS frequency channel of a slot (from its records), if known.
  std::optional<int> glonassFrequencyNumber(int slot) const;

  // From the earliest toe less the system's maximum age to the latest toe plus it: where a
  // record of `system` can serve some satellite. nullopt without a record of the system.
  std::optional<TimeSpan> coverage(System system) const;

  // The satellites of `system` none of whose records may be used for their signal health
  // (require_healthy), as "E14 (E1-B signal in test (HS 3))"; empty when there are none.
  std::vector<std::string> unhealthy(System system) const;

  std::size_t keplerCount() const;
  std::size_t glonassCount() const;
  const EphemerisSelection& selection() const { return selection_; }

 private:
  double maxAge(System system) const;

  EphemerisSelection selection_;
  std::map<SatId, std::vector<KeplerEphemeris>> kepler_;    // sorted by toe
  std::map<SatId, std::vector<GlonassEphemeris>> glonass_;  // sorted by toe
  std::optional<KlobucharParameters> klobuchar_, beidou_klobuchar_;
};

}  // namespace ommgps::gnss
