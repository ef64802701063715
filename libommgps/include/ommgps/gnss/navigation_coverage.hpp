#pragma once
// Whether navigation data and observations fit together. Broadcast records serve a few
// hours around their toe (EphemerisSelection), so observations outside that span have no
// satellite at all: without this check a wrong-day navigation file solves nothing and says
// nothing. Both spans are named in the messages, in GPST.

#include <optional>
#include <string>
#include <vector>

#include "ommgps/gnss/navigation_store.hpp"
#include "ommgps/gnss/observation.hpp"
#include "ommgps/gnss/rinex_observation_reader.hpp"

namespace ommgps::gnss {

// Follows the epochs of one observation file against the navigation data of a run.
class CoverageWatch {
 public:
  // InputError when the header lists none of `systems` (naming those it lists), when the
  // navigation files hold no record of them, or when TIME OF FIRST OBS is past the end of
  // the navigation coverage.
  CoverageWatch(const NavigationStore& nav, const RinexObservationHeader& header,
                std::string observations, std::vector<std::string> navigation,
                std::vector<System> systems);

  void observe(const GpsTime& epoch);
  // After the last epoch: InputError when no epoch lay in the coverage; a warning naming
  // both spans when only some did; "" when all did (or there was no epoch).
  std::string finish() const;

  const TimeSpan& coverage() const { return coverage_; }

 private:
  std::string bothSpans(const std::string& observed) const;

  std::string observations_, navigation_, systems_;
  TimeSpan coverage_;
  std::optional<TimeSpan> observed_;
};

// "G,E" for a list of systems.
std::string systemsText(const std::vector<System>& systems);

}  // namespace ommgps::gnss
