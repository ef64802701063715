// One trip from Python: match() over files, and the Engine fed epoch by epoch.
#include <Python.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <cmath>
#include <memory>

#include "bindings.hpp"
#include "ommgps/core/input_error.hpp"
#include "ommgps/engine/estimator.hpp"
#include "ommgps/io/match_output.hpp"
#include "ommgps/pipeline/match_report.hpp"
#include "ommgps/pipeline/raw_fix_queue.hpp"
#include "ommgps/pipeline/trip_request.hpp"
#include "ommgps/pipeline/trip_runner.hpp"
#include "tables.hpp"

namespace py = pybind11;

namespace ommgps::python {
namespace {

constexpr long kSignalCheckEpochs = 2000;  // epochs between two looks for Ctrl-C

pipeline::TripStreams streamsOf(const std::string& obs, const std::string& fixes,
                                const std::string& fix_time_field, const std::string& odometer,
                                double pulses_per_metre) {
  pipeline::TripStreams s;
  s.observations = obs;
  s.fixes = fixes;
  s.fix_time_field = fix_time_field;
  s.odometer = odometer;
  s.pulses_per_metre = pulses_per_metre;
  return s;
}

// Stops the run when Python has a signal pending (Ctrl-C in a notebook).
bool noSignalPending(long epoch) {
  if (epoch % kSignalCheckEpochs != 0) return true;
  py::gil_scoped_acquire gil;
  return PyErr_CheckSignals() == 0;
}

py::tuple match(const pipeline::RouteRequest& route, const std::string& obs,
                const std::string& fixes, const std::string& fix_time_field,
                const std::string& odometer, double pulses_per_metre, const std::string& beacons,
                const std::string& truth, const std::vector<std::string>& params,
                const std::string& config, bool postprocess) {
  const io::RunParameters p = pipeline::runParameters(config, params);
  ColumnSink sink;
  pipeline::TripRunOptions run;
  run.streams = streamsOf(obs, fixes, fix_time_field, odometer, pulses_per_metre);
  run.beacons = beacons;
  run.truth = truth;
  run.tables = &sink;
  run.postprocess = postprocess;
  std::optional<pipeline::TripRunReport> report;
  std::string crs;
  {
    py::gil_scoped_release release;
    const pipeline::TripSetup setup(pipeline::setupOptions(route), p.engine.route);
    crs = setup.routeLine().crs;
    report = pipeline::runTrip(
        setup, run, p, [](long n, const engine::EpochSolution&) { return noSignalPending(n); });
  }
  if (!report) throw py::error_already_set();
  return py::make_tuple(sink.release(), pipeline::reportJson(*report, p), crs);
}

// "G05" -> the satellite; ValueError otherwise.
gnss::SatId satId(const std::string& text) {
  if (text.size() < 2) throw py::value_error("satellite '" + text + "': expected e.g. G05");
  gnss::SatId id;
  id.system = static_cast<gnss::System>(text[0]);
  try {
    id.prn = std::stoi(text.substr(1));
  } catch (const std::exception&) {
    throw py::value_error("satellite '" + text + "': expected e.g. G05");
  }
  return id;
}

// {"G05": {"C1C": 21345678.9, ...}, ...} in the order given.
gnss::ObservationEpoch observationsOf(const GpsTime& t, const py::dict& sats) {
  gnss::ObservationEpoch epoch;
  epoch.time = t;
  for (const auto& [name, signals] : sats) {
    gnss::SatObservation sat{satId(py::cast<std::string>(name)), {}};
    for (const auto& [code, value] : py::cast<py::dict>(signals)) {
      const auto text = py::cast<std::string>(code);
      if (text.empty() || text.size() > 3) throw py::value_error("signal code '" + text + "'");
      gnss::Signal s;
      text.copy(s.code, 3);
      s.value = py::cast<double>(value);
      sat.signals.push_back(s);
    }
    epoch.sats.push_back(std::move(sat));
  }
  return epoch;
}

py::dict observationsDict(const gnss::ObservationEpoch& epoch) {
  py::dict sats;
  for (const auto& sat : epoch.sats) {
    py::dict signals;
    for (const auto& s : sat.signals) signals[py::str(std::string(s.code))] = s.value;
    sats[py::str(sat.sat.str())] = signals;
  }
  return sats;
}

constexpr double kDeg = 3.14159265358979323846 / 180.0;

// {"lat": deg, "lon": deg, "h": m, "nsat": n, "hdop": .., "pdop": ..}; only lat, lon needed.
gnss::PositionFix fixOf(const GpsTime& t, const py::dict& d) {
  gnss::PositionFix f;
  f.time = t;
  if (!d.contains("lat") || !d.contains("lon")) throw py::value_error("a fix needs lat and lon");
  f.lat = py::cast<double>(d["lat"]) * kDeg;
  f.lon = py::cast<double>(d["lon"]) * kDeg;
  if (d.contains("h") && !d["h"].is_none()) f.height = py::cast<double>(d["h"]);
  if (d.contains("nsat") && !d["nsat"].is_none()) f.nsat = py::cast<int>(d["nsat"]);
  if (d.contains("hdop") && !d["hdop"].is_none()) f.hdop = py::cast<double>(d["hdop"]);
  if (d.contains("pdop") && !d["pdop"].is_none()) f.pdop = py::cast<double>(d["pdop"]);
  return f;
}

py::dict fixDict(const gnss::PositionFix& f) {
  py::dict d;
  d["lat"] = f.lat / kDeg;
  d["lon"] = f.lon / kDeg;
  d["h"] = f.height ? py::cast(*f.height) : py::none();
  d["nsat"] = f.nsat >= 0 ? py::cast(f.nsat) : py::none();
  d["hdop"] = std::isnan(f.hdop) ? py::none() : py::cast(f.hdop);
  d["pdop"] = std::isnan(f.pdop) ? py::none() : py::cast(f.pdop);
  return d;
}

// ISO 8601 text (as in the input files), or (whole seconds, fraction) since the GPS epoch
// exactly, as TripEpochs gives it.
GpsTime timeOf(const py::object& time) {
  if (py::isinstance<py::tuple>(time)) {
    const auto t = py::cast<std::pair<std::int64_t, double>>(time);
    return GpsTime(t.first, t.second);
  }
  const auto iso = py::cast<std::string>(time);
  const auto t = GpsTime::parseIso(iso);
  if (!t) throw py::value_error("time '" + iso + "': expected ISO 8601 (2024-03-12T09:00:00.5)");
  return *t;
}

// The engine over a setup it owns, for a live feed. smooth: the smoother's epochs are kept
// for smoothed() and finish(), which hand them over as rows of the postprocessed table, and
// the raw fixes for raw_fixes() until the smoothed position at their time gives their
// estimated error.
class Engine {
 public:
  Engine(const pipeline::RouteRequest& route, const std::vector<std::string>& params,
         const std::string& config, bool smooth)
      : params_(pipeline::runParameters(config, params)),
        setup_(std::make_unique<pipeline::TripSetup>(pipeline::setupOptions(route),
                                                     params_.engine.route)),
        raws_(smooth, [this](engine::EpochSolution& e) { raw_fixes_.push_back(e); }),
        estimator_(engine::makeEstimator(
            setup_->context(), pipeline::withRouteAccuracy(params_, setup_->routeLine()).engine,
            smooth ? engine::SmoothedSink(keepSmoothed()) : engine::SmoothedSink())) {}
  // Its sinks point to it.
  Engine(const Engine&) = delete;
  Engine& operator=(const Engine&) = delete;

