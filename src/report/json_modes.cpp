// Modes as JSON; non-finite numbers (a condition estimate of a defective D) become null.
#include "dynalist/report/json_modes.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <utility>

#include "dynalist/report/modes_listing.hpp"

namespace dynalist::report {
namespace {

nlohmann::json number(double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr); }
// Arrays built at their final size: a long train has thousands of eigenvalues.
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

JsonObject modes_json(const solve::EigenResult& eigen, const CMat& u_vectors, const CMat* p_vectors) {
  return modes_json(eigen, u_vectors, p_vectors, summarize_modes(eigen.modes.eigenvalues, u_vectors));
}

JsonObject modes_json(const solve::EigenResult& eigen, const CMat& u_vectors, const CMat* p_vectors,
                      const std::vector<ModeSummary>& summary) {
  const CVec& values = eigen.modes.eigenvalues;
  JsonObject object;
  nlohmann::json& j = object.tree;
  j["eigenvalues"] = vector(values);
  j["trace"] = pair(eigen.trace);
  j["diagonalizes"] = eigen.diagonalizes;
  j["off_diagonal"] = number(eigen.off_diagonal);
  j["condition"] = number(eigen.condition);
  nlohmann::json modes = nlohmann::json::array();
  for (const ModeSummary& s : summary) {
    modes.push_back({{"number", s.number},
                     {"eigenvalue", pair(s.eigenvalue)},
                     {"magnitude", number(s.magnitude)},
                     {"frequency_hz", number(s.frequency_hz)},
                     {"damping_ratio", number(s.damping_ratio)},
                     {"principal_u", s.principal_u}});
  }
  j["modes"] = std::move(modes);
  const Eigen::Index count = std::min(values.size(), u_vectors.cols());
  const auto vectors = [count](std::function<CVec(Eigen::Index)> column) {
    return [count, column = std::move(column)](const JsonSink& sink, int indent, unsigned depth) {
      write_complex_columns(count, column, indent, sink, depth);
    };
  };
  object.text.push_back(
      {"u_eigenvectors", vectors([&u_vectors](Eigen::Index k) { return scaled_mode(u_vectors, nullptr, k).u; })});
  if (p_vectors)
    object.text.push_back({"p_eigenvectors", vectors([&u_vectors, p_vectors](Eigen::Index k) {
                             return scaled_mode(u_vectors, p_vectors, k).p;
                           })});
  return object;
}

}  // namespace dynalist::report
