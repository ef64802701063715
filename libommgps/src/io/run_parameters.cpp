#include "ommgps/io/run_parameters.hpp"

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <limits>
#include <nlohmann/json.hpp>
#include <stdexcept>
#include <utility>

#include "ommgps/core/input_error.hpp"
#include "ommgps/gnss/navigation_coverage.hpp"

namespace ommgps::io {
namespace {

using Setter = std::function<void(RunParameters&, const std::string&)>;
using Getter = std::function<std::string(const RunParameters&)>;

[[noreturn]] void refuse(const std::string& name, const std::string& value,
                         const std::string& expected) {
  throw InputError("parameter '" + name + "'", "value '" + value + "': expected " + expected);
}

std::string formatNumber(double v) {
  if (v == std::numeric_limits<double>::infinity()) return "inf";
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.10g", v);
  return buf;
}

double parseNumber(const std::string& name, const std::string& text) {
  if (text == "inf" || text == "infinity") return std::numeric_limits<double>::infinity();
  char* end = nullptr;
  errno = 0;
  const double v = std::strtod(text.c_str(), &end);
  if (text.empty() || *end != '\0' || errno == ERANGE || std::isnan(v)) {
    refuse(name, text, "a number");
  }
  return v;
}

bool parseBool(const std::string& name, const std::string& t) {
  if (t == "true" || t == "1" || t == "yes" || t == "on") return true;
  if (t == "false" || t == "0" || t == "no" || t == "off") return false;
  refuse(name, t, "true or false");
}

template <class E>
using Choices = std::vector<std::pair<const char*, E>>;

std::string choiceList(const std::vector<std::string>& names) {
  std::string s;
  for (const auto& n : names) s += (s.empty() ? "" : "|") + n;
  return s;
}

std::vector<gnss::System> parseSystems(const std::string& name, const std::string& text) {
  std::vector<gnss::System> out;
  for (size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (c == ',' || c == ' ') continue;
    if (c != 'G' && c != 'R' && c != 'E' && c != 'C' && c != 'J') {
      refuse(name, text, "auto, or a list of systems from G,R,E,C,J such as G,E");
    }
    out.push_back(static_cast<gnss::System>(c));
  }
  if (out.empty()) refuse(name, text, "at least one system");
  return out;
}

// Builds the table: each add* call binds one parameter to the field an accessor returns.
class TableBuilder {
 public:
  TableBuilder(std::vector<ParameterInfo>& infos, std::vector<ParameterRegistry::Binding>& b)
      : infos_(infos), bindings_(b) {}

  void group(const char* g) { group_ = g; }

  template <class F>
  void real(const char* name, const char* unit, const char* meaning, F field, double lo = -HUGE_VAL,
            double hi = HUGE_VAL) {
    add(
        name, unit, meaning,
        [=](RunParameters& p, const std::string& t) {
          const double v = parseNumber(name, t);
          if (v < lo || v > hi) {
            refuse(name, t, "a number in [" + formatNumber(lo) + ", " + formatNumber(hi) + "]");
          }
          field(p) = v;
        },
        [=](const RunParameters& p) { return formatNumber(field(const_cast<RunParameters&>(p))); });
  }

  template <class F>
  void integer(const char* name, const char* unit, const char* meaning, F field, double lo,
               double hi) {
    using T = std::decay_t<decltype(field(std::declval<RunParameters&>()))>;
    add(
        name, unit, meaning,
        [=](RunParameters& p, const std::string& t) {
          const double v = parseNumber(name, t);
          if (std::isinf(v) && v > 0 && hi >= static_cast<double>(std::numeric_limits<T>::max())) {
            return void(field(p) = std::numeric_limits<T>::max());  // "inf": never
          }
          if (v != std::floor(v) || v < lo || v > hi) {
            refuse(name, t, "a whole number from " + formatNumber(lo) + " to " + formatNumber(hi));
          }
          field(p) = static_cast<T>(v);
        },
        [=](const RunParameters& p) {
          const auto v = field(const_cast<RunParameters&>(p));
          return v == std::numeric_limits<T>::max() ? std::string("inf") : std::to_string(v);
        });
  }

