#include "ommgps/gnss/navigation_coverage.hpp"

#include <algorithm>

#include "ommgps/core/input_error.hpp"

namespace ommgps::gnss {
namespace {

std::string joined(const std::vector<std::string>& items) {
  std::string out;
  for (const auto& s : items) out += (out.empty() ? "" : ", ") + s;
  return out;
}

std::string spanText(const TimeSpan& s) {
  return s.first.iso(0) + " to " + s.last.iso(0) + " GPST";
}

std::vector<System> listedSystems(const RinexObservationHeader& header) {
  std::vector<System> out;
  for (const auto& [sys, codes] : header.obs_types) {
    if (!codes.empty()) out.push_back(sys);
  }
  return out;
}

void requireObservedSystem(const std::string& observations, const RinexObservationHeader& header,
                           const std::vector<System>& requested) {
  const std::vector<System> listed = listedSystems(header);
  for (System s : requested) {
    if (std::find(listed.begin(), listed.end(), s) != listed.end()) return;
  }
  throw InputError(observations, "has no observation of the systems requested (" +
                                     systemsText(requested) + "); its header lists " +
                                     systemsText(listed));
}

std::optional<TimeSpan> unionOf(std::optional<TimeSpan> a, const std::optional<TimeSpan>& b) {
  if (!a || !b) return a ? a : b;
  a->first = std::min(a->first, b->first);
  a->last = std::max(a->last, b->last);
  return a;
}

}  // namespace

std::string systemsText(const std::vector<System>& systems) {
  std::string out;
  for (System s : systems) out += (out.empty() ? "" : ",") + std::string(1, static_cast<char>(s));
  return out;
}

CoverageWatch::CoverageWatch(const NavigationStore& nav, const RinexObservationHeader& header,
                             std::string observations, std::vector<std::string> navigation,
                             std::vector<System> systems)
    : observations_(std::move(observations)),
      navigation_(joined(navigation)),
      systems_(systemsText(systems)) {
  requireObservedSystem(observations_, header, systems);
  std::optional<TimeSpan> all;
  for (System s : systems) all = unionOf(all, nav.coverage(s));
  if (!all) {
    throw InputError(navigation_, "holds no navigation record of the systems requested (" +
                                      systems_ + ") for " + observations_);
  }
  coverage_ = *all;
  if (header.first_obs && coverage_.last < *header.first_obs) {
    throw InputError(observations_, "no epoch is covered by the navigation data: " +
                                        bothSpans("start " + header.first_obs->iso(0) +
                                                  " GPST (TIME OF FIRST OBS)"));
  }
}

std::string CoverageWatch::bothSpans(const std::string& observed) const {
  return "the observations of " + observations_ + " " + observed + ", the " + systems_ +
         " navigation data of " + navigation_ + " covers " + spanText(coverage_);
}

void CoverageWatch::observe(const GpsTime& epoch) {
  observed_ = unionOf(observed_, TimeSpan{epoch, epoch});
}

std::string CoverageWatch::finish() const {
  if (!observed_) return "";
  const TimeSpan& o = *observed_;
  const std::string both = bothSpans("span " + spanText(o));
  if (o.last < coverage_.first || coverage_.last < o.first) {
    throw InputError(observations_, "no epoch is covered by the navigation data: " + both);
  }
  if (coverage_.first <= o.first && o.last <= coverage_.last) return "";
  return "the navigation data covers only part of the observations: " + both +
         "; the epochs outside it have no satellite";
}

}  // namespace ommgps::gnss
