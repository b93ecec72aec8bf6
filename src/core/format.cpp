#include "dynalist/core/format.hpp"

#include <cstdio>

namespace dynalist {

std::string format_double(const char* format, double value) {
  char buf[64];
  const int n = std::snprintf(buf, sizeof buf, format, value);
  return n < 0 ? std::string() : std::string(buf, static_cast<std::size_t>(n < 64 ? n : 63));
}

}  // namespace dynalist
