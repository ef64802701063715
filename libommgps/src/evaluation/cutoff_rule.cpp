#include "ommgps/evaluation/cutoff_rule.hpp"

#include <cmath>
#include <limits>
#include <sstream>

namespace ommgps::evaluation {

std::string describe(const CutoffRule& rule) {
  std::ostringstream out;
  switch (rule.kind) {
    case CutoffKind::percentile:
      out << "percentile p=" << rule.p << " (type 7)";
      break;
    case CutoffKind::absolute:
      out << "absolute " << rule.cutoff_m << " m";
      break;
    case CutoffKind::sigma:
      out << "sigma mean + " << rule.z << " sd";
      break;
  }
  return out.str();
}

namespace {

double thresholdOf(const std::vector<double>& errors, const CutoffRule& rule, SdMode sd_mode) {
  switch (rule.kind) {
    case CutoffKind::percentile:
      return quantileType7(errors, rule.p);
    case CutoffKind::absolute:
      return rule.cutoff_m;
    case CutoffKind::sigma: {
      const ErrorStatistics all = errorStatistics(errors, sd_mode);
      if (std::isnan(all.sd)) return std::numeric_limits<double>::infinity();  // n < 2: keep
      return all.mean + rule.z * all.sd;
    }
  }
  return ErrorStatistics::kNaN;
}

}  // namespace

CutoffResult applyCutoff(const std::vector<double>& errors, const CutoffRule& rule,
                         SdMode sd_mode) {
  CutoffResult r;
  r.rule = rule;
  r.rule_text = describe(rule);
  r.threshold_m = thresholdOf(errors, rule, sd_mode);
  std::vector<double> kept;
  for (double e : errors) {
    if (e <= r.threshold_m) kept.push_back(e);
  }
  r.dropped = errors.size() - kept.size();
  r.kept = errorStatistics(kept, sd_mode);
  return r;
}

}  // namespace ommgps::evaluation
