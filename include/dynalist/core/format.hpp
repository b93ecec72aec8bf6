// One number through a printf format ("%.3e", "%g"): messages and listings that need C's exact
// rendering rather than iostream's.
#pragma once
#include <string>
#include <vector>

namespace dynalist {

std::string format_double(const char* format, double value);

// 0-based indices as the 1-based numbers users read: {0, 2, 5} -> "1, 3, 6" (or with separator).
std::string one_based_list(const std::vector<int>& indices, const char* separator = ", ");

}  // namespace dynalist
