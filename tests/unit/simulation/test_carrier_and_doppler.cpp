// Doppler, carrier phase and loss of lock of every simulated system against the simulator's
// truth and against independent geometry (the gnss module's broadcast orbits and satellite
// motion, read back from the navigation file as written).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>

#include "ommgps/gnss/measurement_model.hpp"
#include "ommgps/gnss/navigation_store.hpp"
#include "ommgps/gnss/rinex_navigation_reader.hpp"
#include "ommgps/gnss/satellite_position.hpp"
#include "ommgps/io/rinex_nav_writer.hpp"
#include "ommgps/simulation/constellation.hpp"
#include "ommgps/simulation/pseudorange_model.hpp"
#include "ommgps/simulation/scenario.hpp"
#include "test_support.hpp"

namespace ommgps::sim {
namespace {

const Geodetic kLondon{51.5145 * kDegToRad, -0.1440 * kDegToRad, 75.0};
const GpsTime kStart = GpsTime::fromCalendar({2024, 3, 12, 9, 0, 0.0});
constexpr double kSpeed = 12.0;    // m/s, the antenna drives east
constexpr double kDrift = 2.5e-8;  // s/s, the receiver clock's frequency offset

const gnss::Signal* find(const gnss::SatObservation& obs, const std::string& code) {
  for (const auto& s : obs.signals) {
    if (code == s.code) return &s;
  }
  return nullptr;
}

// A drive in a straight line at constant speed, open sky or not per epoch, every system.
struct Drive {
  gnss::NavigationStore nav;  // as read back from the written file
  std::vector<Vec3> antenna, velocity;
  std::vector<ReceiverClockSample> clock;
  std::vector<ReceivedEpoch> epochs;
};

gnss::NavigationData writtenAndRead(const std::string& name) {
  Rng rng(31);
  gnss::NavigationData nav;
  nav.kepler = generateEphemerides(ConstellationOptions{}, kStart, 1800.0, rng);
  nav.klobuchar = broadcastKlobuchar();
  nav.leap_seconds = 18;
  const auto path = (test::scratchDir(name) / "nav.rnx").string();
  io::writeRinexNav(path, nav, "test", kStart);
  return gnss::readRinexNavigation(path);
}

// canyon_at(k): the canyon of epoch k.
template <class CanyonAt>
Drive drive(const std::string& name, int epochs, CanyonAt canyon_at) {
  const gnss::NavigationData data = writtenAndRead(name);
  Drive d{gnss::NavigationStore(data), {}, {}, {}, {}};
  std::vector<gnss::SatId> sats;
  for (const auto& r : data.kepler) {
    if (std::find(sats.begin(), sats.end(), r.sat) == sats.end()) sats.push_back(r.sat);
  }
  const ScenarioParameters p = presetParameters("open-sky");
  PseudorangeModel receiver(p.receiver, d.nav, sats, Rng(5));
  TrueAtmosphere atmosphere(p.atmosphere, broadcastKlobuchar(), Rng(6));
  const Vec3 start = geodeticToEcef(kLondon);
  const Vec3 east = enuRotation(kLondon.lat, kLondon.lon).transpose() * Vec3(1.0, 0.0, 0.0);
  for (int k = 0; k < epochs; ++k) {
    AntennaState a;
    a.ecef = start + kSpeed * k * east;
    a.velocity = kSpeed * east;
    a.geodetic = ecefToGeodetic(a.ecef);
    a.orthometric_height_m = a.geodetic.h - 46.0;
    a.street = {kSpeed * k, 0.0, 4.0, 0.5 * kPi};
    const ReceiverClockSample clock{1.2e-4 + kDrift * k, kDrift};
    d.epochs.push_back(receiver.observe(kStart + double(k), clock, a, canyon_at(k), atmosphere));
    atmosphere.advance(1.0);
    d.antenna.push_back(a.ecef);
    d.velocity.push_back(a.velocity);
    d.clock.push_back(clock);
  }
  return d;
}

const UrbanCanyon kOpenSky;

// The thermal noise scale of a look (as the model documents it).
double scale(const SatelliteLook& look) {
  return std::pow(10.0, (45.0 - look.cn0_dbhz) / 20.0);
}

const SatelliteLook* lookOf(const ReceivedEpoch& e, const gnss::SatId& sat) {
  for (const auto& l : e.looks) {
    if (l.sat == sat) return &l;
  }
  return nullptr;
}

TEST(CarrierAndDoppler, DopplerIsTheRangeRateOfTheIndependentGeometry) {
  const Drive d = drive("sim-doppler", 120, [](int) -> const UrbanCanyon& { return kOpenSky; });
  const ReceiverOptions o = presetParameters("open-sky").receiver;
  std::map<gnss::System, int> n;
  double sum_sq = 0.0;
  for (size_t k = 0; k < d.epochs.size(); ++k) {
    for (const auto& obs : d.epochs[k].epoch.sats) {
      const SatelliteLook& look = *lookOf(d.epochs[k], obs.sat);
      const double lambda = kSpeedOfLight / carrierHz(obs.sat.system);
      const auto codes = observationCodes(obs.sat.system);
      const double doppler = find(obs, codes[2])->value;
      // Independent: the broadcast satellite at transmission and its velocity and clock drift
      // by the gnss module, projected on the line of sight.
      const double pr = find(obs, codes[0])->value;
      const auto sat = gnss::satelliteAtTransmission(d.nav, obs.sat, d.epochs[k].epoch.time, pr);
      ASSERT_TRUE(sat);
      const Vec3 u = (sat->position - d.antenna[k]).normalized();
      const double rate = (sat->velocity - d.velocity[k]).dot(u) +
                          kSpeedOfLight * (d.clock[k].drift - sat->clock_drift);
      // Earth rotation during the flight makes a few mm/s of difference, far below the noise.
      EXPECT_NEAR(look.truth.range_rate_mps, (sat->velocity - d.velocity[k]).dot(u), 0.01);
      const double sigma = o.doppler_sigma_45dbhz_mps * scale(look);
      const double residual = -lambda * doppler - rate;
      EXPECT_LT(std::fabs(residual), 5.0 * sigma + 0.01) << obs.sat.str();
      sum_sq += std::pow(residual / sigma, 2);
      ++n[obs.sat.system];
    }
  }
  for (const auto system : {gnss::System::Gps, gnss::System::Galileo, gnss::System::Beidou}) {
    EXPECT_GT(n[system], 120 * 4) << static_cast<char>(system);
  }
  // Normalised by the C/N0 noise model, the residuals have unit spread.
  const int total = n[gnss::System::Gps] + n[gnss::System::Galileo] + n[gnss::System::Beidou];
  EXPECT_NEAR(std::sqrt(sum_sq / total), 1.0, 0.1);
}

TEST(CarrierAndDoppler, TimeDifferencedPhaseIsTheRangeChangeToMillimetres) {
  const Drive d = drive("sim-tdcp", 120, [](int) -> const UrbanCanyon& { return kOpenSky; });
  int steps = 0, lli = 0;
  double sum_sq = 0.0, worst = 0.0;
  for (size_t k = 1; k < d.epochs.size(); ++k) {
    for (const auto& obs : d.epochs[k].epoch.sats) {
      const auto codes = observationCodes(obs.sat.system);
      const gnss::Signal* phase = find(obs, codes[1]);
      ASSERT_NE(phase, nullptr) << "open sky: every tracked signal has a phase";
      const SatelliteLook* before = lookOf(d.epochs[k - 1], obs.sat);
      const SatelliteLook& now = *lookOf(d.epochs[k], obs.sat);
      if (phase->lli & 1) {
        ++lli;
        EXPECT_FALSE(before && before->phase) << "LLI only where the arc really broke";
        continue;
      }
      ASSERT_TRUE(before && before->phase);
      const gnss::SatObservation* prev = nullptr;
      for (const auto& o : d.epochs[k - 1].epoch.sats) {
        if (o.sat == obs.sat) prev = &o;
      }
      const double lambda = kSpeedOfLight / carrierHz(obs.sat.system);
      const double measured = lambda * (phase->value - find(*prev, codes[1])->value);
      // Independent range change: broadcast satellites at transmission, known antenna.
      const auto range = [&](size_t e, const gnss::SatObservation& o) {
        const auto sat = gnss::satelliteAtTransmission(d.nav, o.sat, d.epochs[e].epoch.time,
                                                       find(o, codes[0])->value);
        return gnss::sagnacRange(sat->position, d.antenna[e]) +
               kSpeedOfLight * (d.clock[e].bias_s - sat->clock_s);
      };
      // The atmosphere's change over 1 s (mm) from the simulator's truth.
      const double atmosphere =
          (now.truth.tropo_m - now.truth.iono_m) - (before->truth.tropo_m - before->truth.iono_m);
      const double residual = measured - (range(k, obs) - range(k - 1, *prev)) - atmosphere;
      const double sigma =
          0.002 * std::sqrt(scale(now) * scale(now) + scale(*before) * scale(*before));
      sum_sq += std::pow(residual / sigma, 2);
      worst = std::max(worst, std::fabs(residual));
      ++steps;
    }
  }
  EXPECT_GT(steps, 119 * 15);
  EXPECT_LT(lli, 60);      // first epochs and satellites rising through the mask only
  EXPECT_LT(worst, 0.03);  // m: 5 sigma of the weakest signal's 2 mm x its C/N0 factor
  EXPECT_NEAR(std::sqrt(sum_sq / steps), 1.0, 0.15);
}

// Epochs 0-19 open sky, 20-24 inside walls that block everything not along the street, then
// open sky again: every satellite blocked in the middle comes back with LLI and a new N.
TEST(CarrierAndDoppler, BlockedThenReacquiredSignalCarriesLossOfLockAndANewAmbiguity) {
  const UrbanCanyon tunnel({{-1e4, 1e4, 1e4, 8.0}}, {{-1e4, 1e4, 1e4, 8.0}}, false);
  const Drive d = drive("sim-slip", 40, [&](int k) -> const UrbanCanyon& {
    return k >= 20 && k < 25 ? tunnel : kOpenSky;
  });
  for (int k = 20; k < 25; ++k) EXPECT_TRUE(d.epochs[k].epoch.sats.empty());
  int reacquired = 0;
  for (const auto& obs : d.epochs[25].epoch.sats) {
    const auto codes = observationCodes(obs.sat.system);
    const SatelliteLook* before = lookOf(d.epochs[19], obs.sat);
    const SatelliteLook& after = *lookOf(d.epochs[25], obs.sat);
    EXPECT_EQ(find(obs, codes[1])->lli & 1, 1) << obs.sat.str();
    EXPECT_EQ(find(obs, codes[0])->lli, 0);  // code has no lock to lose
    if (!before || !before->phase) continue;
    // The phase jumps by the change of ambiguity, a whole number of cycles beyond the range
    // change (to the noise, a few hundredths of a cycle).
    const gnss::SatObservation* prev = nullptr;
    for (const auto& o : d.epochs[19].epoch.sats) {
      if (o.sat == obs.sat) prev = &o;
    }
    const double lambda = kSpeedOfLight / carrierHz(obs.sat.system);
    const double model_m =
        (after.truth.range_m - before->truth.range_m) +
        kSpeedOfLight * ((d.clock[25].bias_s - after.truth.satellite_clock_s) -
                         (d.clock[19].bias_s - before->truth.satellite_clock_s)) +
        (after.truth.tropo_m - after.truth.iono_m) - (before->truth.tropo_m - before->truth.iono_m);
    const double jump =
        find(obs, codes[1])->value - find(*prev, codes[1])->value - model_m / lambda;
    EXPECT_NE(after.truth.ambiguity_cycles, before->truth.ambiguity_cycles);
    EXPECT_NEAR(jump, after.truth.ambiguity_cycles - before->truth.ambiguity_cycles, 0.1)
        << obs.sat.str();
    EXPECT_GT(std::fabs(jump), 1.0);
    ++reacquired;
  }
  EXPECT_GT(reacquired, 15);
  for (const auto& obs : d.epochs[26].epoch.sats) {  // the new arc goes on without LLI
    EXPECT_EQ(find(obs, observationCodes(obs.sat.system)[1])->lli, 0) << obs.sat.str();
  }
}

// A reflecting street for epochs 10-14: NLOS signals keep code and Doppler, lose the phase,
// and the arc after them starts with LLI; line-of-sight signals keep their arc throughout.
TEST(CarrierAndDoppler, ReflectedSignalsHaveNoPhaseAndSlipOnTheirReturn) {
  const UrbanCanyon street({{-1e4, 1e4, 30.0, 10.0}}, {{-1e4, 1e4, 30.0, 12.0}}, true);
  const Drive d = drive("sim-nlos", 20, [&](int k) -> const UrbanCanyon& {
    return k >= 10 && k < 15 ? street : kOpenSky;
  });
  int nlos = 0, kept = 0, slipped = 0;
  std::map<gnss::SatId, bool> broken;
  for (int k = 10; k < 15; ++k) {
    for (const auto& obs : d.epochs[k].epoch.sats) {
      const auto codes = observationCodes(obs.sat.system);
      const SatelliteLook& look = *lookOf(d.epochs[k], obs.sat);
      if (look.path != PathKind::Reflected) continue;
      ++nlos;
      broken[obs.sat] = true;
      EXPECT_NE(find(obs, codes[0]), nullptr);
      EXPECT_NE(find(obs, codes[2]), nullptr);
      EXPECT_EQ(find(obs, codes[1]), nullptr) << obs.sat.str() << " NLOS with a phase";
      EXPECT_GT(look.truth.canyon_m, 0.0);  // the reflected code is always long
    }
    for (const auto& look : d.epochs[k].looks) {
      if (look.path != PathKind::LineOfSight) broken[look.sat] = true;
    }
  }
  for (const auto& obs : d.epochs[15].epoch.sats) {
    const auto* phase = find(obs, observationCodes(obs.sat.system)[1]);
    ASSERT_NE(phase, nullptr);
    if (broken[obs.sat]) {
      EXPECT_EQ(phase->lli & 1, 1) << obs.sat.str();
      ++slipped;
    } else if (lookOf(d.epochs[14], obs.sat)) {
      EXPECT_EQ(phase->lli, 0) << obs.sat.str();
      ++kept;
    }
  }
  EXPECT_GT(nlos, 5);
  EXPECT_GT(slipped, 3);
  EXPECT_GT(kept, 3);
}

// Pseudoranges of every system against the broadcast geometry as read back: Galileo and
// BeiDou (its BDT records included) agree with their truth to the code noise and multipath.
TEST(CarrierAndDoppler, PseudorangesOfEverySystemMatchTheTruthGeometry) {
  const Drive d = drive("sim-code", 60, [](int) -> const UrbanCanyon& { return kOpenSky; });
  std::map<gnss::System, double> sum_sq;
  std::map<gnss::System, int> n;
  for (size_t k = 0; k < d.epochs.size(); ++k) {
    for (const auto& obs : d.epochs[k].epoch.sats) {
      const SatelliteLook& look = *lookOf(d.epochs[k], obs.sat);
      const double pr = find(obs, observationCodes(obs.sat.system)[0])->value;
      const auto sat = gnss::satelliteAtTransmission(d.nav, obs.sat, d.epochs[k].epoch.time, pr);
      ASSERT_TRUE(sat);
      const double geometry = gnss::sagnacRange(sat->position, d.antenna[k]) +
                              kSpeedOfLight * (d.clock[k].bias_s - sat->clock_s);
      EXPECT_NEAR(
          geometry,
          look.truth.range_m + kSpeedOfLight * (d.clock[k].bias_s - look.truth.satellite_clock_s),
          2e-3);
      const double error = pr - geometry - look.truth.iono_m - look.truth.tropo_m;
      sum_sq[obs.sat.system] += error * error;
      ++n[obs.sat.system];
    }
  }
  for (const auto system : {gnss::System::Gps, gnss::System::Galileo, gnss::System::Beidou}) {
    ASSERT_GT(n[system], 60 * 4);
    // Open sky: 0.5 m thermal at 45 dB-Hz (x2-3 low down) and <= 0.5 m multipath.
    EXPECT_LT(std::sqrt(sum_sq[system] / n[system]), 1.2) << static_cast<char>(system);
    EXPECT_GT(std::sqrt(sum_sq[system] / n[system]), 0.2) << static_cast<char>(system);
  }
}

}  // namespace
}  // namespace ommgps::sim
