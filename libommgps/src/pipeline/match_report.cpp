#include "ommgps/pipeline/match_report.hpp"

#include <cmath>
#include <cstdio>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "ommgps/core/input_error.hpp"
#include "ommgps/io/atomic_output.hpp"

namespace ommgps::pipeline {
namespace {

using nlohmann::json;

json number(double v) {
  return std::isfinite(v) ? json(v) : json(nullptr);
}

json stats(const evaluation::ErrorStatistics& s) {
  return {{"n", s.n},
          {"mean", number(s.mean)},
          {"sd", number(s.sd)},
          {"range", number(s.range)},
          {"min", number(s.min)},
          {"max", number(s.max)}};
}

json beaconsJson(const evaluation::BeaconReport& b) {
  json list = json::array();
  for (const auto& e : b.beacons) {
    list.push_back({{"id", e.id},
                    {"time", e.t.iso()},
                    {"error_m", number(e.error_m)},
                    {"along_m", number(e.along_m)},
                    {"cross_m", e.cross_m ? number(*e.cross_m) : json(nullptr)},
                    {"gps_error_m", number(e.gps_error_m)}});
  }
  return list;
}

json truthJson(const evaluation::TrajectoryErrors& t) {
  return {{"n", t.matched},
          {"unmatched", t.unmatched},
          {"mean", number(t.total.mean)},
          {"p95", number(t.p95_total_m)},
          {"max", number(t.total.max)},
          {"along_mean", number(t.along.mean)},
          {"cross_mean", number(t.cross.mean)},
          {"p95_abs_along", number(t.p95_abs_along_m)},
          {"p95_abs_cross", number(t.p95_abs_cross_m)}};
}

// The keys of one evaluated track at the top level (causal) or under "postprocessed".
void addTrack(json& j, const TrackEvaluation& e) {
  if (e.beacons) {
    const auto& b = *e.beacons;
    j["ommgps"] = stats(b.ommgps);
    j["ommgps_95"] = stats(b.ommgps_cutoff.kept);
    j["ommgps_95"]["rule"] = b.ommgps_cutoff.rule_text;
    j["ommgps_95"]["threshold_m"] = number(b.ommgps_cutoff.threshold_m);
    j["ommgps_95"]["dropped"] = b.ommgps_cutoff.dropped;
    j["gps_only"] = stats(b.gps_only);
    j["beacons"] = {{"no_estimate", b.no_estimate}, {"no_gps", b.no_gps},
                    {"from_gps", b.from_gps},       {"from_odometer", b.from_odometer},
                    {"from_mixed", b.from_mixed},   {"list", beaconsJson(b)}};
  }
  if (e.truth) {
    j["truth"] = truthJson(*e.truth);
    if (e.truth->bounded) {
      j["uncertainty"] = {{"n", e.truth->bounded},
                          {"within_bound95", number(e.truth->within_bound95)}};
    }
  }
}

std::string fmt(double v, const char* f = "%.1f") {
  if (!std::isfinite(v)) return "-";
  char buf[32];
  std::snprintf(buf, sizeof buf, f, v);
  return buf;
}

}  // namespace

std::string reportJson(const TripRunReport& r, const io::RunParameters& params) {
  json j;
  j["estimator"] = std::string(engine::estimatorName(r.estimator));
  addTrack(j, r.ommgps);
  const auto& c = r.epochs;
  j["epochs"] = {{"total", c.total},
                 {"gps", c.gps},
                 {"odometer", c.odometer},
                 {"none", c.none},
                 {"raw", c.raw},
                 {"raw_in_gate", c.raw_in_gate},
                 {"spp_height_aided", c.spp_aided},
                 {"spp_unaided", c.spp_unaided},
                 {"vdgps_corrected", c.vdgps_corrected},
                 {"by_reason", r.reject_reasons}};
  if (r.postprocessed.beacons || r.postprocessed.truth) {
    json pp;
    addTrack(pp, r.postprocessed);
    j["postprocessed"] = pp;
  }
  if (r.raw_error_estimate) {
    j["raw_error_estimate"] = {
        {"n", r.raw_error_estimate->n},
        {"median_abs_diff_m", number(r.raw_error_estimate->median_abs_diff_m)}};
  }
  const auto& cal = r.final_calibration;
  j["calibration"] = {
      {"algorithm",
       params.engine.calibration.algorithm == odometer::CalibrationAlgorithm::alg6m ? "6m" : "6"},
      {"C", number(cal.c_global)},
      {"Ct", cal.ct ? number(*cal.ct) : json(nullptr)},
      {"factor", number(cal.factor)}};
  const auto& ev = r.odometer_events;
  j["odometer"] = {{"wraps", ev.wraps}, {"resets", ev.resets}, {"reversals", ev.reversals}};
  json defects = json::object();
  for (const auto& [kind, e] : r.defects.entries()) defects[kind] = e.count;
  j["defects"] = defects;
  j["notes"] = r.notes;
  j["seconds"] = r.seconds;
  return j.dump(2);
}

void writeReportJson(const std::string& path, const TripRunReport& r, const io::RunParameters& p) {
  io::AtomicOutput out(path);
  {
    std::ofstream f(out.tempPath());
    f << reportJson(r, p) << "\n";
    if (!f) throw InputError(path, "writing the report failed");
  }
  out.commit();
}

std::string paperTables(const TripRunReport& r) {
  std::ostringstream o;
  const auto& c = r.epochs;
  const double pct = c.total ? 100.0 / c.total : 0.0;
  o << "Epochs: " << c.total << " (GPS " << c.gps << " = " << fmt(c.gps * pct) << " %, odometer "
    << c.odometer << " = " << fmt(c.odometer * pct) << " %, none " << c.none << ")\n";
  if (c.spp_unaided) {
    o << "Table 1  GPS positions computed: GPS only " << c.spp_unaided << ", GPS + height aiding "
      << c.raw << " (" << c.spp_aided << " with the DTM height row)\n";
  }
  const auto table2 = [&](const char* title, const TrackEvaluation& e) {
    if (!e.beacons) return;
    const auto& b = *e.beacons;
    const auto& all = b.ommgps;
    const auto& cut = b.ommgps_cutoff.kept;
    o << title << " (" << all.n << " beacons; cut-off: " << b.ommgps_cutoff.rule_text << ", "
      << b.ommgps_cutoff.dropped << " dropped)\n"
      << "                      Error 100% (m)  Error cut-off (m)  GPS only (m)\n";
    const auto row = [&](const char* name, double a, double k, double g) {
      char line[128];
      std::snprintf(line, sizeof line, "  %-20s%14s %18s %13s\n", name, fmt(a).c_str(),
                    fmt(k).c_str(), fmt(g).c_str());
      o << line;
    };
    row("Mean", all.mean, cut.mean, b.gps_only.mean);
    row("Standard deviation", all.sd, cut.sd, b.gps_only.sd);
    row("Range", all.range, cut.range, b.gps_only.range);
    row("Minimum", all.min, cut.min, b.gps_only.min);
    row("Maximum", all.max, cut.max, b.gps_only.max);
    o << "  beacons from GPS " << b.from_gps << ", odometer " << b.from_odometer << ", mixed "
      << b.from_mixed << "; no estimate " << b.no_estimate << "; GPS only at " << b.gps_only.n
      << " of " << b.beacons.size() << "\n";
  };
  table2("Table 2  OMMGPS at the beacons", r.ommgps);
  table2(r.estimator == engine::EstimatorKind::tight ? "         post-processed (smoothed)"
                                                     : "         post-processed (forward-backward)",
         r.postprocessed);
  const auto truth = [&](const char* title, const TrackEvaluation& e) {
    if (!e.truth) return;
    o << title << ": mean " << fmt(e.truth->total.mean, "%.2f") << " m, 95th percentile "
      << fmt(e.truth->p95_total_m, "%.2f") << " m over " << e.truth->matched << " epochs";
    if (e.truth->bounded) {
      o << ", " << fmt(100.0 * e.truth->within_bound95) << " % within bound95_m";
    }
    o << "\n";
  };
  truth(r.estimator == engine::EstimatorKind::tight ? "Per-epoch error against the truth, tight"
                                                    : "Per-epoch error against the truth, OMMGPS",
        r.ommgps);
  truth("Per-epoch error against the truth, post-processed", r.postprocessed);
  if (r.raw_error_estimate && r.raw_error_estimate->n) {
    o << "Raw fixes' estimated error against their true error: median |difference| "
      << fmt(r.raw_error_estimate->median_abs_diff_m, "%.2f") << " m over "
      << r.raw_error_estimate->n << " fixes\n";
  }
  return o.str();
}

std::string estimatorComparison(
    const std::vector<std::pair<std::string, TripRunReport>>& named_reports) {
  std::ostringstream o;
  o << "Estimators side by side (m; beacons: Table 2's mean / sd / max; truth: every epoch)\n"
    << "  estimator  track           beacon mean     sd    max   truth mean    p95  within "
       "bound95\n";
  for (const auto& [name, r] : named_reports) {
    for (const auto& [track, e] :
         {std::pair{"causal", &r.ommgps}, {"post-processed", &r.postprocessed}}) {
      const auto* b = e->beacons ? &e->beacons->ommgps : nullptr;
      const auto* t = e->truth ? &*e->truth : nullptr;
      char line[200];
      std::snprintf(line, sizeof line, "  %-10s %-15s %11s %6s %6s %12s %6s %8s\n", name.c_str(),
                    track, fmt(b ? b->mean : NAN).c_str(), fmt(b ? b->sd : NAN).c_str(),
                    fmt(b ? b->max : NAN).c_str(), fmt(t ? t->total.mean : NAN, "%.2f").c_str(),
                    fmt(t ? t->p95_total_m : NAN, "%.2f").c_str(),
                    t && t->bounded ? (fmt(100.0 * t->within_bound95) + " %").c_str() : "-");
      o << line;
    }
  }
  return o.str();
}

}  // namespace ommgps::pipeline
