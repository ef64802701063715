#include "ommgps/gnss/spp_solver.hpp"

#include <Eigen/Cholesky>
#include <algorithm>
#include <optional>

#include "ldlt_condition.hpp"
#include "ommgps/gnss/measurement_model.hpp"
#include "ommgps/gnss/satellite_position.hpp"
#include "ommgps/gnss/spp_dop.hpp"
#include "ommgps/gnss/spp_validation.hpp"

namespace ommgps::gnss {
namespace {

constexpr double kMinAprioriRadius = 1e6;  // m; closer to the geocentre means "no a priori"
// m. Elevations, atmosphere and weights are evaluated again only when an iterate moved
// farther than this: over 0.1 m of height the slant troposphere changes by about 0.1 mm
// at 15 deg elevation, and the last iterations and the post-fit pass move far less.
constexpr double kModelRefreshM = 0.1;

// One satellite ready for the adjustment: its observation, broadcast state and correction.
struct Candidate : SppCandidate {
  double correction_m = 0.0;
  double elevation_at_apriori = 0.0;
  const SppSatellite* model_at_apriori = nullptr;  // SppAiding::apriori_models' entry
};

// The adjustment of one fixed satellite set, from a start position.
class Adjustment {
 public:
  Adjustment(const SppOptions& o, const NavigationStore& nav, const GpsTime& t,
             const std::vector<Candidate>& set, bool with_atmosphere, const SppAiding* aid)
      : o_(o), model_(o, nav), t_(t), set_(set), atmosphere_(with_atmosphere), aid_(aid) {
    for (const auto& c : set_) columns_.emplace(clockSystem(c.sat.sat.system), 0);
    int i = 3;
    for (auto& [sys, col] : columns_) col = i++;
    column_of_.reserve(set_.size());
    for (const auto& c : set_) column_of_.push_back(columns_.at(clockSystem(c.sat.sat.system)));
  }

  SppSolution run(const Vec3& start) {
    SppSolution s;
    s.time = t_;
    s.height_aided = heightAided();
    const int unknowns = 3 + static_cast<int>(columns_.size());
    const int rows = static_cast<int>(set_.size()) + (s.height_aided ? 1 : 0);
    if (set_.empty()) return fail(s, SppStatus::NoSatellites, "no usable satellite");
    if (rows < unknowns) {
      return fail(
          s, SppStatus::TooFewObservations,
          std::to_string(rows) + " observations for " + std::to_string(unknowns) + " unknowns");
    }
    x_ = Eigen::VectorXd::Zero(unknowns);
    x_.head<3>() = start;
    // Declared once: each iteration's products and factorisation reuse their storage.
    Eigen::MatrixXd n;
    Eigen::LDLT<Eigen::MatrixXd> ldlt;
    Eigen::VectorXd dx;
    for (s.iterations = 1; s.iterations <= o_.max_iterations; ++s.iterations) {
      linearise(s);
      n.noalias() = h_.transpose() * w_.asDiagonal() * h_;
      ldlt.compute(n);
      if (ldlt.info() != Eigen::Success || !ldlt.isPositive() ||
          !rcondAtLeast(n, ldlt, 1.0 / o_.max_condition)) {
        return fail(s, SppStatus::SingularGeometry, "singular geometry");
      }
      dx = ldlt.solve(h_.transpose() * (w_.asDiagonal() * v_));
      x_ += dx;
      if (dx.norm() < o_.convergence_m) {
        s.covariance = ldlt.solve(Eigen::MatrixXd::Identity(unknowns, unknowns));
        finish(s, rows - unknowns);
        return s;
      }
    }
    s.iterations = o_.max_iterations;
    return fail(s, SppStatus::NotConverged,
                "not converged in " + std::to_string(o_.max_iterations) + " iterations");
  }

 private:
  bool heightAided() const { return aid_ && std::isfinite(aid_->height_m); }

  static SppSolution fail(SppSolution& s, SppStatus status, std::string reason) {
    s.status = status;
    s.reason = std::move(reason);
    s.position = Vec3::Constant(NAN);
    return std::move(s);
  }

