#pragma once
// The OMMGPS epoch loop (Taylor et al. 2006; ALGORITHMS.md 2.4 in the execution order of
// 2.2): configure once with the route, terrain and frames, then push one epoch at a time and
// get that epoch's solution back. Memory is bounded by the windows (CDOP history, the
// odometer FIFO), so the same object serves a whole-trip batch, a live feed and the plugin.

#include <memory>

#include "ommgps/engine/engine_parameters.hpp"
#include "ommgps/engine/epoch_input.hpp"
#include "ommgps/engine/epoch_solution.hpp"
#include "ommgps/engine/trip_context.hpp"

namespace ommgps::engine {

class OmmgpsEngine {
 public:
  // Throws InputError when a parameter is out of range.
  OmmgpsEngine(const TripContext& context, const EngineParameters& params);
  ~OmmgpsEngine();
  OmmgpsEngine(OmmgpsEngine&&) noexcept;
  OmmgpsEngine& operator=(OmmgpsEngine&&) noexcept;

  // Epochs must come in increasing time (InputError otherwise). Observations need the
  // navigation store of the context.
  EpochSolution push(const EpochInput& input);

  const EngineParameters& parameters() const;

 private:
  struct State;
  std::unique_ptr<State> state_;
};

}  // namespace ommgps::engine
