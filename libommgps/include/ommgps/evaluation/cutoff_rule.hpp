#pragma once
// The "95 % cut-off" statistics of the paper's Tables 2 and 3. What the paper removed is not
// recoverable (ALGORITHMS.md 6 item 6: a top-5 % trim of 13 beacons drops one, Table 2 needs
// at least four dropped), so the rule is a parameter and every result says which rule made it.

#include <string>
#include <vector>

#include "ommgps/evaluation/error_statistics.hpp"

namespace ommgps::evaluation {

enum class CutoffKind {
  percentile,  // keep e <= Q_p (type 7); the literal reading
  absolute,    // keep e <= cutoff_m
  sigma,       // keep e <= mean + z sd
};

struct CutoffRule {
  CutoffKind kind = CutoffKind::percentile;  // cutoff_rule [R] (the paper's rule is unknown)
  double p = 0.95;         // cutoff_p, quantile level for percentile, in [0, 1] [R]
  double cutoff_m = 10.0;  // cutoff_m, threshold for absolute, m [R] (no source value)
  double z = 1.645;        // cutoff_z for sigma: the one-sided normal 95 % point [R]
};

// "percentile p=0.95 (type 7)", "absolute 10 m", "sigma mean + 1.645 sd"
std::string describe(const CutoffRule& rule);

struct CutoffResult {
  CutoffRule rule;
  std::string rule_text;                       // describe(rule)
  double threshold_m = ErrorStatistics::kNaN;  // errors at or below it are kept
  std::size_t dropped = 0;
  ErrorStatistics kept;  // statistics of the kept errors
};

CutoffResult applyCutoff(const std::vector<double>& errors, const CutoffRule& rule, SdMode sd_mode);

}  // namespace ommgps::evaluation
