#pragma once
// Every tunable number of the route-constrained tight estimator (ALGORITHMS.md 12 [D]). The
// defaults were chosen over the smartLoc Berlin drive and the simulated london-canyon trip,
// seeds 1-8, together (README "The tight estimator"); none is fitted to one trace.

namespace ommgps::engine {

enum class RobustLoss {
  cauchy,  // w = 1 / (1 + (u/c)^2): a reflected signal's weight falls to ~0
  huber,   // w = min(1, c/|u|): linear beyond c, never voted out entirely
};

struct TightParameters {
  // Pseudorange sigma: sqrt(a^2 + (b / sin el)^2) before the C/N0 and correlation factors,
  // with the SPP's orbit, ionosphere and troposphere variances added.
  double pr_sigma_m = 2.0;     // m, a: elevation-independent code noise and multipath
  double pr_sigma_el_m = 2.0;  // m, b: the part that grows at low elevation
  // dB-Hz. Below it the variance grows by 10^((ref - C/N0)/10): weak signals in a street are
  // mostly reflections. 0 turns C/N0 weighting off.
  double cn0_ref_dbhz = 45.0;
  // s. Code multipath and NLOS errors stay for seconds: at epoch spacing dt shorter than
  // this, the variance is multiplied by this / dt, so a 5 Hz receiver does not count one
  // reflection five times a second.
  double pr_correlation_s = 1.0;
  // m/s, range-rate sigma from D (before C/N0 weighting). Not the receiver's 0.05 m/s: a
  // reflection off a wall across the street reverses the along-street part of the Doppler,
  // and at 0.3 m/s such rates pulled smartLoc's speed 10 % low.
  double doppler_sigma_mps = 1.0;
  // Time-differenced carrier phase over continuous arcs (no loss of lock), between
  // consecutive GNSS epochs: a chainage step good to centimetres where the signal is direct.
  bool tdcp = true;
  // m, one carrier step's sigma before C/N0 weighting. Not the receiver's millimetres: in a
  // street a reflected signal's path length changes from epoch to epoch, and the Doppler of
  // the same loop follows it. At 0.1 m and less smartLoc's no-odometer run diverged; 0.5 m
  // was best there and cost the simulator 0.2 m.
  double tdcp_sigma_m = 0.5;
  // m/s: the vehicle's motion off the route line (lane changes, the line's own shape), which
  // a step along the line cannot tell; times the epoch spacing, across the line of sight.
  double tdcp_path_sigma_mps = 0.3;
  double tdcp_max_gap_s = 10.0;  // s, longer between epochs and the arcs are taken as broken
  // m: a carrier step further than this from the Doppler's (the mean range rate times the
  // spacing) is a slip or a reflection's path change, and is not used.
  double tdcp_doppler_gate_m = 0.3;
  // s: the broadcast orbits and clocks are evaluated exactly at nodes this far apart and
  // interpolated between (gnss/orbit_cache.hpp: at 30 s, 0.13 mm at most by the curve's
  // bound, 0.055 mm measured over a real day of every system); 0: exactly at every epoch,
  // as the paper's loop and the SPP do.
  double orbit_node_spacing_s = 30.0;
  // m: the raw fix's iterates within this distance of the prediction keep the satellites'
  // models evaluated there (troposphere, ionosphere, elevations and weights) rather than
  // evaluating them again. They lag by at most this distance: about 1 mm of slant
  // troposphere per metre at 15 deg elevation, far below the raw fix's own error.
  double raw_fix_model_radius_m = 10.0;
  double fix_sigma_m = 5.0;  // m, along-route sigma of a GPS-derived fix (--fixes)
  // s: how long a fix's error stays. At epoch spacing dt shorter than this, its variance is
  // multiplied by this / dt, as pr_correlation_s does the pseudoranges'. A receiver's fixes
  // in a street are off by the same reflections for many seconds: the seeds' own single
  // point fixes' errors are correlated over 19-45 s (1 + 2 sum of their autocorrelation),
  // 30 s in the median. At 1 s (each fix new) the filter followed a minute of fixes 20-40 m
  // ahead and its bound held 71-91 % of the epochs without an odometer; at 30 s, 94-99 %.
  // Three fixes or more voted out in a row over longer than this outvote the state: the
  // filter restarts its chainage at the latest.
  double fix_correlation_s = 30.0;
  RobustLoss robust_loss = RobustLoss::cauchy;
  double robust_c = 2.0;  // normalised residual scale of the loss
  int irls_iterations = 6;
  // Normalised post-fit residual beyond which a measurement is dropped for the epoch
  // (used = false); the Cauchy weight there is 0.1.
  double gate_sigmas = 6.0;

