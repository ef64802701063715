#pragma once
// The parts of ommgps._native, each in its own file.

#include <pybind11/pybind11.h>

namespace ommgps::python {

void bindTrips(pybind11::module_& m);  // RouteRequest, match, Engine, epochs (trip.cpp)
void bindBatch(pybind11::module_& m);  // the trip list and batch for the fleet (batch.cpp)

}  // namespace ommgps::python
