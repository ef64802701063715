// The trip list and the batch of `ommgps batch`, for the Dask fleet (ommgps/fleet.py): each
// worker keeps a TripBatch, so that trips sharing a setup load it once per worker.
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <memory>

#include "bindings.hpp"
#include "ommgps/pipeline/trip_batch.hpp"
#include "ommgps/pipeline/trip_request.hpp"

namespace py = pybind11;

namespace ommgps::python {
namespace {

std::unique_ptr<pipeline::TripBatch> makeBatch(const pipeline::RouteRequest& defaults,
                                               double pulses_per_metre, bool postprocess,
                                               const std::vector<std::string>& params,
                                               const std::string& config) {
  pipeline::TripBatchOptions o;
  o.defaults = pipeline::setupOptions(defaults);
  o.pulses_per_metre = pulses_per_metre;
  o.postprocess = postprocess;
  return std::make_unique<pipeline::TripBatch>(o, pipeline::runParameters(config, params));
}

// (ok, error, summary row) of one trip; the GIL is released while it runs.
py::tuple runOne(pipeline::TripBatch& batch, const pipeline::TripListEntry& trip) {
  pipeline::TripOutcome outcome;
  {
    py::gil_scoped_release release;
    outcome = batch.run(trip);
  }
  return py::make_tuple(outcome.report.has_value(), outcome.error, pipeline::summaryRow(outcome));
}

}  // namespace

void bindBatch(py::module_& m) {
  py::class_<pipeline::TripListEntry>(m, "TripListEntry")
      .def_readonly("id", &pipeline::TripListEntry::id)
      .def_readonly("line", &pipeline::TripListEntry::line)
      .def_property_readonly("output",
                             [](const pipeline::TripListEntry& t) { return t.run.output; })
      .def(
          "setup_key",
          [](const pipeline::TripListEntry& t, const pipeline::RouteRequest& defaults) {
            return pipeline::setupKey(
                pipeline::setupOptionsOf(t, pipeline::setupOptions(defaults)));
          },
          py::arg("defaults"), "Trips with the same key share a route, DTM and navigation.")
      .def(
          "route",
          [](const pipeline::TripListEntry& t, const pipeline::RouteRequest& defaults) {
            return pipeline::setupOptionsOf(t, pipeline::setupOptions(defaults)).route;
          },
          py::arg("defaults"));
  m.def("read_trip_list", &pipeline::readTripList, py::arg("path"));
  py::class_<pipeline::TripBatch>(m, "TripBatch")
      .def(py::init(&makeBatch), py::arg("defaults"), py::arg("pulses_per_metre"),
           py::arg("postprocess"), py::arg("params"), py::arg("config"))
      .def("run", &runOne, py::arg("trip"));
  m.def(
      "failed_summary_row",
      [](const pipeline::TripListEntry& t, const std::string& error) {
        return pipeline::summaryRow({t.id, t.line, std::nullopt, error, 0.0});
      },
      py::arg("trip"), py::arg("error"));
  m.def("remove_stray_outputs", &pipeline::removeStrayOutputs, py::arg("trip"));
  m.def("summary_header", &pipeline::summaryHeader);
  m.def("write_summary", &pipeline::writeSummary, py::arg("path"), py::arg("rows"));
}

}  // namespace ommgps::python
