// --system-method dense|sparse and --least-damped K, read the same way by a normal run and by
// `dynalist sweep` (the same names, words, ranges and messages). Internal to the cli stage.
#pragma once
#include <string>
#include <vector>

#include "dynalist/cli/options.hpp"
#include "option_table.hpp"

namespace dynalist::cli::detail {

// The two option entries; least_damped_given records whether --least-damped was written.
std::vector<OptionSpec> system_method_options(SystemMethod& method, int& least_damped, bool& least_damped_given);
// The usage error of --least-damped without --system-method sparse, or "".
std::string check_system_method(SystemMethod method, bool least_damped_given);

}  // namespace dynalist::cli::detail