  // Residuals v, design H and weights w at the current iterate; per-satellite records.
  void linearise(SppSolution& s) {
    const int rows = static_cast<int>(set_.size()) + (s.height_aided ? 1 : 0);
    h_.setZero(rows, x_.size());
    v_.resize(rows);
    w_.resize(rows);
    const Vec3 rx = x_.head<3>();
    const bool apriori = aprioriModelsServe(rx);
    const Vec3 at = apriori ? aid_->apriori_ecef : rx;
    const bool remodel =
        !modelled_at_ ||
        (apriori ? modelled_at_->ecef != at : (rx - modelled_at_->ecef).norm() > kModelRefreshM);
    if (remodel) modelled_at_ = model_.receiver(at, ecefToGeodetic(at));
    s.satellites.resize(set_.size());
    for (std::size_t i = 0; i < set_.size(); ++i) {
      SppSatellite& u = s.satellites[i];
      if (remodel) model(set_[i], apriori, u);
      u.correction_m = set_[i].correction_m;
      Vec3 los;
      const double range = sagnacRange(u.position, rx, &los);
      const int col = column_of_[i];
      h_.row(i).head<3>() = -los.transpose();
      h_(i, col) = 1.0;
      v_[i] = u.corrected_pseudorange_m + u.correction_m - (range + x_[col]);
      w_[i] = u.weight;
      u.residual_m = v_[i];
    }
    if (s.height_aided) {
      const Geodetic geo = remodel && at == rx ? modelled_at_->geo : ecefToGeodetic(rx);
      const int r = rows - 1;
      h_.row(r).head<3>() << std::cos(geo.lat) * std::cos(geo.lon),
          std::cos(geo.lat) * std::sin(geo.lon), std::sin(geo.lat);
      v_[r] = aid_->height_m - geo.h;
      w_[r] = 1.0 / (aid_->sigma_h_m * aid_->sigma_h_m);
    }
  }

  // Whether the caller's models at its a priori position serve the iterate rx.
  bool aprioriModelsServe(const Vec3& rx) const {
    return aid_ && aid_->apriori_models && atmosphere_ &&
           (rx - aid_->apriori_ecef).norm() <= aid_->apriori_models_radius_m;
  }

  // The satellite's models at modelled_at_: the caller's where they serve.
  void model(const Candidate& c, bool apriori, SppSatellite& u) const {
    if (apriori && c.model_at_apriori) {
      u = *c.model_at_apriori;
    } else {
      model_.evaluate(c, t_, *modelled_at_, atmosphere_, u);
    }
  }

  void finish(SppSolution& s, int dof) {
    linearise(s);  // post-fit residuals and per-satellite models at the solution
    s.status = SppStatus::Ok;
    s.position = x_.head<3>();
    for (const auto& [sys, col] : columns_) s.receiver_clock_m[sys] = x_[col];
    s.nsat = static_cast<int>(set_.size());
    s.dof = dof;
    if (dof > 0) {
      double vv = (v_.array().square() * w_.array()).sum();
      s.sigma0 = std::sqrt(vv / dof);
    }
    std::vector<AzEl> dirs;
    dirs.reserve(s.satellites.size());
    for (const auto& u : s.satellites) dirs.push_back(u.azel);
    s.dop = dilutionOfPrecision(dirs);
    if (s.height_aided) s.aided_dop = dilutionOfPrecision(dirs, o_.sigma_uere_m / aid_->sigma_h_m);
  }

