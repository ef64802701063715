#include "ommgps/gnss/orbit_cache.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace ommgps::gnss {
namespace {

// The cubic Hermite curve through (0, a, da) and (h, b, db) at t, and its rate.
struct Hermite {
  double h00, h10, h01, h11;  // weights of a, h da, b, h db
  double d00, d10, d01, d11;  // their derivatives, per second
};

Hermite hermite(double t, double h) {
  const double u = t / h, u2 = u * u, u3 = u2 * u;
  return {2.0 * u3 - 3.0 * u2 + 1.0, u3 - 2.0 * u2 + u,
          -2.0 * u3 + 3.0 * u2,      u3 - u2,
          (6.0 * u2 - 6.0 * u) / h,  3.0 * u2 - 4.0 * u + 1.0,
          (-6.0 * u2 + 6.0 * u) / h, 3.0 * u2 - 2.0 * u};
}

template <typename T>
T value(const Hermite& w, double h, const T& a, const T& da, const T& b, const T& db) {
  return w.h00 * a + w.h10 * h * da + w.h01 * b + w.h11 * h * db;
}

template <typename T>
T rate(const Hermite& w, const T& a, const T& da, const T& b, const T& db) {
  return w.d00 * a + w.d10 * da + w.d01 * b + w.d11 * db;
}

}  // namespace

OrbitCache::OrbitCache(const NavigationStore& nav, const SatelliteModel& model,
                       double node_spacing_s)
    : nav_(nav), model_(model), spacing_s_(node_spacing_s) {
  if (!(node_spacing_s > 0.0)) throw std::invalid_argument("orbit node spacing must be > 0");
}

GpsTime OrbitCache::nodeTime(std::int64_t node) const {
  return GpsTime() + static_cast<double>(node) * spacing_s_;
}

OrbitCache::Span& OrbitCache::spanOf(const SatId& sat) {
  const auto it =
      std::find_if(spans_.begin(), spans_.end(), [&](const Span& s) { return s.sat == sat; });
  if (it != spans_.end()) return *it;
  spans_.push_back({sat, {}, 0, std::nullopt, std::nullopt});
  return spans_.back();
}

// The span's nodes become node and node + 1 of record, the second reused as the first where
// the span only moves on by one.
void OrbitCache::moveTo(Span& span, const BroadcastRecord& record, std::int64_t node) const {
  if (span.record == record && span.node == node) return;
  if (span.record == record && span.node + 1 == node) {
    span.first = std::move(span.second);
  } else {
    span.first = satelliteAt(record, nodeTime(node), model_);
  }
  span.second = satelliteAt(record, nodeTime(node + 1), model_);
  span.record = record;
  span.node = node;
}

std::optional<SatelliteAtTransmission> OrbitCache::atTransmission(const SatId& sat,
                                                                  const GpsTime& receive_time,
                                                                  double pseudorange_m) {
  const GpsTime signal_time = receive_time - pseudorange_m / kSpeedOfLight;
  const BroadcastRecord record = broadcastRecord(nav_, sat, signal_time);
  if (!record) return std::nullopt;
  const auto t_tx = transmissionTime(record, signal_time);
  if (!t_tx) return std::nullopt;
  Span& span = spanOf(sat);
  moveTo(span, record, static_cast<std::int64_t>(std::floor((*t_tx - GpsTime()) / spacing_s_)));
  if (!span.first || !span.second) return satelliteAt(record, *t_tx, model_);
  const SatelliteAtTransmission &a = *span.first, &b = *span.second;
  const double t = *t_tx - a.transmission_time, h = spacing_s_;
  const Hermite w = hermite(t, h);
  SatelliteAtTransmission s = a;
  s.transmission_time = *t_tx;
  s.position = value(w, h, a.position, a.velocity, b.position, b.velocity);
  s.velocity = rate(w, a.position, a.velocity, b.position, b.velocity);
  s.clock_s = value(w, h, a.clock_s, a.clock_drift, b.clock_s, b.clock_drift);
  s.clock_drift = rate(w, a.clock_s, a.clock_drift, b.clock_s, b.clock_drift);
  return s;
}

}  // namespace ommgps::gnss
