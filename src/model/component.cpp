#include "dynalist/model/component.hpp"

#include <cmath>
#include <cstdio>

namespace dynalist::model {

std::string component_name(double name) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.2f", name == 0.0 ? 0.0 : name);  // no "-0.00"
  return buf;
}

bool same_name(double a, double b) { return std::llround(a * 100.0) == std::llround(b * 100.0); }

}  // namespace dynalist::model
