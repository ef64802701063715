#pragma once
// Command-line options shared by the commands that run a trip (match, demo).

#include <vector>

#include "cli_args.hpp"
#include "ommgps/io/run_parameters.hpp"
#include "ommgps/pipeline/trip_runner.hpp"
#include "ommgps/pipeline/trip_setup.hpp"

namespace ommgps::cli {

std::vector<OptionSpec> routeOptionSpecs();  // --route --layer --shape-id --reverse --crs --dtm ...
std::vector<OptionSpec> parameterOptionSpecs();  // --config --param

// route_required: --route must be given (else it may be empty, e.g. given per trip).
pipeline::TripSetupOptions setupOptions(const CliArgs& args, bool route_required = true);
io::RunParameters runParameters(const CliArgs& args);

// Runs the trip, showing progress on a terminal, and prints the paper-style tables.
pipeline::TripRunReport runWithProgress(const pipeline::TripSetup& setup,
                                        const pipeline::TripRunOptions& options,
                                        const io::RunParameters& params, bool quiet);

}  // namespace ommgps::cli