  py::dict push(const py::object& time, std::optional<py::dict> observations,
                std::optional<py::dict> fix, std::optional<double> odometer_m) {
    if (finished_) throw py::value_error("the trip is finished: push() after finish()");
    const GpsTime t = timeOf(time);
    engine::EpochInput in;
    in.time = t;
    in.odometer_m = odometer_m;
    gnss::ObservationEpoch obs;
    gnss::PositionFix f;
    if (observations && fix) throw py::value_error("give observations or a fix, not both");
    if (observations) {
      obs = observationsOf(t, *observations);
      in.observations = &obs;
    }
    if (fix) {
      f = fixOf(t, *fix);
      in.fix = &f;
    }
    const engine::EpochSolution e = estimator_->push(in);
    if (e.raw) raws_.add(e);
    io::fillRow(io::positionColumns(), e, row_);
    return rowDict(fields_, row_);
  }

  // The raw fixes delivered since the last call, oldest first: with smooth, each once the
  // smoothed position at its time gives its estimated error.
  py::list rawFixes() {
    py::list rows;
    for (const auto& e : raw_fixes_) {
      io::fillRow(io::rawFixColumns(), e, row_);
      rows.append(rowDict(raw_fields_, row_));
    }
    raw_fixes_.clear();
    return rows;
  }

  // The smoothed epochs delivered since the last call, oldest first.
  py::list smoothed() {
    py::list rows;
    for (const auto& s : smoothed_) {
      const auto z = setup_->groundHeight(s.position.point);
      rows.append(rowDict(io::postprocessedFields(), io::postprocessedRow(s, z)));
    }
    smoothed_.clear();
    return rows;
  }

  // The trip is over: the smoother's last epochs, with those not yet taken.
  py::list finish() {
    if (!finished_) {
      estimator_->finish();
      raws_.finish();
    }
    finished_ = true;
    return smoothed();
  }

