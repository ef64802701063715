#pragma once
// The receiver: for one epoch, which satellites it tracks and the L1 code pseudoranges and
// C/N0 it logs. Ranges and satellite clocks come from the broadcast records through the gnss
// module's own orbit code, so they agree with the navigation file as written; to them are
// added the receiver clock, the true atmosphere, the urban canyon (blockage, reflected
// extra path, C/N0 loss), line-of-sight multipath and thermal noise by C/N0.

#include <map>
#include <optional>
#include <vector>

#include "ommgps/gnss/navigation_store.hpp"
#include "ommgps/gnss/observation.hpp"
#include "ommgps/simulation/atmosphere_errors.hpp"
#include "ommgps/simulation/random.hpp"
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
};

// Geometric range (Earth rotation included, gnss::sagnacRange) and total satellite clock
// (relativity and single-frequency group delay included) of a signal received at GPST t_rx.
struct Transmission {
  double range_m = 0.0;
  double clock_s = 0.0;
  Vec3 satellite = Vec3::Zero();  // ECEF at transmission
};
std::optional<Transmission> transmission(const gnss::KeplerEphemeris& eph, const GpsTime& t_rx,
                                         const Vec3& receiver);

struct SatelliteLook {
  gnss::SatId sat;
  AzEl azel;
  PathKind path = PathKind::LineOfSight;
  double cn0_dbhz = 0.0;
  bool tracked = false;
};

struct ReceivedEpoch {
  gnss::ObservationEpoch epoch;
  std::vector<SatelliteLook> looks;  // every satellite above elevation_min_deg
};

// Where the antenna is, in all the frames the models need.
struct AntennaState {
  Vec3 ecef = Vec3::Zero();
  Geodetic geodetic;
  double orthometric_height_m = 0.0;
  AntennaPose street;
};

class PseudorangeModel {
 public:
  PseudorangeModel(const ReceiverOptions& options, const gnss::NavigationStore& nav,
                   std::vector<gnss::SatId> satellites, Rng rng);

  // tag: the receiver's time tag (GPST + clock bias). Advances the multipath processes 1 s.
  ReceivedEpoch observe(const GpsTime& tag, double clock_bias_s, const AntennaState& antenna,
                        const UrbanCanyon& canyon, const TrueAtmosphere& atmosphere);

 private:
  double multipath(const gnss::SatId& sat, double elevation);

  ReceiverOptions options_;
  const gnss::NavigationStore& nav_;
  std::vector<gnss::SatId> satellites_;
  std::map<gnss::SatId, double> multipath_m_;
  Rng rng_;
};

}  // namespace ommgps::sim
