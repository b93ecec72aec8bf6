// Private to src/plot: picking a LOOK coordinate's curves out of a ResponseResult.
#pragma once
#include <vector>

#include "dynalist/core/linalg.hpp"

namespace dynalist::plot {

// The curve for LOOK index j at 0-based coordinate u0: curves are normally in LOOK order, but
// fall back to a search by coordinate.
template <class Curve>
const Curve* find_curve(const std::vector<Curve>& curves, std::size_t j, int u0) {
  if (j < curves.size() && curves[j].u == u0) return &curves[j];
  for (const auto& c : curves)
    if (c.u == u0) return &c;
  return nullptr;
}

std::vector<double> values_of(const Vec& v);
std::vector<double> amplitudes(const CVec& h);
std::vector<double> phase_lags_deg(const CVec& h);  // -arg in degrees, (-180, 180]

}  // namespace dynalist::plot