  std::string crs() const { return setup_->routeLine().crs; }

 private:
  engine::SmoothedSink keepSmoothed() {
    return [this](const engine::SmoothedEpoch& s) {
      smoothed_.push_back(s);
      raws_.smoothed(s.time, s.position.point);
    };
  }

  io::RunParameters params_;
  std::unique_ptr<pipeline::TripSetup> setup_;  // the estimator keeps references into it
  // Before the estimator, which fills them.
  std::vector<engine::SmoothedEpoch> smoothed_;
  std::vector<engine::EpochSolution> raw_fixes_;
  pipeline::RawFixQueue raws_;
  std::unique_ptr<engine::Estimator> estimator_;  // causal: each epoch final when pushed
  std::vector<io::FieldDef> fields_ = io::fieldsOf(io::positionColumns());
  std::vector<io::FieldDef> raw_fields_ = io::fieldsOf(io::rawFixColumns());
  std::vector<io::FieldValue> row_;
  bool finished_ = false;
};

// A trip's epochs as the runner streams them from its files, as Engine.push() arguments.
class TripEpochs {
 public:
  TripEpochs(const pipeline::TripStreams& streams, const io::RunParameters& params)
      : source_(pipeline::withParameters(streams, params)) {}

  py::dict next() {
    engine::EpochInput in;
    if (!source_.next(in)) throw py::stop_iteration();
    py::dict d;
    d["time"] = py::make_tuple(in.time.wholeSeconds(), in.time.fraction());
    d["observations"] =
        in.observations ? py::object(observationsDict(*in.observations)) : py::none();
    d["fix"] = in.fix ? py::object(fixDict(*in.fix)) : py::none();
    d["odometer_m"] = in.odometer_m ? py::cast(*in.odometer_m) : py::none();
    return d;
  }

 private:
  pipeline::TripEpochSource source_;
};

}  // namespace

void bindTrips(py::module_& m) {
  py::class_<pipeline::RouteRequest>(m, "RouteRequest")
      .def(py::init<>())
      .def_readwrite("route", &pipeline::RouteRequest::route)
      .def_readwrite("layer", &pipeline::RouteRequest::layer)
      .def_readwrite("shape_id", &pipeline::RouteRequest::shape_id)
      .def_readwrite("reverse", &pipeline::RouteRequest::reverse)
      .def_readwrite("crs", &pipeline::RouteRequest::crs)
      .def_readwrite("dtm", &pipeline::RouteRequest::dtm)
      .def_readwrite("geoid", &pipeline::RouteRequest::geoid)
      .def_readwrite("proj_paths", &pipeline::RouteRequest::proj_paths)
      .def_readwrite("navigation", &pipeline::RouteRequest::navigation);
  m.def("match", &match, py::arg("route"), py::arg("obs"), py::arg("fixes"),
        py::arg("fix_time_field"), py::arg("odometer"), py::arg("pulses_per_metre"),
        py::arg("beacons"), py::arg("truth"), py::arg("params"), py::arg("config"),
        py::arg("postprocess"), "(tables, report JSON, route CRS WKT) of one trip.");
  py::class_<Engine>(m, "Engine")
      .def(py::init<const pipeline::RouteRequest&, const std::vector<std::string>&,
                    const std::string&, bool>(),
           py::arg("route"), py::arg("params"), py::arg("config"), py::arg("smooth"))
      .def("push", &Engine::push, py::arg("time"), py::arg("observations") = py::none(),
           py::arg("fix") = py::none(), py::arg("odometer_m") = py::none())
      .def("smoothed", &Engine::smoothed)
      .def("raw_fixes", &Engine::rawFixes)
      .def("finish", &Engine::finish)
      .def_property_readonly("crs", &Engine::crs)
      .def_property_readonly_static("columns", [](py::object) {
        std::vector<std::string> names;
        for (const auto& c : io::positionColumns()) names.emplace_back(c.name);
        return names;
      });
  py::class_<TripEpochs>(m, "TripEpochs")
      .def(py::init([](const std::string& obs, const std::string& fixes,
                       const std::string& fix_time_field, const std::string& odometer,
                       double pulses_per_metre, const std::vector<std::string>& params,
                       const std::string& config) {
             return std::make_unique<TripEpochs>(
                 streamsOf(obs, fixes, fix_time_field, odometer, pulses_per_metre),
                 pipeline::runParameters(config, params));
           }),
           py::arg("obs"), py::arg("fixes"), py::arg("fix_time_field"), py::arg("odometer"),
           py::arg("pulses_per_metre"), py::arg("params"), py::arg("config"))
      .def("__iter__", [](py::object self) { return self; })
      .def("__next__", &TripEpochs::next);
}

}  // namespace ommgps::python
