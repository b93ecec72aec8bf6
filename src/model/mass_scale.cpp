// Free mass terms the component eigen solution cannot resolve beside the unit block of
// E = diag(I, M_ff): detected here so the user is told the term, not "E is singular".
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

#include "dynalist/core/format.hpp"
#include "dynalist/model/builders.hpp"

namespace dynalist::model {
std::optional<MassScaleProblem> mass_scale_problem(const ComponentModel& c) {
  const Eigen::Index nf = c.nfree, nc = c.ncon;
  if (nf <= 0 || c.mass.rows() != c.n() || c.mass.cols() != c.n()) return std::nullopt;
  const Mat m = c.mass.bottomRightCorner(nf, nf);
  if (!m.allFinite()) return std::nullopt;
  // Eigen's FullPivLU rank threshold on the 2 NFREE x 2 NFREE matrix E.
  const double threshold = std::numeric_limits<double>::epsilon() * static_cast<double>(2 * nf);
  Eigen::Index bi = 0, bj = 0;
  const double largest = m.cwiseAbs().maxCoeff(&bi, &bj);
  // Full pivoting takes the largest term first; every unit pivot of I then counts as zero.
  if (1.0 <= threshold * largest)
    return MassScaleProblem{nc + bi + 1, nc + bj + 1, m(bi, bj), true, 1.0 / threshold};
  // Every term of M at most the floor: the whole block is numerically zero beside I.
  const double floor = threshold * std::max(1.0, largest);
  if (largest > 0 && largest <= floor) return MassScaleProblem{nc + bi + 1, nc + bj + 1, m(bi, bj), false, floor};
  // A term alone in its row and column is its own pivot.
  for (Eigen::Index i = 0; i < nf; ++i) {
    const double d = m(i, i);
    if (d == 0.0 || std::fabs(d) > floor) continue;
    const bool alone = m.row(i).cwiseAbs().sum() == std::fabs(d) && m.col(i).cwiseAbs().sum() == std::fabs(d);
    if (alone) return MassScaleProblem{nc + i + 1, nc + i + 1, d, false, floor};
  }
  return std::nullopt;
}

std::string mass_scale_message(const MassScaleProblem& p) {
  const std::string term = "AMASS(" + std::to_string(p.row) + "," + std::to_string(p.col) + ") = " + format_double("%.2E", p.value);
  if (p.too_large)
    return term + " is too large for the eigen solution: beside the unit block of E = diag(I, M) a free mass term of " +
           format_double("%.2E", p.limit) + " (1 / (2 NFREE x 2.2E-16)) or more makes E numerically singular; rescale the units";
  return term + " is too small for the eigen solution: beside the unit block of E = diag(I, M) a free mass term of " +
         format_double("%.2E", p.limit) + " (2 NFREE x 2.2E-16 x the largest term) or less is numerically zero; rescale the units";
}

}  // namespace dynalist::model
