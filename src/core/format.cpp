#include "dynalist/core/format.hpp"

#include <cstdio>

namespace dynalist {

std::string format_double(const char* format, double value) {
  char buf[64];
  const int n = std::snprintf(buf, sizeof buf, format, value);
  return n < 0 ? std::string() : std::string(buf, static_cast<std::size_t>(n < 64 ? n : 63));
}

std::string one_based_list(const std::vector<int>& indices, const char* separator) {
  std::string s;
  for (std::size_t i = 0; i < indices.size(); ++i) s += (i ? separator : "") + std::to_string(indices[i] + 1);
  return s;
}

}  // namespace dynalist
