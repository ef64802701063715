#pragma once
// Every tunable number of the single point positioning solver (ALGORITHMS.md 7 and 8).
// The pseudorange of each satellite is chosen by gnss/signal_selection.hpp.

#include <vector>

#include "ommgps/gnss/observation.hpp"
#include "ommgps/gnss/saastamoinen.hpp"
#include "ommgps/gnss/satellite_position.hpp"

namespace ommgps::gnss {

// ElevationLinear (the default): a^2 + b^2 / sin el, RTKLIB 2.4.2's varerr and that of
// Debian's rnx2rtkp 2.4.3 b34. Elevation: a^2 + (b / sin el)^2, ALGORITHMS.md 7.7's form.
// Over the static stations together (issue 15) the linear form is the better: with it
// ommgps spp and rnx2rtkp agree to the millimetre on GPS, while the squared one is 0.1 to
// 0.8 % worse on the GPS p95 of every station. No choice of a, b, URA factor or C/N0
// reference beats rnx2rtkp on all of them: the errors left are the broadcast orbits',
// clocks' and ionosphere's, hours long, not noise that weights could average out.
enum class SppWeighting { Elevation, ElevationLinear, Uniform };

struct SppOptions {
  std::vector<System> systems = {System::Gps};  // systems used; others are ignored [R]
  double elevation_mask_deg = 15.0;             // deg, at the a priori position [P]
  int max_satellites = 0;                       // keep the N highest after the mask; 0 = all [R]
  bool use_ionosphere = true;                   // Klobuchar from the navigation header [S]
  double iono_absent_sigma_m = 5.0;  // m, I = 0 with this sigma where no Klobuchar set [R]
  double iono_sigma_factor = 0.5;    // sigma_I = factor * I on GPS L1 (RTKLIB ERR_BRDCI) [S]
  bool use_troposphere = true;       // Saastamoinen, standard atmosphere [S]
  double tropo_sigma_m = 0.3;        // m, sigma_T = this / (sin el + 0.1) (RTKLIB) [S]
  StandardAtmosphere atmosphere;     // relative humidity 0.7 [S]
  SatelliteModel satellite;          // TGD, relativity, GLONASS sigma [S]
  // GPS C1W and GLONASS C1P before C/A where tracked: the broadcast clocks and TGD are
  // the P code's (gnss/signal_selection.hpp) [R]
  bool precision_code_first = true;
  SppWeighting weighting = SppWeighting::ElevationLinear;  // 7.7 [R]
  double sigma_a_m = 0.3;         // m, elevation-independent code sigma [S]
  double sigma_b_m = 0.3;         // m, code sigma term divided by sin(el) [S]
  double sigma_codebias_m = 0.3;  // m, code bias sigma [S]
  // The broadcast URA/SISA variance enters the weight times this: the URA bounds the
  // orbit and clock error conservatively, and at full size it flattens the elevation
  // weighting (issue 15) [R]
  double broadcast_variance_factor = 1.0;
  // dB-Hz; below it the code variance (a^2 + elevation term) grows by 10^((ref - C/N0)/10)
  // (the tight estimator's cn0_ref_dbhz form); 0 = no C/N0 weighting [R]
  double cn0_ref_dbhz = 0.0;
  // GLONASS code sigma (a and elevation terms) times this: its FDMA code is the noisier
  // (RTKLIB's EFACT_GLO) [S]
  double glonass_code_factor = 1.5;
  int max_iterations = 10;             // least-squares iterations [S]
  double convergence_m = 1e-4;         // m, stop when the update norm is below [S]
  double max_condition = 1e12;         // normal matrix condition number limit [S]
  double pr_min_m = 1.8e7;             // m, plausible pseudorange, lower bound [R]
  double pr_max_m = 3.0e7;             // m, upper bound for MEO satellites [R]
  double pr_max_high_orbit_m = 4.4e7;  // m, upper bound for BeiDou/QZSS GEO and IGSO [R]
  bool validate = true;          // chi-square and GDOP test (7.10); a failing epoch says why [R]
  double chi2_alpha = 0.001;     // false-alarm probability of the chi-square test [R]
  double max_gdop = 30.0;        // GDOP limit of the validation [S]
  bool raim_fde = false;         // single-satellite exclusion when validation fails [R]
  int fde_min_satellites = 6;    // satellites needed to try an exclusion (7.10) [S]
  double sigma_uere_m = 1.0;     // m, UERE used for the aided DOP row [R]
  bool doppler_velocity = true;  // velocity and clock drift from D1 (spp_velocity.hpp) [R]
  // m/s; while a range-rate residual exceeds this, the worst-fitting Doppler (multipath,
  // a slip) is excluded; with 5 or fewer left there is no velocity [R]
  double doppler_max_residual_mps = 0.5;
};

}  // namespace ommgps::gnss
