#pragma once
// All parameters of one OMMGPS run: the engine's, the odometer input's, the evaluation's,
// and the registry that names each one for `--param name=value`, `--config FILE` and
// `ommgps params`. The meaning and default of each number is documented once, where its
// struct declares it; the registry only points at it.

#include <functional>
#include <string>
#include <vector>

#include "ommgps/engine/engine_parameters.hpp"
#include "ommgps/evaluation/evaluation_params.hpp"
#include "ommgps/odometer/odometer_counter.hpp"

namespace ommgps::io {

struct RunParameters {
  engine::EngineParameters engine;
  odometer::OdometerCounterParams odometer;
  evaluation::EvaluationParams evaluation;
  double odo_time_offset_s = 0.0;  // s, added to odometer times to make them GPST [R] §1.2
  // s. An odometer reading this close to a GNSS epoch is not an epoch of its own: the GNSS
  // epoch takes its distance, interpolated. Otherwise an odometer logged off the GNSS
  // seconds would put an odometer-only epoch between every two GNSS epochs, and no fix
  // would have a previous Raw to be tested against [R].
  double odo_merge_s = 0.5;
  // m; a route farther than this from the receiver's first fix is a warning naming the
  // distance (issue 15: a wrong route or observation file otherwise fails in silence) [R]
  double first_fix_max_route_distance_m = 1000.0;
  // A route layer's own accuracy_m (io::RouteLine::accuracy_m), where it has one, stands for
  // engine.tight.route_sigma_m: the line's error is a property of the line's data, as a
  // surveyed line's metadata states it. False: route_sigma_m whatever the route says.
  bool route_sigma_from_route = true;
};

struct ParameterInfo {
  std::string name;           // as on the command line
  std::string group;          // spp, height, route, matching, cdop, vdgps, odometer, eval
  std::string unit;           // "m", "deg", "s", "" (dimensionless), or the choices
  std::string default_value;  // as text
  std::string meaning;
};

class ParameterRegistry {
 public:
  ParameterRegistry();

  const std::vector<ParameterInfo>& parameters() const { return infos_; }
  // Sets one parameter from text; InputError naming the parameter and what it accepts.
  void set(RunParameters& p, const std::string& name, const std::string& value) const;
  // "name=value", as given to --param.
  void assign(RunParameters& p, const std::string& name_equals_value) const;
  // A JSON object of name: value pairs (numbers, booleans or strings).
  void applyConfig(RunParameters& p, const std::string& json_path) const;
  std::string value(const RunParameters& p, const std::string& name) const;

  struct Binding {
    std::function<void(RunParameters&, const std::string&)> set;
    std::function<std::string(const RunParameters&)> get;
  };

 private:
  const Binding& find(const std::string& name) const;

  std::vector<ParameterInfo> infos_;
  std::vector<Binding> bindings_;
};

}  // namespace ommgps::io
