#include "ommgps/pipeline/raw_fix_queue.hpp"

namespace ommgps::pipeline {

void RawFixQueue::add(const engine::EpochSolution& e) {
  engine::EpochSolution raw;  // what the raw_fixes table reads, without the rest
  raw.time = e.time;
  raw.estimator = e.estimator;
  raw.accepted = e.accepted;
  raw.reject = e.reject;
  engine::RawFix fix = *e.raw;
  fix.satellites = {};
  raw.raw = std::move(fix);
  held_.push_back(std::move(raw));
  if (!smoothed_) flush(e.time, std::nullopt);
}

void RawFixQueue::finish() {
  while (!held_.empty()) deliver(std::nullopt);
}

void RawFixQueue::flush(const GpsTime& t, const std::optional<Vec2>& en) {
  while (!held_.empty() && held_.front().time <= t) {
    deliver(held_.front().time == t ? en : std::nullopt);
  }
}

void RawFixQueue::deliver(const std::optional<Vec2>& smoothed_en) {
  engine::EpochSolution& e = held_.front();
  if (smoothed_en) e.raw->estimated_error_m = (e.raw->en - *smoothed_en).norm();
  sink_(e);
  held_.pop_front();
}

}  // namespace ommgps::pipeline
