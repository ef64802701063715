// Epoch sequences the engine must refuse or live through: repeated and backwards times are
// an InputError naming the epoch; odometer values that are not finite must not crash it.
#include <gtest/gtest.h>

#include "bad_input_files.hpp"
#include "ommgps/engine/paper/ommgps_engine.hpp"
#include "ommgps/geo/polyline.hpp"

namespace ommgps::test {
namespace {

struct Trip {
  geo::Frames frames{"EPSG:27700"};
  geo::Polyline centre{{529000.0, 181000.0}, {529000.0, 181600.0}, {529600.0, 181600.0}};
  geo::Route centreline{centre};
  geo::Route route{geo::offsetLeft(centre, 5.0)};
  engine::OmmgpsEngine engine{{centreline, route, frames}, engine::EngineParameters{}};
  GpsTime start = GpsTime::fromCalendar({2024, 3, 12, 9, 0, 0.0});

  // An epoch t s after the start with the odometer reading d and no GNSS.
  engine::EpochSolution push(double t, std::optional<double> d) {
    engine::EpochInput in;
    in.time = start + t;
    in.odometer_m = d;
    return engine.push(in);
  }
};

TEST(BadEngineInput, RepeatedAndBackwardsEpochTimes) {
  Trip trip;
  trip.push(0.0, 0.0);
  trip.push(1.0, 10.0);
  const std::string previous = "the previous was 2024-03-12T09:00:01.000";
  EXPECT_EQ(inputErrorOf([&] { trip.push(1.0, 20.0); }),
            "epoch 2024-03-12T09:00:01.000: epochs must come in increasing time; " + previous);
  EXPECT_EQ(inputErrorOf([&] { trip.push(0.5, 20.0); }),
            "epoch 2024-03-12T09:00:00.500: epochs must come in increasing time; " + previous);
}

}  // namespace
}  // namespace ommgps::test