  // Motion: s_k+1 = s_k + scale * dd + w, sigma(w) = a + b |dd| (with an odometer), else
  // constant speed driven by acceleration noise.
  double odo_sigma_m = 0.05;       // m, a
  double odo_sigma_frac = 0.01;    // b
  double scale_init_sigma = 0.03;  // odometer scale factor's first sigma around 1
  // 1/sqrt(s), random walk of the scale factor. A wheel's scale follows its load, pressure,
  // slip and the side of the bend it is on: smartLoc's ranges 0.986-0.998 over stretches of
  // 100-400 m in 275 s, the simulator's drifts 0.7 % in 450 s (seed 7), both beyond what 1e-4
  // allowed (0.17 % in 275 s).
  double scale_rw = 3e-4;
  double speed_rw_mps = 0.3;      // m/s per sqrt(s), speed beyond the odometer's step speed
  double accel_sigma_mps2 = 1.5;  // m/s^2, without an odometer
  // Receiver clock: bias a random walk around the drift, drift a random walk.
  double clock_rw_m = 30.0;         // m per sqrt(s): nearly free, so a clock jump is no outlier
  double clock_drift_rw_mps = 1.0;  // m/s per sqrt(s)
  // m: a clock the epoch's pseudoranges put this far (and beyond gate_sigmas of its sigma)
  // from its prediction has jumped, as receivers that keep their clock within 1 ms do
  // (299.8 km): the clocks restart unknown instead of the whole epoch being voted out.
  double clock_jump_m = 100.0;

  double route_sigma_m = 2.0;  // m, error of the route line (cross-track and along) [D]
  // m: the distance over which the line's error stays (a Gauss-Markov process along the
  // route). Across, for bound95_m: a vehicle beside the line drives offset x turn more or
  // less than the line at each bend, which the odometer and the carrier steps carry on.
  // Along, in the motion model: the line's length between two epochs departs from the
  // distance driven by 2 route_sigma_m^2 (1 - exp(-ds / this)) in variance, 0.2 m^2 over 5 m.
  double route_error_length_m = 200.0;
  // The share of route_sigma_m x turn by which the filter lets the chainage slip at a bend
  // (its process noise; the bound counts the whole, correlated from bend to bend). 0.5 was
  // best over smartLoc on its route and moved 2 m, and the seeds on routes 2 m off: 0.25 and
  // 1 did worse on one or the other.
  double bend_slip_share = 0.5;
  // The bound's measurement variance (for bound95_m and sigma_along_m) over the model's the
  // filter weighs with: the pseudoranges' long-run error level, measured from their post-fit
  // residuals (engine/tight/error_level.hpp), times this. The filter weighs each epoch as
  // new, but multipath and reflections stay for seconds, longer and larger in a real street
  // than in the simulator: against the same model the level is about 4.7 on smartLoc and 0.3
  // on the seeds, which no one fixed factor held both of. The residuals see only part of the
  // error (what the satellites share goes to the clocks, what lies along the route to the
  // chainage), hence a scale: 4 was chosen over smartLoc (on its route, exact, moved, without
  // its odometer) and the eight seeds (on their lines, told they are exact, and lines 2 m
  // off); 3 took the moved route and a seed's exact line below 0.90, 5 the run without an
  // odometer and a seed's exact line above 0.99.
  double bound_level_scale = 4.0;
  double bound_level_lag_s = 10.0;     // s, how far back a satellite's residuals count
  double bound_level_window_s = 60.0;  // s, the level's memory (30 and 120 s: the same)
  // s, at least this long the bound takes the code's errors to stay: its factor is at least
  // this over the epoch spacing. 1: the filter's own model, where the level is below it.
  double bound_correlation_s = 1.0;

  // Initialisation: a discrete Bayes filter over the route's chainage.
  double init_grid_m = 1.0;          // m, cell size
  double init_peak_window_m = 10.0;  // m, half-width of the mode's mass
  double init_peak_mass = 0.95;      // the mode's share of the posterior that starts the filter
  int init_max_epochs = 50;          // GNSS epochs after which the mode is taken anyway
  double init_speed_max_mps = 30.0;  // m/s, how far the vehicle may go between epochs
                                     // without an odometer, while searching
  // Reacquisition: after this many GNSS epochs in a row with fewer than 2 pseudoranges
  // within the gate (of 4 or more), the search runs again over reacquire_window_m around s.
  // Without an odometer, a sigma_along_m past reacquire_window_m is a position lost: the
  // estimator starts again as at the trip's start.
  int reacquire_after_epochs = 10;
  double reacquire_window_m = 300.0;  // m, half-width

  double smoother_lag_s = 30.0;  // s, at least this much later data smooths each epoch
};

}  // namespace ommgps::engine
