#pragma once
// The raw fixes of a trip, held until the smoothed position at their time is known: their
// estimated error (estimated_error_m) is their horizontal distance from it, the paper's
// accuracy of each fix. They are held only while the smoother holds those epochs; without
// a smoother each is delivered at once, without an estimated error.

#include <deque>
#include <functional>
#include <optional>

#include "ommgps/engine/epoch_solution.hpp"

namespace ommgps::pipeline {

class RawFixQueue {
 public:
  using Sink = std::function<void(engine::EpochSolution&)>;
  RawFixQueue(bool smoothed, Sink sink) : smoothed_(smoothed), sink_(std::move(sink)) {}

  // An epoch with a raw fix: its fix (without the satellites) and acceptance are held.
  void add(const engine::EpochSolution& e);
  // A smoothed position: the fixes up to its time are delivered, a fix at its time with its
  // distance from it.
  void smoothed(const GpsTime& t, const Vec2& en) { flush(t, en); }
  // The trip is over: the fixes still held are delivered, without an estimated error.
  void finish();

 private:
  void flush(const GpsTime& t, const std::optional<Vec2>& en);
  void deliver(const std::optional<Vec2>& smoothed_en);

  bool smoothed_;
  Sink sink_;
  std::deque<engine::EpochSolution> held_;
};

}  // namespace ommgps::pipeline
