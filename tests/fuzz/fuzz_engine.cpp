// The OMMGPS epoch loop fed a sequence of epochs decoded from the bytes: times that step
// forward, repeat or go back, fixes near or far from a small L-shaped route, odometer
// distances that advance, stall, go backwards or are NaN, infinite or huge. An InputError ends the
// trip (as it ends a run); anything else must not escape.
#include <fuzzer/FuzzedDataProvider.h>

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>

#include "fuzz_route_context.hpp"
#include "ommgps/core/input_error.hpp"

namespace {

using namespace ommgps;

double timeStep(FuzzedDataProvider& in) {
  switch (in.ConsumeIntegralInRange(0, 7)) {
    case 0:
      return 0.0;  // repeated epoch
    case 1:
      return -1.0;  // backwards
    case 2:
      return in.ConsumeFloatingPointInRange(-1e6, 1e6);  // any readable time
    case 3:
      return in.ConsumeIntegralInRange(2, 100000);  // a gap
    case 4:
      return 0.2;  // 5 Hz
    default:
      return 1.0;
  }
}

double odometerStep(FuzzedDataProvider& in) {
  switch (in.ConsumeIntegralInRange(0, 9)) {
    case 0:
      return -in.ConsumeFloatingPointInRange(0.0, 1000.0);  // backwards
    case 1:
      return std::nan("");
    case 2:
      return std::numeric_limits<double>::infinity();
    case 3:
      return 1e308;
    case 4:
      return in.ConsumeFloatingPoint<double>();
    default:
      return in.ConsumeFloatingPointInRange(0.0, 30.0);
  }
}

// A fix near the route point at chainage s, or something no receiver should give.
gnss::PositionFix fixNear(FuzzedDataProvider& in, double s, const GpsTime& t) {
  const fuzz::RouteContext& c = fuzz::routeContext();
  gnss::PositionFix f;
  f.time = t;
  const Vec2 p = c.route.atChainage2d(s).point;
  const double de = in.ConsumeIntegralInRange(-128, 127) * 0.5;
  const double dn = in.ConsumeIntegralInRange(-128, 127) * 0.5;
  const Geodetic g = c.frames.geodetic(p + Vec2(de, dn));
  f.lat = g.lat;
  f.lon = g.lon;
  f.nsat = in.ConsumeIntegralInRange(-1, 12);
  // Far, but what a reader can deliver (finite, within +-90 / +-180 degrees): null island,
  // the antimeridian, the pole.
  switch (in.ConsumeIntegralInRange(0, 15)) {
    case 0:
      f.lat = f.lon = 0.0;
      break;
    case 1:
      f.lon = 179.0 * kDegToRad;
      break;
    case 2:
      f.lat = kPi / 2.0;
      break;
    case 3:
      f.height = in.ConsumeFloatingPoint<double>();
      break;
    case 4:
      f.hdop = in.ConsumeFloatingPoint<double>();
      break;
    default:
      break;
  }
  return f;
}

engine::EngineParameters parameters(FuzzedDataProvider& in) {
  engine::EngineParameters p;
  if (in.ConsumeBool()) p.output = engine::OutputPolicy::gps_ref_when_accepted;
  if (in.ConsumeBool()) p.odo_anchor = engine::OdoAnchor::prev_output;
  if (in.ConsumeBool()) p.calib_distance = engine::CalibDistanceSource::raw_3d;
  return p;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  FuzzedDataProvider in(data, size);
  const fuzz::RouteContext& c = fuzz::routeContext();
  try {
    engine::OmmgpsEngine engine(c.trip(), parameters(in));
    GpsTime t = GpsTime::fromCalendar({2024, 3, 12, 9, 0, 0.0});
    double odometer = 0.0, s = 0.0;
    while (in.remaining_bytes() > 0) {
      t = t + timeStep(in);
      odometer += odometerStep(in);
      s = std::fmod(s + 10.0, c.route.length2d());
      const gnss::PositionFix fix = fixNear(in, s, t);
      engine::EpochInput epoch;
      epoch.time = t;
      if (in.ConsumeBool()) epoch.fix = &fix;
      if (in.ConsumeIntegralInRange(0, 7) != 0) epoch.odometer_m = odometer;
      engine.push(epoch);
    }
  } catch (const InputError&) {
  }
  return 0;
}
