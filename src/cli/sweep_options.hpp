// The speed-range options of `dynalist sweep`, which `dynalist study` takes too (same names,
// defaults and checks). Internal to the cli stage.
#pragma once
#include <string>
#include <vector>

#include "option_table.hpp"

namespace dynalist::cli::detail {

// --from, --to, --tolerance, --steps.
std::vector<OptionSpec> sweep_range_options(double& from, double& to, double& tolerance, int& steps);
// The usage error of a bad range or tolerance, or "".
std::string check_sweep_range(double from, double to, double tolerance);
// The usage error of --least-damped below 1 in `command` ("sweep", "study"), or "".
std::string check_tracked_modes(int least_damped, const std::string& command);

}  // namespace dynalist::cli::detail
