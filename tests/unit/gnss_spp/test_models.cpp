// Orbits, clocks, atmosphere and DOP against independent numbers: closed forms, hand
// calculations (written out below) and RTKLIB 2.4.3 b34 (librtklib via dlopen).

#include <gtest/gtest.h>

#include <map>

#include "ommgps/gnss/ephemeris_glonass.hpp"
#include "ommgps/gnss/ephemeris_kepler.hpp"
#include "ommgps/gnss/klobuchar.hpp"
#include "ommgps/gnss/rinex_navigation_reader.hpp"
#include "ommgps/gnss/saastamoinen.hpp"
#include "ommgps/gnss/satellite_position.hpp"
#include "ommgps/gnss/spp_dop.hpp"
#include "rtklib_abi.hpp"
#include "synthetic_sky.hpp"
#include "test_support.hpp"

namespace ommgps::gnss {
namespace {

namespace rtk = ommgps::test::rtklib;

TEST(Kepler, CircularEquatorialOrbitIsAClosedForm) {
  KeplerEphemeris e;
  e.sat = {System::Gps, 1};
  e.toe = e.toc = GpsTime::fromWeekTow(2000, 86400.0);
  e.sqrt_a = 5153.7;
  e.m0 = 0.3, e.omega = 0.2, e.omega0 = 1.0;
  const auto s = keplerState(e, e.toe);
  ASSERT_TRUE(s);
  // r = A, argument of latitude w + M0, node longitude Omega0 - we toe.
  const double a = 5153.7 * 5153.7, lon = 0.5 + 1.0 - wgs84::kOmegaEarth * 86400.0;
  EXPECT_NEAR(s->position.x(), a * std::cos(lon), 1e-6);
  EXPECT_NEAR(s->position.y(), a * std::sin(lon), 1e-6);
  EXPECT_NEAR(s->position.z(), 0.0, 1e-6);
  EXPECT_EQ(s->relativity_s, 0.0);
  // A quarter of the node regression later: the node moved by -we dt, the satellite by n dt.
  const double dt = 900.0, n = std::sqrt(3.986005e14 / (a * a * a));
  const auto later = keplerState(e, e.toe + dt);
  const double lon2 = 0.5 + n * dt + 1.0 - wgs84::kOmegaEarth * (86400.0 + dt);
  EXPECT_NEAR(later->position.x(), a * std::cos(lon2), 1e-6);
  EXPECT_NEAR(later->position.y(), a * std::sin(lon2), 1e-6);
}

TEST(Kepler, RelativisticClockTermAndGroupDelays) {
  KeplerEphemeris e;
  e.sat = {System::Gps, 3};
  e.toe = e.toc = GpsTime::fromWeekTow(2000, 0.0);
  e.sqrt_a = 5153.7, e.e = 0.01;
  e.m0 = kPi / 2 - 0.01;  // E = pi/2 solves E - e sin E = M0
  e.af0 = 1e-4, e.af1 = 1e-11, e.af2 = 1e-18;
  e.tgd[0] = -7e-9, e.tgd[1] = 3e-9;
  const auto s = keplerState(e, e.toe);
  const double expected =
      -2.0 * std::sqrt(3.986005e14) * 0.01 * 5153.7 / (kSpeedOfLight * kSpeedOfLight);
  EXPECT_NEAR(s->relativity_s, expected, 1e-18);  // -4.4428e-10 * e * sqrt(A) = -22.9 ns
  EXPECT_NEAR(s->relativity_s, -4.442807633e-10 * 0.01 * 5153.7, 1e-15);
  EXPECT_NEAR(keplerClockPolynomial(e, e.toc + 100.0), 1e-4 + 1e-9 + 1e-14, 1e-20);
  EXPECT_EQ(singleFrequencyGroupDelay(e), -7e-9);
  e.sat.system = System::Galileo;
  e.data_sources = 0x201;  // I/NAV: BGD(E1,E5b)
  EXPECT_EQ(singleFrequencyGroupDelay(e), 3e-9);
  e.data_sources = 0x102;  // F/NAV: BGD(E1,E5a)
  EXPECT_EQ(singleFrequencyGroupDelay(e), -7e-9);
}

// OS SIS ICD 5.1.11: SISA is the sigma of the signal-in-space error itself, coded in
// steps of 1 cm to 0.5 m, 2 cm to 1 m, 4 cm to 2 m and 16 cm to 6 m, 255 = NAPA (RINEX
// writes the value in metres, -1 for NAPA). GPS URA indexes its nominal value instead
// (IS-GPS-200 20.3.3.3.1.3: 2.0 m is index 0, 2.4 m).
TEST(BroadcastAccuracy, GalileoSisaIsTheSigmaAndGpsUraItsIndexValue) {
  KeplerEphemeris e;
  e.sat = {System::Galileo, 1};
  e.accuracy = 3.12;  // every ESBC 2020-177 record: index 107 = 2 m + 7 x 0.16 m
  EXPECT_EQ(broadcastSigma(e), 3.12);
  e.accuracy = 0.0;  // index 0: no error beyond the 1 cm resolution
  EXPECT_EQ(broadcastSigma(e), 0.01);
  e.accuracy = 6.0;  // index 125, the last one defined
  EXPECT_EQ(broadcastSigma(e), 6.0);
  e.accuracy = 6.16;  // spare indexes 126-254: no sigma
  EXPECT_EQ(broadcastSigma(e), 0.0);
  e.accuracy = -1.0;  // NAPA
  EXPECT_EQ(broadcastSigma(e), 0.0);
  e.sat.system = System::Gps;
  e.accuracy = 2.0;
  EXPECT_EQ(broadcastSigma(e), 2.4);
  e.accuracy = 3.12;
  EXPECT_EQ(broadcastSigma(e), 3.4);
}

// BeiDou GEO records (BDS-SIS-ICD-B1I 5.2.4.12, the -5 deg tilted frame) of ESBC's
// mixed navigation file must put each satellite at its published orbital slot (C01 140
// E, C02 80 E, C03 110.5 E, C04 160 E, C05 58.75 E), on the equator within the few degrees
// of inclination BeiDou GEOs keep, at the geostationary radius 42164 km, and keep it there
// over +-1 h: no more than the north-south swing of a 3 deg inclination moves them,
// 42164 km x 0.0524 x 7.29e-5 /s x 3600 s = 580 km (a MEO satellite flies 13000 km).
TEST(BeidouGeo, EsbcRecordsHoldTheirOrbitalSlots) {
  OMMGPS_REQUIRE_SHARED("static/esbc-2020-177/ESBC00DNK_R_20201770000_01D_MN.rnx");
  const NavigationData nav = readRinexNavigation(
      (ommgps::test::sharedData() / "static/esbc-2020-177/ESBC00DNK_R_20201770000_01D_MN.rnx")
          .string());
  const std::map<int, double> slot_deg = {
      {1, 140.0}, {2, 80.0}, {3, 110.5}, {4, 160.0}, {5, 58.75}};
  int records = 0;
  for (const auto& e : nav.kepler) {
    if (!isBeidouGeo(e.sat) || !slot_deg.count(e.sat.prn)) continue;
    const auto at_toe = keplerState(e, e.toe);
    ASSERT_TRUE(at_toe);
    for (double dt : {-3600.0, 0.0, 3600.0}) {
      const Vec3 x = keplerState(e, e.toe + dt)->position;
      const Geodetic g = ecefToGeodetic(x);
      EXPECT_NEAR(x.norm(), 42164e3, 50e3) << e.sat.str();
      EXPECT_NEAR(g.lat * kRadToDeg, 0.0, 3.0) << e.sat.str();
      EXPECT_NEAR(g.lon * kRadToDeg, slot_deg.at(e.sat.prn), 1.0) << e.sat.str();
      EXPECT_LT((x - at_toe->position).norm(), 580e3) << e.sat.str();
    }
    ++records;
  }
  EXPECT_GT(records, 10);
}

// The records' own rates against a central difference of position and clock over +-0.5 s,
// whose truncation error (h^2 / 6 times the jerk, about 1e-5 m/s on an orbit) is far below
// the 1 mm/s asked: the Doppler rows take these rates instead of differencing the orbit.
constexpr double kHalfStep_s = 0.5;
constexpr double kVelocityTolerance_mps = 1e-3;
constexpr double kDriftTolerance = 1e-15;  // s/s, 0.3 um/s of range rate

template <typename StateAt>
void expectRatesAreDerivatives(const StateAt& state, const GpsTime& t, const std::string& sat) {
  const EphemerisState s = state(t), before = state(t - kHalfStep_s),
                       after = state(t + kHalfStep_s);
  const Vec3 velocity = (after.position - before.position) / (2.0 * kHalfStep_s);
  EXPECT_LT((s.velocity - velocity).norm(), kVelocityTolerance_mps) << sat;
  EXPECT_NEAR(s.clock_drift, (after.clock_s - before.clock_s) / (2.0 * kHalfStep_s),
              kDriftTolerance)
      << sat;
}

// Every Kepler record of the ESBC file (GPS, Galileo, BeiDou MEO, IGSO and GEO) and every
// GLONASS one, within their validity about toe.
TEST(BroadcastRates, VelocityAndClockDriftAreTheStatesDerivatives) {
  OMMGPS_REQUIRE_SHARED("static/esbc-2020-177/ESBC00DNK_R_20201770000_01D_MN.rnx");
  const NavigationData nav = readRinexNavigation(
      (ommgps::test::sharedData() / "static/esbc-2020-177/ESBC00DNK_R_20201770000_01D_MN.rnx")
          .string());
  std::map<System, int> records;
  for (const auto& e : nav.kepler) {
    const auto state = [&](const GpsTime& t) { return *keplerState(e, t); };
    for (double dt : {-3600.0, 0.0, 1800.0})
      expectRatesAreDerivatives(state, e.toe + dt, e.sat.str());
    ++records[e.sat.system];
  }
  for (const auto& g : nav.glonass) {
    const auto state = [&](const GpsTime& t) { return glonassState(g, t); };
    for (double dt : {-900.0, 0.0, 870.0})
      expectRatesAreDerivatives(state, g.toe + dt, g.sat.str());
    ++records[System::Glonass];
  }
  for (const auto system : {System::Gps, System::Galileo, System::Beidou, System::Glonass}) {
    EXPECT_GT(records[system], 10) << static_cast<char>(system);
  }
}

TEST(Glonass, ReturnsTheBroadcastStateAtTbAndIntegratesReversibly) {
  GlonassEphemeris g;
  g.sat = {System::Glonass, 1};
  g.toe = GpsTime::fromWeekTow(1900, 1800.0);
  g.pos = {1.0e7, -2.0e7, 1.2e7};
  g.vel = {1500.0, 1000.0, -2500.0};
  g.acc = {1e-6, -2e-6, 3e-6};
  g.tau_n = 2e-5, g.gamma_n = 1e-12;
  const EphemerisState at_tb = glonassState(g, g.toe);
  EXPECT_EQ(at_tb.position, Vec3(1.0e7, -2.0e7, 1.2e7));
  EXPECT_DOUBLE_EQ(glonassClock(g, g.toe + 600.0), 2e-5 + 6e-10);
  // 15 min forward, then back from that state: within 1 mm of the start (RK4 at 60 s).
  const EphemerisState fwd = glonassState(g, g.toe + 900.0);
  GlonassEphemeris back = g;
  back.toe = g.toe + 900.0;
  for (int i = 0; i < 3; ++i) back.pos[i] = fwd.position[i];
  const EphemerisState v = glonassState(g, g.toe + 900.0 + 1e-3);  // velocity by difference
  for (int i = 0; i < 3; ++i) back.vel[i] = (v.position[i] - fwd.position[i]) / 1e-3;
  EXPECT_LT((glonassState(back, g.toe).position - at_tb.position).norm(), 1.0);
  // Motion is a plausible orbit: about 3.9 km/s at 25 500 km.
  EXPECT_NEAR((fwd.position - at_tb.position).norm() / 900.0, 2900.0, 1200.0);
}

TEST(TransmissionTime, SatelliteClockIsRemovedFromTheSignalTime) {
  const GpsTime t = test::epochTime();
  NavigationData data;
  data.kepler = test::constellation(System::Gps, t);
  const NavigationStore nav(data);
  const double p = 2.1e7;
  const auto s = satelliteAtTransmission(nav, {System::Gps, 1}, t, p);
  ASSERT_TRUE(s);
  const KeplerEphemeris& e = *nav.kepler({System::Gps, 1}, t);
  // t_tx + af(t_tx) = t_rx - P/c, to far below a nanosecond.
  const double closure = (s->transmission_time - (t - p / kSpeedOfLight)) +
                         keplerClockPolynomial(e, s->transmission_time);
  EXPECT_NEAR(closure, 0.0, 1e-15);
  EXPECT_NEAR(s->variance_m2, 2.4 * 2.4, 1e-12);  // accuracy 2.0 m is URA index 0
  EXPECT_EQ(nominalUra(2.41), 3.4);
  EXPECT_EQ(nominalUra(7000.0), 0.0);
}

TEST(SagnacRange, MatchesTheRotatedSatelliteForm) {
  const Vec3 rx = geodeticToEcef({0.6, 0.3, 100.0});
  const Vec3 sat(1.5e7, 1.2e7, 1.8e7);
  // Rotate the satellite by we * tau about Z and take the plain distance (7.3).
  double range = (sat - rx).norm();
  for (int i = 0; i < 3; ++i) {
    const double th = wgs84::kOmegaEarth * range / kSpeedOfLight;
    const Vec3 rot(std::cos(th) * sat.x() + std::sin(th) * sat.y(),
                   -std::sin(th) * sat.x() + std::cos(th) * sat.y(), sat.z());
    range = (rot - rx).norm();
  }
  EXPECT_NEAR(sagnacRange(sat, rx), range, 1e-3);
  EXPECT_GT(std::fabs(sagnacRange(sat, rx) - (sat - rx).norm()), 1.0);
}

TEST(Saastamoinen, HandCalculatedValues) {
  // Sea level, 45 deg, zenith: P = 1013.25 hPa, T = 288.16 K, e = 6.108*0.7*
  // exp((17.15*288.16-4684)/(288.16-38.45)) = 12.0119 hPa; hydrostatic 0.0022768*1013.25
  // = 2.30697 m (cos 2phi = 0); wet 0.002277*(1255/288.16+0.05)*12.0119 = 0.12049 m.
  EXPECT_NEAR(saastamoinenDelay(45.0 * kDegToRad, 0.0, kPi / 2), 2.427455, 1e-5);
  // Berlin 52.5 deg, 100 m, 15 deg elevation: 9.24979 m (same formulas, 1/cos z).
  EXPECT_NEAR(saastamoinenDelay(52.5 * kDegToRad, 100.0, 15.0 * kDegToRad), 9.249789, 1e-5);
  EXPECT_EQ(saastamoinenDelay(0.5, 20000.0, 1.0), 0.0);  // outside the atmosphere model
  EXPECT_EQ(saastamoinenDelay(0.5, 100.0, -0.1), 0.0);
}

TEST(Klobuchar, NightTimeDelayIsTheConstantFiveNanoseconds) {
  // At zenith the slant factor is 1 + 16 (0.53 - 0.5)^3 = 1.000432; at local midnight the
  // cosine term is off, leaving 5 ns: 1.49896 m * 1.000432.
  const Geodetic rx{0.0, 0.0, 0.0};
  const AzEl zenith{0.0, kPi / 2};
  const GpsTime midnight = GpsTime::fromWeekTow(1900, 86400.0 * 3);  // lon 0: local 0 h
  EXPECT_NEAR(klobucharDelay(test::berlinKlobuchar(), rx, zenith, midnight),
              kSpeedOfLight * 5e-9 * 1.000432, 1e-6);
}

TEST(Klobuchar, HandCalculatedDaytimeValue) {
  // Berlin 52.5N 13.4E, az 120 deg, el 30 deg, 12:00 GPST, brdc1580.16n parameters:
  // el = 0.16667 sc, psi = 0.0137/0.27667 - 0.022 = 0.027518; lat_i = 0.29167 + psi cos(A)
  // = 0.27791; lon_i = 0.074444 + psi sin(A)/cos(pi lat_i) = 0.11154; lat_m = lat_i +
  // 0.064 cos(pi (lon_i - 1.617)) = 0.27901; t = 43200 lon_i + 43200 = 48018.4 s;
  // F = 1 + 16 (0.53 - el)^3 = 1.76742; AMP = 5.5264e-9 s; PER = 96957 s; x = 2 pi
  // (t - 50400)/PER = -0.15434; delay = F (5e-9 + AMP (1 - x^2/2 + x^4/24)) = 1.84884e-8 s.
  const Geodetic rx{52.5 * kDegToRad, 13.4 * kDegToRad, 50.0};
  const AzEl ae{120.0 * kDegToRad, 30.0 * kDegToRad};
  const double delay =
      klobucharDelay(test::berlinKlobuchar(), rx, ae, GpsTime::fromWeekTow(1900, 43200.0));
  EXPECT_NEAR(delay, kSpeedOfLight * 1.84884e-8, 0.002);
}

// BeiDou's own Klobuchar (BDS-SIS-ICD-B1I 3.0 5.2.4.7) with the BDSA/BDSB parameters of
// nav_d_exponents_r304.rnx: Wuhan 30.5N 114.3E, az 45 deg, el 40 deg, BDT 06:00:00
// (GPST tow 4 d 6 h 14 s). By hand: psi = pi/2 - E - asin(6378/6753 cos E) = 0.0637979;
// phi_M = asin(sin phi cos psi + cos phi sin psi cos A) = 0.1836030 sc; lambda_M =
// lambda + asin(sin psi sin A / cos phi_M) = 0.6521279 sc; t = 21600 + 43200 lambda_M =
// 49771.93 s; A2 = sum alpha_n |phi_M|^n = 6.64088e-9 s; A4 = sum beta_n |phi_M|^n =
// 81120.3 s; Iz = 5e-9 + A2 cos(2 pi (t - 50400)/A4) = 1.163303e-8 s; slant factor
// 1/sqrt(1 - (6378/6753 cos E)^2) = 1.448606; delay 1.685167e-8 s = 5.05200 m on B1I.
TEST(Klobuchar, BeidouHandCalculatedValueAndNight) {
  const KlobucharParameters bds{{1.1176e-08, 2.9802e-08, -4.1723e-07, 6.5565e-07},
                                {1.4131e+05, -5.2429e+05, 1.3107e+06, -1.3107e+06}};
  const Geodetic rx{30.5 * kDegToRad, 114.3 * kDegToRad, 30.0};
  const AzEl ae{45.0 * kDegToRad, 40.0 * kDegToRad};
  const GpsTime t = GpsTime::fromWeekTow(2111, 4 * 86400.0 + 6 * 3600.0 + 14.0);
  EXPECT_NEAR(beidouKlobucharDelay(bds, rx, ae, t), 5.05200, 1e-4);
  // 12 h later the pierce point is at local 01:49, |t - 50400| > A4/4: the night's 5 ns.
  EXPECT_NEAR(beidouKlobucharDelay(bds, rx, ae, t + 43200.0), kSpeedOfLight * 5e-9 * 1.448606,
              1e-4);
  // On the morning slope the day runs in BDT: BDT 00:50:00 (t = 31171.93 s, Iz =
  // 5.540519e-9 s) gives 2.40614 m; had GPST's 00:50:14 been taken, 2.40926 m.
  const GpsTime morning = GpsTime::fromWeekTow(2111, 4 * 86400.0 + 50 * 60.0 + 14.0);
  EXPECT_NEAR(beidouKlobucharDelay(bds, rx, ae, morning), 2.40614, 1e-4);
}

TEST(AtmosphereModels, AgreeWithRtklib) {
  const rtk::Library lib;
  if (!lib.ok()) GTEST_SKIP() << "librtklib unusable (" << lib.why() << ")";
  const KlobucharParameters k = test::berlinKlobuchar();
  const double ion[8] = {k.alpha[0], k.alpha[1], k.alpha[2], k.alpha[3],
                         k.beta[0],  k.beta[1],  k.beta[2],  k.beta[3]};
  int n = 0;
  for (double lat : {-60.0, -10.0, 35.7, 52.5, 78.0}) {
    for (double lon : {-120.0, 0.0, 13.4, 139.0}) {
      for (double el : {5.0, 15.0, 40.0, 89.0}) {
        for (double az : {0.0, 95.0, 250.0}) {
          for (double tow : {3600.0, 50000.0, 300000.0}) {
            const Geodetic rx{lat * kDegToRad, lon * kDegToRad, 120.0};
            const AzEl ae{az * kDegToRad, el * kDegToRad};
            const double pos[3] = {rx.lat, rx.lon, rx.h}, azel[2] = {ae.azimuth, ae.elevation};
            const auto t = rtk::toRtk(GpsTime::fromWeekTow(2100, tow));
            EXPECT_NEAR(klobucharDelay(k, rx, ae, GpsTime::fromWeekTow(2100, tow)),
                        lib.ionmodel(t, ion, pos, azel), 1e-9);
            EXPECT_NEAR(saastamoinenDelay(rx.lat, rx.h, ae.elevation),
                        lib.tropmodel(t, pos, azel, 0.7), 1e-9);
            ++n;
          }
        }
      }
    }
  }
  EXPECT_EQ(n, 720);
}

TEST(Dop, ZenithPlusThreeOnTheHorizon) {
  // G'G = diag-blocks: EE = NN = 1.5, [UU Ut; tU tt] = [1 -1; -1 4] -> Q_UU = 4/3,
  // Q_tt = 1/3, Q_EE = Q_NN = 2/3.
  const std::vector<AzEl> dirs = {
      {0.0, kPi / 2}, {0.0, 0.0}, {2 * kPi / 3, 0.0}, {4 * kPi / 3, 0.0}};
  const Dops d = dilutionOfPrecision(dirs);
  EXPECT_NEAR(d.hdop, std::sqrt(4.0 / 3.0), 1e-12);
  EXPECT_NEAR(d.vdop, std::sqrt(4.0 / 3.0), 1e-12);
  EXPECT_NEAR(d.pdop, std::sqrt(8.0 / 3.0), 1e-12);
  EXPECT_NEAR(d.tdop, std::sqrt(1.0 / 3.0), 1e-12);
  EXPECT_NEAR(d.gdop, std::sqrt(3.0), 1e-12);
  EXPECT_TRUE(std::isnan(dilutionOfPrecision({dirs.begin(), dirs.begin() + 3}).pdop));
  // The height row (kappa = 1) shrinks the vertical: [2 -1; -1 4] -> Q_UU = 4/7.
  EXPECT_NEAR(dilutionOfPrecision(dirs, 1.0).vdop, std::sqrt(4.0 / 7.0), 1e-12);
}

}  // namespace
}  // namespace ommgps::gnss
