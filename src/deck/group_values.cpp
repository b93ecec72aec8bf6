// Access to the values a namelist group ended up with.
#include "dynalist/deck/group_values.hpp"

#include <algorithm>
#include <cmath>

namespace dynalist::deck {

namespace {
double default_of(const std::string& group, const std::string& name) {
  const VarSpec* spec = find_variable(group, name);
  return spec ? spec->default_value : 0.0;
}
}  // namespace

bool GroupValues::has(const std::string& name) const {
  auto it = vars_.find(name);
  return it != vars_.end() && !it->second.elements.empty();
}

double GroupValues::real(const std::string& name, long i, long j) const {
  auto it = vars_.find(name);
  if (it != vars_.end()) {
    auto e = it->second.elements.find({i, j});
    if (e != it->second.elements.end()) return e->second.value;
  }
  return default_of(group_, name);
}

long GroupValues::integer(const std::string& name, long i, long j) const {
  // The reader keeps integer variables within +-1e15; a real read as integer is clamped likewise.
  return static_cast<long>(std::clamp(std::trunc(real(name, i, j)), -1e15, 1e15));
}

Vec GroupValues::vector(const std::string& name, long n) const {
  Vec v = Vec::Constant(n, default_of(group_, name));
  auto it = vars_.find(name);
  if (it == vars_.end()) return v;
  for (const auto& [ij, e] : it->second.elements)
    if (ij.second == 1 && ij.first >= 1 && ij.first <= n) v(ij.first - 1) = e.value;
  return v;
}

Mat GroupValues::matrix(const std::string& name, long rows, long cols) const {
  Mat m = Mat::Constant(rows, cols, default_of(group_, name));
  auto it = vars_.find(name);
  if (it == vars_.end()) return m;
  for (const auto& [ij, e] : it->second.elements)
    if (ij.first >= 1 && ij.first <= rows && ij.second >= 1 && ij.second <= cols)
      m(ij.first - 1, ij.second - 1) = e.value;
  return m;
}

SpMat GroupValues::sparse_matrix(const std::string& name, long rows, long cols) const {
  if (default_of(group_, name) != 0.0) return matrix(name, rows, cols).sparseView();
  std::vector<Eigen::Triplet<double>> t;
  if (auto it = vars_.find(name); it != vars_.end())
    for (const auto& [ij, e] : it->second.elements)
      if (ij.first >= 1 && ij.first <= rows && ij.second >= 1 && ij.second <= cols && e.value != 0.0)
        t.emplace_back(static_cast<int>(ij.first - 1), static_cast<int>(ij.second - 1), e.value);
  SpMat m(rows, cols);
  m.setFromTriplets(t.begin(), t.end());  // one element per (i, j): the map holds the last assignment
  m.makeCompressed();
  return m;
}

SourceLoc GroupValues::loc_of(const std::string& name, long i, long j) const {
  auto it = vars_.find(name);
  if (it == vars_.end()) return loc_;
  auto e = it->second.elements.find({i, j});
  if (e != it->second.elements.end()) return e->second.loc;
  return it->second.elements.empty() ? loc_ : it->second.first;
}

std::pair<long, long> GroupValues::extent(const std::string& name) const {
  std::pair<long, long> ext{0, 0};
  auto it = vars_.find(name);
  if (it == vars_.end()) return ext;
  for (const auto& [ij, e] : it->second.elements) {
    ext.first = std::max(ext.first, ij.first);
    ext.second = std::max(ext.second, ij.second);
  }
  return ext;
}

std::optional<std::pair<std::pair<long, long>, SourceLoc>> GroupValues::outside(const std::string& name, long rows,
                                                                                long cols) const {
  auto it = vars_.find(name);
  if (it == vars_.end()) return std::nullopt;
  // Report the earliest card, so the user fixes the first mistake first.
  std::optional<std::pair<std::pair<long, long>, SourceLoc>> best;
  for (const auto& [ij, e] : it->second.elements) {
    if (ij.first <= rows && ij.second <= cols) continue;
    const bool earlier = !best || e.loc.card < best->second.card ||
                         (e.loc.card == best->second.card && e.loc.column < best->second.column);
    if (earlier) best = std::make_pair(ij, e.loc);
  }
  return best;
}

ArrayValue& GroupValues::array(const VarSpec& spec) {
  ArrayValue& a = vars_[std::string(spec.name)];
  if (!a.spec) a.spec = &spec;
  return a;
}

void GroupValues::merge_from(const GroupValues& later) {
  for (const auto& [name, arr] : later.vars_) {
    ArrayValue& mine = vars_[name];
    if (!mine.spec) {
      mine.spec = arr.spec;
      mine.first = arr.first;
    }
    mine.leading = arr.leading;
    for (const auto& [ij, e] : arr.elements) mine.elements[ij] = e;
  }
  loc_ = later.loc_;
  if (group_.empty()) group_ = later.group_;
}

}  // namespace dynalist::deck
