// Modes as JSON; non-finite numbers (a condition estimate of a defective D) become null.
#include "dynalist/report/json_modes.hpp"

#include <cmath>
#include <utility>

#include "dynalist/report/modes_listing.hpp"

namespace dynalist::report {
namespace {

nlohmann::json number(double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr); }
// Arrays built at their final size: a long train's u-vectors are hundreds of thousands of pairs.
nlohmann::json pair(cplx v) {
  nlohmann::json::array_t a;
  a.reserve(2);
  a.push_back(number(v.real()));
  a.push_back(number(v.imag()));
  return nlohmann::json(std::move(a));
}
nlohmann::json vector(const CVec& v) {
  nlohmann::json::array_t a;
  a.reserve(static_cast<std::size_t>(v.size()));
  for (Eigen::Index i = 0; i < v.size(); ++i) a.push_back(pair(v(i)));
  return nlohmann::json(std::move(a));
}

}  // namespace

nlohmann::json modes_json(const solve::EigenResult& eigen, const CMat& u_vectors, const CMat* p_vectors) {
  const CVec& values = eigen.modes.eigenvalues;
  nlohmann::json j;
  j["eigenvalues"] = vector(values);
  j["trace"] = pair(eigen.trace);
  j["diagonalizes"] = eigen.diagonalizes;
  j["off_diagonal"] = number(eigen.off_diagonal);
  j["condition"] = number(eigen.condition);
  nlohmann::json u = nlohmann::json::array(), p = nlohmann::json::array(), modes = nlohmann::json::array();
  for (Eigen::Index k = 0; k < values.size() && k < u_vectors.cols(); ++k) {
    ScaledMode s = scaled_mode(u_vectors, p_vectors, k);
    u.push_back(vector(s.u));
    if (p_vectors) p.push_back(vector(s.p));
  }
  for (const ModeSummary& s : summarize_modes(values, u_vectors)) {
    modes.push_back({{"number", s.number},
                     {"eigenvalue", pair(s.eigenvalue)},
                     {"magnitude", number(s.magnitude)},
                     {"frequency_hz", number(s.frequency_hz)},
                     {"damping_ratio", number(s.damping_ratio)},
                     {"principal_u", s.principal_u}});
  }
  j["u_eigenvectors"] = std::move(u);
  if (p_vectors) j["p_eigenvectors"] = std::move(p);
  j["modes"] = std::move(modes);
  return j;
}

}  // namespace dynalist::report
