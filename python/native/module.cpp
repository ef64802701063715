// ommgps._native: the compiled half of the Python package `ommgps` (python/ommgps/). A thin
// adapter from Python values to libommgps's pipeline and back: no algorithm lives here, and
// each front-end translation it needs (route and parameter options, the batch, the scenario)
// is the one libommgps gives the command line too. The documented API is python/ommgps/.
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include "bindings.hpp"
#include "ommgps/core/input_error.hpp"
#include "ommgps/io/route_source.hpp"
#include "ommgps/io/run_parameters.hpp"
#include "ommgps/simulation/trip_simulator.hpp"

namespace py = pybind11;

namespace ommgps::python {
namespace {

py::list parameterList() {
  py::list out;
  const io::ParameterRegistry registry;
  for (const auto& p : registry.parameters()) {
    py::dict d;
    d["name"] = p.name;
    d["group"] = p.group;
    d["default"] = p.default_value;
    d["unit"] = p.unit;
    d["meaning"] = p.meaning;
    out.append(d);
  }
  return out;
}

py::dict simulate(const std::string& route, const std::string& out, const std::string& preset,
                  std::optional<uint64_t> seed, std::optional<std::string> start,
                  std::optional<std::string> dtm, const std::vector<std::string>& params) {
  std::optional<GpsTime> t0;
  if (start) {
    t0 = GpsTime::parseIso(*start);
    if (!t0)
      throw py::value_error("start expects ISO 8601 (YYYY-MM-DDThh:mm:ss), got '" + *start + "'");
  }
  const auto scenario = sim::scenarioParameters(preset, seed, t0, params);
  sim::TripSummary s;
  {
    py::gil_scoped_release release;
    s = sim::simulateTrip(scenario, io::readRouteLine(route, {}), dtm, out);
  }
  py::dict d;
  d["epochs"] = s.epochs;
  d["route_length_m"] = s.route_length_m;
  d["duration_s"] = s.duration_s;
  d["bus_stops"] = s.bus_stops;
  d["red_lights"] = s.red_lights;
  d["share_epochs_4_above_15"] = s.share_epochs_4_above_15;
  d["mean_tracked_above_15"] = s.mean_tracked_above_15;
  d["share_nlos_above_15"] = s.share_nlos_above_15;
  d["odometer_scale_min"] = s.odometer_scale_min;
  d["odometer_scale_max"] = s.odometer_scale_max;
  return d;
}

}  // namespace
}  // namespace ommgps::python

PYBIND11_MODULE(_native, m) {
  using namespace ommgps::python;
  m.doc() = "The compiled part of the ommgps package; use the functions of ommgps itself.";
  py::register_exception<ommgps::InputError>(m, "InputError", PyExc_ValueError);
  m.def("parameters", &parameterList, "Every run parameter: name, group, default, unit, meaning.");
  m.def("simulate", &simulate, py::arg("route"), py::arg("out"), py::arg("preset"), py::arg("seed"),
        py::arg("start"), py::arg("dtm"), py::arg("params"),
        "A simulated trip written into the folder out; returns its summary.");
  bindTrips(m);
  bindBatch(m);
}