  const SppOptions& o_;
  MeasurementModel model_;
  GpsTime t_;
  const std::vector<Candidate>& set_;
  bool atmosphere_;
  const SppAiding* aid_;
  std::map<System, int> columns_;
  std::vector<int> column_of_;  // each satellite's clock column, looked up once
  // Where the satellites' models were last evaluated.
  std::optional<MeasurementModel::Receiver> modelled_at_;
  Eigen::VectorXd x_, v_, w_;
  Eigen::MatrixXd h_;
};

// The candidates with their corrections (without a correction a satellite is not used) and
// the models the caller gave at an a priori position (else the start-up moves the a priori).
std::vector<Candidate> corrected(const std::vector<SppCandidate>& all,
                                 const PseudorangeCorrections* prc, const SppAiding* aid) {
  std::vector<Candidate> out;
  out.reserve(all.size());
  const bool position = aid && aid->apriori_ecef.norm() >= kMinAprioriRadius;
  const auto* models = position ? aid->apriori_models : nullptr;
  for (std::size_t i = 0; i < all.size(); ++i) {
    const SppCandidate& a = all[i];
    Candidate c{a};
    if (models) c.model_at_apriori = &models->at(i);
    if (prc) {
      const auto it = prc->find(a.sat.sat);
      if (it == prc->end()) continue;
      c.correction_m = it->second;
    }
    out.push_back(c);
  }
  return out;
}

// Mask at the a priori position, then the N highest if asked (7.4).
std::vector<Candidate> masked(std::vector<Candidate>&& all, const Vec3& apriori,
                              const SppOptions& o) {
  // The caller's models give the elevations; the local frame is needed only without them.
  std::optional<Eigen::Matrix3d> enu;
  const auto elevation = [&](const Candidate& c) {
    if (c.model_at_apriori) return c.model_at_apriori->azel.elevation;
    if (!enu) {
      const Geodetic geo = ecefToGeodetic(apriori);
      enu = enuRotation(geo.lat, geo.lon);
    }
    return azimuthElevation(*enu, (c.sat.position - apriori).normalized()).elevation;
  };
  std::vector<Candidate> kept;
  kept.reserve(all.size());
  for (auto& c : all) {
    c.elevation_at_apriori = elevation(c);
    if (c.elevation_at_apriori >= o.elevation_mask_deg * kDegToRad) kept.push_back(std::move(c));
  }
  if (o.max_satellites > 0 && static_cast<int>(kept.size()) > o.max_satellites) {
    std::partial_sort(kept.begin(), kept.begin() + o.max_satellites, kept.end(),
                      [](const Candidate& a, const Candidate& b) {
                        return a.elevation_at_apriori > b.elevation_at_apriori;
                      });
    kept.resize(o.max_satellites);
  }
  return kept;
}

}  // namespace

const char* toString(SppStatus status) {
  switch (status) {
    case SppStatus::Ok:
      return "ok";
    case SppStatus::NoSatellites:
      return "no-satellites";
    case SppStatus::TooFewObservations:
      return "too-few-observations";
    case SppStatus::SingularGeometry:
      return "singular-geometry";
    case SppStatus::NotConverged:
      return "not-converged";
    case SppStatus::ValidationFailed:
      return "validation-failed";
  }
  return "unknown";
}

std::string statusText(const SppSolution& s) {
  std::string text = toString(s.status);
  if (s.status == SppStatus::ValidationFailed) text += ": " + s.reason;
  return text;
}

SppSolver::SppSolver(SppOptions options) : options_(std::move(options)) {}

std::vector<SppCandidate> SppSolver::candidates(const ObservationEpoch& epoch,
                                                const NavigationStore& nav) const {
  return MeasurementModel(options_, nav).candidates(epoch);
}

SppSolution SppSolver::solve(const ObservationEpoch& epoch, const NavigationStore& nav,
                             const SppAiding* aiding,
                             const PseudorangeCorrections* corrections) const {
  return solve(epoch.time, candidates(epoch, nav), nav, aiding, corrections);
}

SppSolution SppSolver::solve(const GpsTime& t, const std::vector<SppCandidate>& satellites,
                             const NavigationStore& nav, const SppAiding* aiding,
                             const PseudorangeCorrections* corrections) const {
  std::vector<Candidate> all = corrected(satellites, corrections, aiding);
  Vec3 apriori = aiding ? aiding->apriori_ecef : Vec3::Zero();
  if (apriori.norm() < kMinAprioriRadius) {
    // Start-up (7.4): no mask, no atmosphere and no height row (its gradient needs a
    // position) until there is a position to evaluate them.
    SppSolution start = Adjustment(options_, nav, t, all, false, nullptr).run(apriori);
    if (!start.ok()) return start;
    apriori = start.position;
  }
  const std::vector<Candidate> set = masked(std::move(all), apriori, options_);
  SppSolution s = Adjustment(options_, nav, t, set, true, aiding).run(apriori);
  if (!s.ok() || !(options_.validate || options_.raim_fde)) return s;
  const std::string failure = validationFailure(s, options_);
  if (failure.empty()) return s;
  if (options_.raim_fde && s.nsat >= options_.fde_min_satellites) {
    SppSolution best;
    double best_rms = INFINITY;
    for (std::size_t i = 0; i < set.size(); ++i) {
      std::vector<Candidate> subset = set;
      subset.erase(subset.begin() + static_cast<long>(i));
      SppSolution trial = Adjustment(options_, nav, t, subset, true, aiding).run(s.position);
      if (!trial.ok() || !validationFailure(trial, options_).empty()) continue;
      const double rms = std::sqrt(weightedSquareSum(trial) / trial.nsat);
      if (rms < best_rms) {
        best_rms = rms;
        best = std::move(trial);
        best.excluded = {set[i].sat.sat};
      }
    }
    if (std::isfinite(best_rms)) return best;
  }
  s.status = SppStatus::ValidationFailed;
  s.reason = failure;
  return s;
}

}  // namespace ommgps::gnss
