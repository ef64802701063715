#include "ommgps/gnss/navigation_store.hpp"

#include <algorithm>
#include <cmath>

#include "ommgps/gnss/ephemeris_kepler.hpp"

namespace ommgps::gnss {
namespace {

// GPS/QZSS: IODE must equal the 8 low bits of IODC of the same data set (IS-GPS-200
// 20.3.4.4); a mismatch is a record caught mid-upload.
bool issueOfDataConsistent(const KeplerEphemeris& e) {
  if (e.sat.system != System::Gps && e.sat.system != System::Qzss) return true;
  return e.iode == (e.iodc & 0xFF);
}

template <typename Record>
void insertSorted(std::vector<Record>& list, const Record& r) {
  const auto at = std::upper_bound(list.begin(), list.end(), r,
                                   [](const Record& a, const Record& b) { return a.toe < b.toe; });
  list.insert(at, r);
}

// The closest toe within max_age among the records accepted by `usable`; the later one in
// the list on a tie (it is the newer upload of the same fit). The list is sorted by toe, so
// the search starts where t falls and walks outwards only while a record can still win:
// every satellite is looked up at every epoch.
template <typename Record, typename Usable>
const Record* closest(const std::vector<Record>& list, const GpsTime& t, double max_age,
                      Usable usable) {
  const auto split = std::lower_bound(
      list.begin(), list.end(), t, [](const Record& r, const GpsTime& at) { return r.toe < at; });
  const Record* best = nullptr;
  double best_age = max_age;
  for (auto it = split; it != list.end(); ++it) {  // toe >= t: ages grow, the last equal wins
    const double age = std::fabs(t - it->toe);
    if (age > best_age) break;
    if (usable(*it)) {
      best = &*it;
      best_age = age;
    }
  }
  // toe < t: ages grow backwards; the first usable one met wins if it is strictly closer
  // than the best after t (that one is later in the list).
  for (auto it = split; it != list.begin();) {
    --it;
    const double age = std::fabs(t - it->toe);
    if (best ? age >= best_age : age > best_age) break;
    if (usable(*it)) return &*it;
  }
  return best;
}

}  // namespace

NavigationStore::NavigationStore(EphemerisSelection selection) : selection_(selection) {}

NavigationStore::NavigationStore(const NavigationData& data, EphemerisSelection selection)
    : selection_(selection) {
  add(data);
}

void NavigationStore::add(const NavigationData& data) {
  for (const auto& e : data.kepler) {
    if (issueOfDataConsistent(e)) insertSorted(kepler_[e.sat], e);
  }
  for (const auto& g : data.glonass) insertSorted(glonass_[g.sat], g);
  if (!klobuchar_) klobuchar_ = data.klobuchar;
  if (!beidou_klobuchar_) beidou_klobuchar_ = data.beidou_klobuchar;
}

std::optional<TimeSpan> NavigationStore::coverage(System system) const {
  std::optional<TimeSpan> span;
  const auto widen = [&](const GpsTime& toe) {
    const TimeSpan r{toe - maxAge(system), toe + maxAge(system)};
    if (!span) span = r;
    span->first = std::min(span->first, r.first);
    span->last = std::max(span->last, r.last);
  };
  for (const auto& [sat, list] : kepler_) {
    if (sat.system == system && !list.empty()) widen(list.front().toe), widen(list.back().toe);
  }
  for (const auto& [sat, list] : glonass_) {
    if (sat.system == system && !list.empty()) widen(list.front().toe), widen(list.back().toe);
  }
  return span;
}

double NavigationStore::maxAge(System system) const {
  switch (system) {
    case System::Galileo:
      return selection_.galileo_max_age_s;
    case System::Beidou:
      return selection_.beidou_max_age_s;
    case System::Glonass:
      return selection_.glonass_max_age_s;
    default:
      return selection_.gps_max_age_s;
  }
}

const KeplerEphemeris* NavigationStore::kepler(const SatId& sat, const GpsTime& t) const {
  const auto it = kepler_.find(sat);
  if (it == kepler_.end()) return nullptr;
  const auto healthy = [&](const KeplerEphemeris& e) {
    return !selection_.require_healthy || signalHealth(e) == 0;
  };
  if (sat.system == System::Galileo && selection_.galileo_prefer_inav) {
    const auto inav = [&](const KeplerEphemeris& e) { return healthy(e) && isGalileoInav(e); };
    if (const auto* e = closest(it->second, t, maxAge(sat.system), inav)) return e;
  }
  return closest(it->second, t, maxAge(sat.system), healthy);
}

const GlonassEphemeris* NavigationStore::glonass(const SatId& sat, const GpsTime& t) const {
  const auto it = glonass_.find(sat);
  if (it == glonass_.end()) return nullptr;
  return closest(it->second, t, maxAge(sat.system), [&](const GlonassEphemeris& g) {
    return !selection_.require_healthy || g.health == 0;
  });
}

std::optional<int> NavigationStore::glonassFrequencyNumber(int slot) const {
  const auto it = glonass_.find(SatId{System::Glonass, slot});
  if (it == glonass_.end() || it->second.empty()) return std::nullopt;
  return it->second.front().frequency_number;
}

std::vector<std::string> NavigationStore::unhealthy(System system) const {
  std::vector<std::string> out;
  if (!selection_.require_healthy) return out;
  for (const auto& [sat, list] : kepler_) {
    if (sat.system != system || list.empty()) continue;
    const auto healthy = [](const KeplerEphemeris& e) { return signalHealth(e) == 0; };
    if (std::any_of(list.begin(), list.end(), healthy)) continue;
    // Galileo: say what the I/NAV records, those of the E1 signal used, report.
    const auto inav = std::find_if(list.begin(), list.end(), isGalileoInav);
    out.push_back(sat.str() + " (" + signalHealthText(inav != list.end() ? *inav : list.front()) +
                  ")");
  }
  for (const auto& [sat, list] : glonass_) {
    if (sat.system != system || list.empty()) continue;
    const auto healthy = [](const GlonassEphemeris& g) { return g.health == 0; };
    if (std::any_of(list.begin(), list.end(), healthy)) continue;
    out.push_back(sat.str() + " (health " + std::to_string(list.front().health) + ")");
  }
  return out;
}

std::size_t NavigationStore::keplerCount() const {
  std::size_t n = 0;
  for (const auto& [sat, list] : kepler_) n += list.size();
  return n;
}

std::size_t NavigationStore::glonassCount() const {
  std::size_t n = 0;
  for (const auto& [sat, list] : glonass_) n += list.size();
  return n;
}

}  // namespace ommgps::gnss
