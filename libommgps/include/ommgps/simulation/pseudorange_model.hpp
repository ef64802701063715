#pragma once
// The receiver: for one epoch, which satellites it tracks and what it logs of each: the code
// pseudorange, the Doppler, the carrier phase and the C/N0 of the system's first civil signal
// (GPS L1 C/A and Galileo E1 as C1C/D1C/L1C/S1C, BeiDou B1I as C2I/D2I/L2I/S2I). Ranges and
// satellite clocks come from the broadcast records through the gnss module's own orbit code,
// so they agree with the navigation file as written; to them are added the receiver clock,
// the true atmosphere, the urban canyon (blockage, reflected extra path, C/N0 loss),
// line-of-sight multipath and thermal noise by C/N0.
//
// Carrier phase (cycles) = (range + c (dt_rx - dt_sat) + troposphere - ionosphere) / lambda
// + N + noise: the ionosphere advances the phase as much as it delays the code. N is an
// integer drawn afresh at the start of each arc, and that epoch's phase carries the RINEX
// loss-of-lock indicator (LLI bit 0). An arc ends where the satellite is not tracked (blocked,
// below the mask or the tracking threshold) or is received only by reflection: NLOS epochs
// carry code, Doppler and C/N0 but no phase (the reflected carrier is not held in lock), so
// every written phase without LLI continues the line-of-sight arc of the epoch before.
// Doppler (Hz) = -(range rate + c (drift_rx - drift_sat)) / lambda + noise (RINEX sign: an
// approaching satellite has a positive Doppler). A reflection off a facade parallel to the
// street keeps the along-street range rate of the direct path, so NLOS Doppler is the direct
// one with a wider spread (doppler_nlos_sigma_mps). Phase carries no multipath.

#include <map>
#include <optional>
#include <string>
#include <vector>

#include "ommgps/gnss/navigation_store.hpp"
#include "ommgps/gnss/observation.hpp"
#include "ommgps/simulation/atmosphere_errors.hpp"
#include "ommgps/simulation/random.hpp"
#include "ommgps/simulation/receiver_clock.hpp"
#include "ommgps/simulation/urban_canyon.hpp"