  template <class F>
  void boolean(const char* name, const char* meaning, F field) {
    add(
        name, "true|false", meaning,
        [=](RunParameters& p, const std::string& t) { field(p) = parseBool(name, t); },
        [=](const RunParameters& p) {
          return std::string(field(const_cast<RunParameters&>(p)) ? "true" : "false");
        });
  }

  template <class E, class F>
  void choice(const char* name, const char* meaning, Choices<E> choices, F field) {
    std::vector<std::string> names;
    for (const auto& c : choices) names.push_back(c.first);
    const std::string list = choiceList(names);
    add(
        name, list.c_str(), meaning,
        [=](RunParameters& p, const std::string& t) {
          for (const auto& c : choices) {
            if (t == c.first) return void(field(p) = c.second);
          }
          refuse(name, t, "one of " + list);
        },
        [=](const RunParameters& p) {
          const E v = field(const_cast<RunParameters&>(p));
          for (const auto& c : choices) {
            if (c.second == v) return std::string(c.first);
          }
          return std::string("?");
        });
  }

  void add(const char* name, const char* unit, const char* meaning, Setter set, Getter get) {
    static const RunParameters kDefaults;
    // Lookups take the first entry of a name: a second one would be unreachable, or would
    // shadow a parameter added later in the table (a programming error, not an input one).
    for (const auto& i : infos_) {
      if (i.name == name) throw std::logic_error(std::string("parameter '") + name + "' twice");
    }
    infos_.push_back({name, group_, unit, get(kDefaults), meaning});
    bindings_.push_back({std::move(set), std::move(get)});
  }

