#include "ommgps/pipeline/trip_epoch_source.hpp"

#include <cmath>

#include "ommgps/core/input_error.hpp"
#include "ommgps/odometer/odometer_resampler.hpp"

namespace ommgps::pipeline {
namespace {

constexpr double kSameEpochS = 1e-3;  // GNSS and odometer times this close are one epoch

}  // namespace

struct TripEpochSource::Impl {
  explicit Impl(const TripStreams& s)
      : streams(s), counter(counterParams(s)), resampler(s.counter.max_interp_gap_s) {}

  static odometer::OdometerCounterParams counterParams(const TripStreams& s) {
    auto p = s.counter;
    if (s.pulses_per_metre > 0.0) p.metres_per_count = 1.0 / s.pulses_per_metre;
    return p;
  }

  TripStreams streams;
  std::unique_ptr<gnss::RinexObservationReader> obs;
  std::unique_ptr<io::FixSource> fixes;
  std::unique_ptr<io::OdometerCsvReader> odo;
  odometer::OdometerCounter counter;
  // Holds the last reading given out and odo_next, the two around a GNSS epoch before odo_next.
  odometer::OdometerResampler resampler;

  // One GNSS epoch and one odometer reading read ahead.
  gnss::ObservationEpoch obs_next, obs_current;
  gnss::PositionFix fix_next, fix_current;
  bool gnss_pending = false;
  std::optional<GpsTime> last_gnss;  // of the last GNSS epoch given out
  std::optional<odometer::CleanedReading> odo_next;

  void readGnss() {
    gnss_pending = obs ? obs->next(obs_next) : fixes ? fixes->next(fix_next) : false;
  }
  GpsTime gnssTime() const { return obs ? obs_next.time : fix_next.time; }

  void readOdometer() {
    io::OdometerReading r;
    odo_next.reset();
    if (!odo || !odo->next(r)) return;
    counter.next(r.value);
    odo_next = odometer::CleanedReading{r.time + streams.odo_time_offset_s, counter.distance()};
    resampler.add(*odo_next);
  }

  // A reading at t within odo_merge_s of the GNSS epoch before or after it.
  bool nearGnss(const GpsTime& t) const {
    const double merge = streams.odo_merge_s;
    return (gnss_pending && gnssTime() - t <= merge) || (last_gnss && t - *last_gnss <= merge);
  }

  void takeGnss(engine::EpochInput& e) {
    last_gnss = e.time;
    if (obs) {
      std::swap(obs_current, obs_next);
      e.observations = &obs_current;
    } else {
      fix_current = fix_next;
      e.fix = &fix_current;
    }
    readGnss();
  }
};

TripEpochSource::TripEpochSource(const TripStreams& s) : impl_(std::make_unique<Impl>(s)) {
  if (!s.observations.empty()) {
    impl_->obs = std::make_unique<gnss::RinexObservationReader>(s.observations);
  } else if (!s.fixes.empty()) {
    impl_->fixes = io::openFixSource(s.fixes, s.fix_time_field);
  }
  if (!s.odometer.empty()) {
    impl_->odo = std::make_unique<io::OdometerCsvReader>(s.odometer);
    if (impl_->odo->unit() == io::OdometerCsvReader::Unit::Pulses && s.pulses_per_metre <= 0.0 &&
        s.counter.metres_per_count == 1.0) {
      throw InputError(s.odometer,
                       "the odometer gives pulse counts (column 'count'): expected "
                       "--pulses-per-metre or the parameter odo_m_per_count");
    }
  }
  impl_->readGnss();
  impl_->readOdometer();
}

TripEpochSource::~TripEpochSource() = default;

bool TripEpochSource::next(engine::EpochInput& e) {
  Impl& m = *impl_;
  for (;;) {
    e = engine::EpochInput{};
    const bool have_odo = m.odo_next.has_value();
    if (!m.gnss_pending && !have_odo) return false;
    const double dt = m.gnss_pending && have_odo ? m.gnssTime() - m.odo_next->t : 0.0;
    if (m.gnss_pending && (!have_odo || dt < -kSameEpochS)) {  // GNSS epoch between readings
      e.time = m.gnssTime();
      e.odometer_m = m.resampler.distanceAt(e.time);
      m.takeGnss(e);
      return true;
    }
    // An odometer reading, with the GNSS epoch of the same time if there is one; a reading
    // just off a GNSS epoch only feeds the resampler.
    e.time = m.odo_next->t;
    e.odometer_m = m.odo_next->distance_m;
    const bool same = m.gnss_pending && std::fabs(dt) <= kSameEpochS;
    const bool merged = !same && m.nearGnss(e.time);
    if (same) m.takeGnss(e);
    m.readOdometer();
    if (!merged) return true;
  }
}

const odometer::CounterEventCounts& TripEpochSource::odometerEvents() const {
  return impl_->counter.counts();
}

DefectTally TripEpochSource::defects() const {
  DefectTally all;
  if (impl_->obs) all.merge(impl_->obs->defects(), "observations: ");
  if (impl_->fixes) all.merge(impl_->fixes->defects(), "fixes: ");
  if (impl_->odo) all.merge(impl_->odo->defects(), "odometer: ");
  return all;
}

std::optional<double> TripEpochSource::fractionRead() const {
  if (!impl_->odo) return std::nullopt;
  return impl_->odo->fractionRead();
}

const gnss::RinexObservationReader* TripEpochSource::observationReader() const {
  return impl_->obs.get();
}

}  // namespace ommgps::pipeline