namespace ommgps::sim {

struct ReceiverOptions {
  double elevation_min_deg = 5.0;     // deg, the receiver tracks nothing lower [R]
  double cn0_zenith_dbhz = 47.0;      // dB-Hz, line-of-sight C/N0 at the zenith [R]
  double cn0_horizon_dbhz = 35.0;     // dB-Hz, ... at the horizon (antenna gain roll-off) [R]
  double cn0_nlos_loss_db = 8.0;      // dB, reflection and polarisation loss of NLOS [R]
  double cn0_sd_db = 1.5;             // dB, epoch-to-epoch C/N0 noise [R]
  double cn0_track_min_dbhz = 26.0;   // dB-Hz, tracking threshold [R]
  double code_sigma_45dbhz_m = 0.5;   // m, thermal code noise 1 sigma at 45 dB-Hz [R]
  double multipath_los_m = 2.0;       // m, LOS multipath 1 sigma at the horizon (x cos^2 el) [R]
  double multipath_time_s = 8.0;      // s, its correlation time [R]
  double nlos_diffuse_mean_m = 20.0;  // m, mean exponential NLOS excess beyond the mirror path
                                      // (diffraction, further bounces) [R]
  double doppler_sigma_45dbhz_mps = 0.03;  // m/s, range-rate noise of D 1 sigma at 45 dB-Hz [R]
  double doppler_nlos_sigma_mps = 0.3;     // m/s, more range-rate spread when reflected [R]
  double phase_sigma_45dbhz_m = 0.002;     // m, carrier phase noise 1 sigma at 45 dB-Hz [R]
};

// The carrier of the signal written for a system (Hz): 1575.42 MHz, BeiDou B1I 1561.098 MHz.
double carrierHz(gnss::System system);
// The RINEX 3 codes written for a system, in column order: code, phase, Doppler, C/N0.
std::vector<std::string> observationCodes(gnss::System system);

// Geometric range (Earth rotation included, gnss::sagnacRange) and total satellite clock
// (relativity and single-frequency group delay included) of a signal received at GPST t_rx.
struct Transmission {
  double range_m = 0.0;
  double clock_s = 0.0;
  Vec3 satellite = Vec3::Zero();  // ECEF at transmission
};
std::optional<Transmission> transmission(const gnss::KeplerEphemeris& eph, const GpsTime& t_rx,
                                         const Vec3& receiver);

// What a tracked signal's measurements are made of before their noise (m, m/s, s, s/s).
struct SignalTruth {
  double range_m = 0.0;         // geometric, Sagnac included (Transmission::range_m)
  double range_rate_mps = 0.0;  // its rate: satellite and antenna motion on the line of sight
  double satellite_clock_s = 0.0, satellite_clock_drift = 0.0;
  double iono_m = 0.0;  // group delay at the signal's carrier
  double tropo_m = 0.0;
  double canyon_m = 0.0;          // code only: reflected extra path + diffuse excess, or multipath
  double ambiguity_cycles = 0.0;  // N of the phase arc (line of sight only)
};

struct SatelliteLook {
  gnss::SatId sat;
  AzEl azel;
  PathKind path = PathKind::LineOfSight;
  double cn0_dbhz = 0.0;
  bool tracked = false;
  bool phase = false;      // a carrier phase was written (tracked in line of sight)
  bool lost_lock = false;  // ... starting a new arc, with LLI bit 0 set
  SignalTruth truth;       // filled where tracked
};

struct ReceivedEpoch {
  gnss::ObservationEpoch epoch;
  std::vector<SatelliteLook> looks;  // every satellite above elevation_min_deg
};

// Where the antenna is, in all the frames the models need.
struct AntennaState {
  Vec3 ecef = Vec3::Zero();
  Vec3 velocity = Vec3::Zero();  // m/s, ECEF
  Geodetic geodetic;
  double orthometric_height_m = 0.0;
  AntennaPose street;
};

class PseudorangeModel {
 public:
  PseudorangeModel(const ReceiverOptions& options, const gnss::NavigationStore& nav,
                   std::vector<gnss::SatId> satellites, Rng rng);

  // tag: the receiver's time tag (GPST + clock bias). Advances the multipath processes 1 s.
  // Epochs are 1 s apart and in order: a phase arc continues only from the epoch before.
  ReceivedEpoch observe(const GpsTime& tag, const ReceiverClockSample& clock,
                        const AntennaState& antenna, const UrbanCanyon& canyon,
                        const TrueAtmosphere& atmosphere);

 private:
  // Each system draws from streams of its own, so that adding a system, or the carrier
  // measurements, leaves another system's code and C/N0 values as they were.
  struct Streams {
    Rng code, carrier;
  };
  struct Surroundings {
    const AntennaState& antenna;
    const UrbanCanyon& canyon;
    const TrueAtmosphere& atmosphere;
  };
  Streams& streams(gnss::System system);
  double multipath(const gnss::SatId& sat, double elevation, Rng& rng);
  // nullopt below the mask or without a record; obs is filled where the look is tracked.
  std::optional<SatelliteLook> receive(const gnss::SatId& sat, const GpsTime& t_rx,
                                       const ReceiverClockSample& clock, const Surroundings& where,
                                       gnss::SatObservation& obs);
  std::optional<SignalTruth> truthOf(const gnss::KeplerEphemeris& eph, const Transmission& tx,
                                     const GpsTime& t_rx, const AntennaState& antenna,
                                     const AzEl& azel, const TrueAtmosphere& atmosphere) const;
  // Appends the phase (line of sight only) and the Doppler of a tracked look.
  void carrier(SatelliteLook& look, const ReceiverClockSample& clock, gnss::SatObservation& obs);

  ReceiverOptions options_;
  const gnss::NavigationStore& nav_;
  std::vector<gnss::SatId> satellites_;
  std::map<gnss::SatId, double> multipath_m_;
  std::map<gnss::SatId, double> ambiguity_;  // satellites in line-of-sight lock: their N
  Rng rng_;
  std::map<gnss::System, Streams> streams_;
};

}  // namespace ommgps::sim