 private:
  std::vector<ParameterInfo>& infos_;
  std::vector<ParameterRegistry::Binding>& bindings_;
  const char* group_ = "";
};

#define FIELD(expr)                \
  [](RunParameters & p) -> auto& { \
    return p.expr;                 \
  }

void addSpp(TableBuilder& t) {
  t.group("spp");
  t.add(
      "systems", "G,R,E,C,J",
      "satellite systems used in the solution; auto: G for spp and the paper's loop, every "
      "system for tight",
      [](RunParameters& p, const std::string& v) {
        p.engine.systems_auto = v == "auto";
        p.engine.spp.systems =
            p.engine.systems_auto ? gnss::SppOptions{}.systems : parseSystems("systems", v);
      },
      [](const RunParameters& p) {
        return p.engine.systems_auto ? std::string("auto")
                                     : gnss::systemsText(p.engine.spp.systems);
      });
  t.real("elevation_mask_deg", "deg", "elevation mask at the a priori position",
         FIELD(engine.spp.elevation_mask_deg), 0.0, 90.0);
  t.integer("max_satellites", "", "keep only the N highest satellites (0: all)",
            FIELD(engine.spp.max_satellites), 0, 200);
  t.boolean("iono", "Klobuchar ionosphere from the navigation header",
            FIELD(engine.spp.use_ionosphere));
  t.boolean("tropo", "Saastamoinen troposphere", FIELD(engine.spp.use_troposphere));
  t.real("rel_humidity", "", "relative humidity of the standard atmosphere",
         FIELD(engine.spp.atmosphere.relative_humidity), 0.0, 1.0);
  t.choice<gnss::SppWeighting>("weights", "pseudorange weights",
                               {{"elevation", gnss::SppWeighting::Elevation},
                                {"elevation-linear", gnss::SppWeighting::ElevationLinear},
                                {"uniform", gnss::SppWeighting::Uniform}},
                               FIELD(engine.spp.weighting));
  t.real("sigma_a_m", "m", "code sigma, constant term", FIELD(engine.spp.sigma_a_m), 0.0);
  t.real("sigma_b_m", "m", "code sigma, term divided by sin(elevation)",
         FIELD(engine.spp.sigma_b_m), 0.0);
  t.real("sigma_codebias_m", "m", "code bias sigma", FIELD(engine.spp.sigma_codebias_m), 0.0);
  t.integer("max_iter", "", "least-squares iterations", FIELD(engine.spp.max_iterations), 1, 100);
  t.real("conv_tol_m", "m", "least-squares convergence", FIELD(engine.spp.convergence_m), 0.0);
  t.boolean("spp_validate", "chi-square and GDOP test of each fix", FIELD(engine.spp.validate));
  t.real("chi2_alpha", "", "false-alarm probability of the chi-square test",
         FIELD(engine.spp.chi2_alpha), 0.0, 1.0);
  t.real("max_gdop", "", "GDOP limit of the validation", FIELD(engine.spp.max_gdop), 0.0);
  t.boolean("raim_fde", "single-satellite fault exclusion", FIELD(engine.spp.raim_fde));
}

// Issue 15: the Doppler velocity of each SPP epoch (gnss/spp_velocity.hpp).
void addSppDoppler(TableBuilder& t) {
  t.group("spp");
  t.boolean("doppler_velocity", "velocity and clock drift from the Doppler of each fix",
            FIELD(engine.spp.doppler_velocity));
  t.real("doppler_max_residual_mps", "m/s", "a larger range-rate residual is excluded",
         FIELD(engine.spp.doppler_max_residual_mps), 0.0);
}

// Issue 15: the weights and per-system corrections of the single point positioning.
void addSppWeights(TableBuilder& t) {
  t.group("spp");
  t.real("broadcast_variance_factor", "",
         "the broadcast URA/SISA variance enters the weight times this",
         FIELD(engine.spp.broadcast_variance_factor), 0.0);
  t.real("spp_cn0_ref_dbhz", "dB-Hz",
         "below this C/N0 the code variance grows by 10^(dC/N0/10) (0: off)",
         FIELD(engine.spp.cn0_ref_dbhz), 0.0, 100.0);
  t.real("glonass_code_factor", "", "GLONASS code sigma (a and elevation terms) times this",
         FIELD(engine.spp.glonass_code_factor), 0.0);
  t.boolean("precision_code_first",
            "GPS C1W and GLONASS C1P before C/A where tracked (the broadcast clocks are P's)",
            FIELD(engine.spp.precision_code_first));
  t.real("iono_sigma_factor", "", "broadcast ionosphere sigma as a fraction of its delay on GPS L1",
         FIELD(engine.spp.iono_sigma_factor), 0.0);
}

// Issue 15: inputs that do not fit together.
void addInputFit(TableBuilder& t) {
  t.group("route");
  t.real("first_fix_max_route_distance_m", "m", "a route farther from the first fix is a warning",
         FIELD(first_fix_max_route_distance_m), 0.0);
}

void addHeight(TableBuilder& t) {
  t.group("height");
  t.boolean("height_aiding", "DTM height as an extra least-squares equation",
            FIELD(engine.height.enable));
  t.choice<engine::HeightAidPoint>("height_aid_point", "where the aiding height is taken",
                                   {{"prev_ref", engine::HeightAidPoint::prev_ref},
                                    {"predicted", engine::HeightAidPoint::predicted}},
                                   FIELD(engine.height.aid_point));
  t.real("sigma_h_m", "m", "sigma of the height equation", FIELD(engine.height.sigma_h_m), 1e-3);
  t.real("antenna_height_m", "m", "antenna height above the road",
         FIELD(engine.height.antenna_height_m), -10.0, 20.0);
}

void addRoute(TableBuilder& t) {
  t.group("route");
  t.real("offset_m", "m", "route line to the left of the centre-line (negative: right)",
         FIELD(engine.route.offset_m), -50.0, 50.0);
  t.real("chainage_window_back_m", "m", "snap window behind the predicted chainage",
         FIELD(engine.route.chainage_window_back_m), 0.0);
  t.real("chainage_window_ahead_m", "m", "snap window ahead of the predicted chainage",
         FIELD(engine.route.chainage_window_ahead_m), 0.0);
  t.real("miter_limit", "", "offset-line mitre joins longer than this x offset are bevelled",
         FIELD(engine.route.offset.miter_limit), 1.0);
  t.real("beacon_max_offset_m", "m", "a beacon farther from the route line is an input error",
         FIELD(engine.route.beacon_max_offset_m), 0.0);
  t.real("init_chainage_m", "m", "3D chainage of the start when known (negative: unknown)",
         FIELD(engine.init_chainage_m));
  t.integer("reacquire_after_epochs", "epochs", "drop the snap window after this many far Raws",
            FIELD(engine.reacquire_after_epochs), 1, 1e6);
}

void addMatching(TableBuilder& t) {
  using namespace matching;
  t.group("matching");
  t.real("gate_dist_m", "m", "Raw farther from the centre-line is not used",
         FIELD(engine.criteria.gate_dist_m), 0.0);
  t.real("max_dist_centreline_m", "m", "criterion 4: Raw to the centre-line",
         FIELD(engine.criteria.max_dist_centreline_m), 0.0);
  t.real("max_distance_error_m", "m", "criterion 1: |Raw step - Ref step|",
         FIELD(engine.criteria.max_distance_error_m), 0.0);
  t.real("max_bearing_error_deg", "deg", "criterion 2: Raw bearing - Ref bearing",
         FIELD(engine.criteria.max_bearing_error_deg), 0.0, 180.0);
  t.real("min_disp_for_bearing_m", "m", "shorter steps have no bearing",
         FIELD(engine.criteria.min_disp_for_bearing_m), 0.0);
  t.choice<UndefinedBearingPolicy>(
      "bearing_undefined_policy", "criterion 2 on short steps",
      {{"skip", UndefinedBearingPolicy::skip}, {"fail", UndefinedBearingPolicy::fail}},
      FIELD(engine.criteria.bearing_undefined_policy));
  t.real("cdop_resid_max_m", "m", "criterion 3: CDOP fit residual",
         FIELD(engine.criteria.cdop_resid_max_m), 0.0);
  t.choice<CdopResidualStat>(
      "cdop_resid_stat", "criterion 3 statistic",
      {{"window_rms", CdopResidualStat::window_rms}, {"current", CdopResidualStat::current}},
      FIELD(engine.criteria.cdop_resid_stat));
  t.choice<InsufficientPolicy>(
      "cdop_insufficient_policy", "criterion 3 without redundancy",
      {{"reject", InsufficientPolicy::reject}, {"pass", InsufficientPolicy::pass}},
      FIELD(engine.criteria.cdop_insufficient_policy));
  t.boolean("require_same_nsat", "criterion 5: same satellite count as the previous epoch",
            FIELD(engine.criteria.require_same_nsat));
  t.boolean("require_same_satset", "criterion 5 option: identical satellites",
            FIELD(engine.criteria.require_same_satset));
  t.real("max_odometer_step_error_m", "m",
         "criterion 6 (beyond the paper): |Ref step - C dd|; inf: off",
         FIELD(engine.criteria.max_odometer_step_error_m), 0.0);
  t.real("odometer_step_memory_m", "m",
         "criterion 6 measures from the odometer position this far after an acceptance",
         FIELD(engine.odometer_step_memory_m), 0.0);
  t.group("cdop");
  t.real("history_s", "s", "CDOP window: epochs of the last N seconds (the paper's 10)",
         FIELD(engine.cdop.window_s), 1.0);
  t.choice<CdopWeights>("cdop_weights", "CDOP sample weights",
                        {{"uniform", CdopWeights::uniform}, {"recency", CdopWeights::recency}},
                        FIELD(engine.cdop.weights));
  t.real("cdop_recency_gamma", "", "decay per second of recency weights",
         FIELD(engine.cdop.recency_gamma), 1e-6, 1.0);
  t.boolean("cdop_robust", "drop CDOP window outliers", FIELD(engine.cdop.robust));
  t.boolean("longtrack_enable", "long-track correction from the CDOP error vector",
            FIELD(engine.longtrack.enable));
  t.real("longtrack_cdop_max", "", "long-track correction only when CDOP is at most this",
         FIELD(engine.longtrack.cdop_max), 0.0);
  t.real("longtrack_max_jump_m", "m", "larger long-track corrections are refused",
         FIELD(engine.longtrack.max_jump_m), 0.0);
  t.group("vdgps");
  t.boolean("vdgps_enable", "virtual DGPS corrections from the previous Ref'",
            FIELD(engine.vdgps.enable));
  t.choice<VdgpsUpdatePolicy>(
      "vdgps_update_policy", "epochs that update the corrections",
      {{"accepted_only", VdgpsUpdatePolicy::accepted_only}, {"always", VdgpsUpdatePolicy::always}},
      FIELD(engine.vdgps.policy));
  t.real("vdgps_max_age_s", "s", "older corrections are discarded", FIELD(engine.vdgps.max_age_s),
         0.0);
  t.integer("vdgps_min_satellites", "", "fewer corrected satellites: Cor = Raw",
            FIELD(engine.vdgps.min_satellites), 1, 100);
}

void addOdometer(TableBuilder& t) {
  using namespace odometer;
  t.group("odometer");
  t.choice<CalibrationAlgorithm>(
      "algorithm", "overview of events (paper Appendix A/B)",
      {{"6m", CalibrationAlgorithm::alg6m}, {"6", CalibrationAlgorithm::alg6}},
      FIELD(engine.calibration.algorithm));
  t.integer("k", "samples", "calibration window lags 0..k", FIELD(engine.calibration.k), 0, 1000);
  t.integer("l", "samples", "run-in length", FIELD(engine.calibration.l), 0, 100000);
  t.real("gamma", "", "weight decay c of the window", FIELD(engine.calibration.gamma), 0.0, 1.0);
  t.real("rho", "", "run-in blend rate", FIELD(engine.calibration.rho), 0.0, 1.0);
  t.real("C_init", "", "correction factor before any calibration", FIELD(engine.calibration.c_init),
         0.1, 10.0);
  t.choice<FifoMode>(
      "fifo_mode", "window recursion",
      {{"consistent", FifoMode::consistent}, {"paper_literal", FifoMode::paper_literal}},
      FIELD(engine.calibration.fifo_mode));
  t.choice<SumEval>("sum_eval", "window sums",
                    {{"direct", SumEval::direct}, {"recursive", SumEval::recursive}},
                    FIELD(engine.calibration.sum_eval));
  t.boolean("global_update_in_early_runin", "update the global C in the first k run-in samples",
            FIELD(engine.calibration.global_update_in_early_runin));
  t.choice<BlendOrigin>(
      "blend_j_origin", "what j counts from in the run-in blend",
      {{"runin_start", BlendOrigin::runin_start}, {"after_k", BlendOrigin::after_k}},
      FIELD(engine.calibration.blend_j_origin));
  t.integer("reset_after_outage_epochs", "epochs", "restart the run-in after this outage",
            FIELD(engine.calibration.reset_after_outage_epochs), 1,
            static_cast<double>(std::numeric_limits<long>::max()));
  t.boolean("clamp_factor", "clamp the factor into [C_min, C_max]",
            FIELD(engine.calibration.clamp_factor));
  t.real("C_min", "", "lower clamp of the factor", FIELD(engine.calibration.c_min), 0.0);
  t.real("C_max", "", "upper clamp of the factor", FIELD(engine.calibration.c_max), 0.0);
  t.boolean("calib_outlier_gate", "drop calibration samples far from the held factor",
            FIELD(engine.calibration.outlier_gate));
  t.real("min_sample_dd_m", "m", "drop calibration samples with a shorter odometer step",
         FIELD(engine.calibration.min_sample_dd_m), 0.0);
  t.choice<engine::CalibDistanceSource>(
      "calib_distance_source", "GPS distance of a calibration sample",
      {{"ref_chainage_3d", engine::CalibDistanceSource::ref_chainage_3d},
       {"ref_chainage_2d", engine::CalibDistanceSource::ref_chainage_2d},
       {"raw_3d", engine::CalibDistanceSource::raw_3d}},
      FIELD(engine.calib_distance));
  t.real("calib_allow_gap_s", "s",
         "a calibration sample may start this long before the last epoch (0: consecutive)",
         FIELD(engine.calib_allow_gap_s), 0.0);
  t.choice<engine::OdoAnchor>("odo_anchor", "where the odometer walk starts",
                              {{"prev_ref_if_accepted", engine::OdoAnchor::prev_ref_if_accepted},
                               {"prev_output", engine::OdoAnchor::prev_output}},
                              FIELD(engine.odo_anchor));
  t.choice<engine::OutputPolicy>(
      "output_policy", "position returned on accepted epochs",
      {{"odometer_always", engine::OutputPolicy::odometer_always},
       {"gps_ref_when_accepted", engine::OutputPolicy::gps_ref_when_accepted}},
      FIELD(engine.output));
  t.real("odo_m_per_count", "m", "metres per odometer count (1/pulses per metre)",
         FIELD(odometer.metres_per_count), 1e-9);
  t.real("odo_modulus_counts", "counts", "counter modulus (0: never wraps)",
         FIELD(odometer.modulus_counts), 0.0);
  t.boolean("odo_allow_reverse", "keep backward odometer steps", FIELD(odometer.allow_reverse));
  t.real("odo_max_interp_gap_s", "s", "odometer readings farther apart are a gap",
         FIELD(odometer.max_interp_gap_s), 0.0);
  t.real("odo_time_offset_s", "s", "added to odometer times", FIELD(odo_time_offset_s));
  t.real("odo_merge_s", "s", "odometer readings this close to a GNSS epoch only give it a distance",
         FIELD(odo_merge_s), 0.0);
}

void addEvaluation(TableBuilder& t) {
  using namespace evaluation;
  t.group("eval");
  t.choice<CutoffKind>("cutoff_rule", "the 95 % cut-off rule",
                       {{"percentile", CutoffKind::percentile},
                        {"absolute", CutoffKind::absolute},
                        {"sigma", CutoffKind::sigma}},
                       FIELD(evaluation.cutoff.kind));
  t.real("cutoff_p", "", "quantile of the percentile rule", FIELD(evaluation.cutoff.p), 0.0, 1.0);
  t.real("cutoff_m", "m", "threshold of the absolute rule", FIELD(evaluation.cutoff.cutoff_m), 0.0);
  t.real("cutoff_z", "", "z of the sigma rule", FIELD(evaluation.cutoff.z), 0.0);
  t.choice<SdMode>("sd_mode", "standard deviation divisor",
                   {{"sample", SdMode::sample}, {"population", SdMode::population}},
                   FIELD(evaluation.sd_mode));
  t.real("gps_only_max_gap_s", "s", "GPS-only baseline: nearest Raw within this",
         FIELD(evaluation.gps_only_max_gap_s), 0.0);
  t.real("beacon_time_offset_s", "s", "added to beacon detection times",
         FIELD(evaluation.beacon_time_offset_s));
}

// The estimator choice and the tight estimator's own numbers (engine/tight/tight_parameters.hpp).
void addEstimator(TableBuilder& t) {
  using engine::EstimatorKind;
  using engine::RobustLoss;
  t.group("estimator");
  t.choice<EstimatorKind>("estimator", "which estimator positions the trip",
                          {{"paper", EstimatorKind::paper}, {"tight", EstimatorKind::tight}},
                          FIELD(engine.estimator));
  t.group("tight");
  t.real("pr_sigma_m", "m", "pseudorange sigma, elevation-independent part",
         FIELD(engine.tight.pr_sigma_m), 1e-3);
  t.real("pr_sigma_el_m", "m", "pseudorange sigma divided by sin(elevation)",
         FIELD(engine.tight.pr_sigma_el_m), 0.0);
  t.real("cn0_ref_dbhz", "dB-Hz", "below this C/N0 the variance grows by 10^(dCN0/10); 0: off",
         FIELD(engine.tight.cn0_ref_dbhz), 0.0, 60.0);
  t.real("pr_correlation_s", "s", "error correlation time: variance x this/dt at shorter dt",
         FIELD(engine.tight.pr_correlation_s), 0.0);
  t.real("doppler_sigma_mps", "m/s", "range-rate sigma from Doppler",
         FIELD(engine.tight.doppler_sigma_mps), 1e-4);
  t.boolean("tdcp", "time-differenced carrier phase over continuous arcs",
            FIELD(engine.tight.tdcp));
  t.real("tdcp_sigma_m", "m", "sigma of one carrier phase difference, before C/N0 weighting",
         FIELD(engine.tight.tdcp_sigma_m), 1e-4);
  t.real("tdcp_path_sigma_mps", "m/s", "motion off the route line, against the carrier steps",
         FIELD(engine.tight.tdcp_path_sigma_mps), 0.0);
  t.real("tdcp_max_gap_s", "s", "longest epoch spacing a carrier arc is taken to span",
         FIELD(engine.tight.tdcp_max_gap_s), 0.0);
  t.real("tdcp_doppler_gate_m", "m", "a carrier step this far from the Doppler's is not used",
         FIELD(engine.tight.tdcp_doppler_gate_m), 0.0);
  t.real("orbit_node_spacing_s", "s",
         "broadcast orbits exact at nodes this far apart, interpolated between (0: every epoch)",
         FIELD(engine.tight.orbit_node_spacing_s), 0.0);
  t.real("raw_fix_model_radius_m", "m",
         "the raw fix keeps the satellites' models of the prediction within this distance of it",
         FIELD(engine.tight.raw_fix_model_radius_m), 0.0);
  t.real("fix_sigma_m", "m", "along-route sigma of a GPS-derived fix",
         FIELD(engine.tight.fix_sigma_m), 1e-3);
  t.real("fix_correlation_s", "s", "how long a GPS-derived fix's error stays",
         FIELD(engine.tight.fix_correlation_s), 0.0);
  t.choice<RobustLoss>("robust_loss", "per-satellite robust weighting",
                       {{"cauchy", RobustLoss::cauchy}, {"huber", RobustLoss::huber}},
                       FIELD(engine.tight.robust_loss));
  t.real("robust_c", "", "scale of the robust loss, in sigmas", FIELD(engine.tight.robust_c), 0.1,
         100.0);
  t.integer("irls_iterations", "", "reweighted Gauss-Newton steps per epoch",
            FIELD(engine.tight.irls_iterations), 1, 50);
  t.real("gate_sigmas", "", "measurements beyond this many sigmas are dropped for the epoch",
         FIELD(engine.tight.gate_sigmas), 0.5);
  t.real("odo_sigma_m", "m", "odometer step sigma, constant part", FIELD(engine.tight.odo_sigma_m),
         1e-4);
  t.real("odo_sigma_frac", "", "odometer step sigma per metre of step",
         FIELD(engine.tight.odo_sigma_frac), 0.0, 1.0);
  t.real("scale_init_sigma", "", "first sigma of the odometer scale factor",
         FIELD(engine.tight.scale_init_sigma), 1e-6, 1.0);
  t.real("scale_rw", "1/sqrt(s)", "random walk of the odometer scale factor",
         FIELD(engine.tight.scale_rw), 0.0);
  t.real("speed_rw_mps", "m/s/sqrt(s)", "speed random walk beyond the odometer step",
         FIELD(engine.tight.speed_rw_mps), 1e-4);
  t.real("accel_sigma_mps2", "m/s^2", "acceleration noise without an odometer",
         FIELD(engine.tight.accel_sigma_mps2), 1e-4);
  t.real("clock_rw_m", "m/sqrt(s)", "receiver clock bias random walk",
         FIELD(engine.tight.clock_rw_m), 1e-3);
  t.real("clock_drift_rw_mps", "m/s/sqrt(s)", "receiver clock drift random walk",
         FIELD(engine.tight.clock_drift_rw_mps), 1e-4);
  t.real("clock_jump_m", "m", "a clock this far from its prediction has jumped: restart it",
         FIELD(engine.tight.clock_jump_m), 1.0);
  t.real("route_sigma_m", "m", "error of the route line itself (cross-track and along)",
         FIELD(engine.tight.route_sigma_m), 0.0);
  t.boolean("route_sigma_from_route",
            "a route layer's own accuracy_m field, where it has one, stands for route_sigma_m",
            FIELD(route_sigma_from_route));
  t.real("route_error_length_m", "m",
         "distance over which the route line's error (across, along) stays",
         FIELD(engine.tight.route_error_length_m), 1.0);
  t.real("bend_slip_share", "", "share of route_sigma_m x turn the chainage may slip at a bend",
         FIELD(engine.tight.bend_slip_share), 0.0);
  t.real("bound_level_scale", "",
         "the bound takes the code's measured long-run error level times this",
         FIELD(engine.tight.bound_level_scale), 0.0);
  t.real("bound_level_lag_s", "s",
         "how far back a satellite's residuals count in the code's long-run error level",
         FIELD(engine.tight.bound_level_lag_s), 1e-3);
  t.real("bound_level_window_s", "s", "the memory of the code's measured error level",
         FIELD(engine.tight.bound_level_window_s), 0.0);
  t.real("bound_correlation_s", "s",
         "at least this long the bound takes GNSS errors to stay (bound and sigma_along)",
         FIELD(engine.tight.bound_correlation_s), 0.0);
  t.real("init_grid_m", "m", "cell of the chainage search", FIELD(engine.tight.init_grid_m), 0.05,
         100.0);
  t.real("init_peak_window_m", "m", "half-width of the search mode's mass",
         FIELD(engine.tight.init_peak_window_m), 0.1);
  t.real("init_peak_mass", "", "the mode's share of the posterior that starts the filter",
         FIELD(engine.tight.init_peak_mass), 0.0, 1.0);
  t.integer("init_max_epochs", "", "GNSS epochs after which the search's mode is taken",
            FIELD(engine.tight.init_max_epochs), 1, 100000);
  t.real("init_speed_max_mps", "m/s", "search without an odometer: speed limit",
         FIELD(engine.tight.init_speed_max_mps), 0.0);
  t.integer("reacquire_epochs", "", "inconsistent GNSS epochs in a row before a new search",
            FIELD(engine.tight.reacquire_after_epochs), 1, 100000);
  t.real("reacquire_window_m", "m",
         "half-width of the reacquisition search; without an odometer, the sigma_along_m "
         "past which the position is lost",
         FIELD(engine.tight.reacquire_window_m), 1.0);
  t.real("smoother_lag_s", "s", "each smoothed epoch sees at least this much later data",
         FIELD(engine.tight.smoother_lag_s), 0.0);
}

#undef FIELD

}  // namespace

ParameterRegistry::ParameterRegistry() {
  TableBuilder t(infos_, bindings_);
  addSpp(t);
  addSppDoppler(t);
  addSppWeights(t);
  addInputFit(t);
  addHeight(t);
  addRoute(t);
  addMatching(t);
  addOdometer(t);
  addEvaluation(t);
  addEstimator(t);
}

const ParameterRegistry::Binding& ParameterRegistry::find(const std::string& name) const {
  for (size_t i = 0; i < infos_.size(); ++i) {
    if (infos_[i].name == name) return bindings_[i];
  }
  throw InputError("parameter '" + name + "'", "unknown parameter (see 'ommgps params')");
}

void ParameterRegistry::set(RunParameters& p, const std::string& name,
                            const std::string& value) const {
  find(name).set(p, value);
}

void ParameterRegistry::assign(RunParameters& p, const std::string& text) const {
  const auto eq = text.find('=');
  if (eq == std::string::npos || eq == 0) {
    throw InputError("--param " + text, "expected name=value, e.g. max_distance_error_m=8");
  }
  set(p, text.substr(0, eq), text.substr(eq + 1));
}

void ParameterRegistry::applyConfig(RunParameters& p, const std::string& path) const {
  std::ifstream in(path);
  if (!in) throw InputError(path, "cannot open the configuration file");
  nlohmann::json j;
  try {
    in >> j;
  } catch (const nlohmann::json::parse_error& e) {
    throw InputError(path, "not valid JSON (" + std::string(e.what()) + ")");
  }
  if (!j.is_object()) throw InputError(path, "expected a JSON object of parameter: value pairs");
  for (const auto& [name, v] : j.items()) {
    try {
      set(p, name, v.is_string() ? v.get<std::string>() : v.dump());
    } catch (const InputError& e) {
      throw InputError(path, "parameter '" + name + "': " + e.problem());
    }
  }
}

std::string ParameterRegistry::value(const RunParameters& p, const std::string& name) const {
  return find(name).get(p);
}

}  // namespace ommgps::io
