#include "ommgps/odometer/odometer_resampler.hpp"

#include <cmath>

#include "ommgps/core/input_error.hpp"

namespace ommgps::odometer {
namespace {

constexpr double kSameTimeS = 1e-9;  // epoch and reading times closer than this coincide

bool sameTime(const GpsTime& a, const GpsTime& b) {
  return std::abs(a - b) <= kSameTimeS;
}

}  // namespace

OdometerResampler::OdometerResampler(double max_interp_gap_s) : max_gap_s_(max_interp_gap_s) {}

void OdometerResampler::add(const CleanedReading& r) {
  if (newest_ && !(r.t > newest_->t)) {
    throw InputError(
        "odometer reading at " + r.t.iso(),
        "times must increase strictly, got " + r.t.iso() + " after " + newest_->t.iso());
  }
  older_ = newest_;
  newest_ = r;
}

bool OdometerResampler::reaches(const GpsTime& t) const {
  return newest_ && newest_->t - t >= -kSameTimeS;
}

std::optional<double> OdometerResampler::distanceAt(const GpsTime& t) const {
  if (!newest_) return std::nullopt;
  if (sameTime(t, newest_->t)) return newest_->distance_m;
  if (!older_) return std::nullopt;
  if (sameTime(t, older_->t)) return older_->distance_m;
  if (!(older_->t < t && t < newest_->t)) return std::nullopt;
  const double span = newest_->t - older_->t;
  if (span > max_gap_s_) return std::nullopt;
  const double w = (t - older_->t) / span;
  return older_->distance_m + w * (newest_->distance_m - older_->distance_m);
}

}  // namespace ommgps::odometer
