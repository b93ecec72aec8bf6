// One number through a printf format ("%.3e", "%g"): messages and listings that need C's exact
// rendering rather than iostream's.
#pragma once
#include <string>

namespace dynalist {

std::string format_double(const char* format, double value);

}  // namespace dynalist
