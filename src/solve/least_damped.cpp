// Least-damped modes of (lambda^2 M + lambda C + K) q = 0 by shift-invert Arnoldi (ARPACK-NG).
//
// Linearisation, used only implicitly: z = [q ; lambda q], A z = lambda B z with
// A = [[0, I], [-K, -C]], B = blockdiag(I, M). The shift-invert operator S = (A - sigma B)^-1 B
// applied to x = [x1 ; x2] needs one solve with P(sigma) = sigma^2 M + sigma C + K:
//   y1 = -P(sigma)^-1 (M (x2 + sigma x1) + C x1),   y2 = x1 + sigma y1,
// and its eigenvalues theta = 1 / (lambda - sigma): the largest |theta| are the lambda nearest
// sigma. One sparse complex LU (KLU) per shift; nothing of size n x n is formed densely.
//
// Shifts. sigma = i omega on the imaginary axis. Each shift returns the `per_shift` eigenvalues
// nearest it, so the disc |lambda - sigma| < r (r = distance of the farthest) holds no others.
// Once the `count` least-damped modes found so far reach depth d (the count-th largest real part
// is -d), every eigenvalue with real part above -d lies in the strip |Re| <= d; the discs are
// checked to cover that strip from 0 to the highest shift frequency, and shifts are added in
// the middle of every gap until they do (at most options.max_added_shifts). Modes above the highest
// shift frequency are found only when a disc reaches them.
//
// Real eigenvalues (overdamped modes) come out of the complex iteration slightly complex; a find
// is taken as real by its real projection's residual (merge), and a nearly real find that is not
// (a loose value where a shift's wanted values end inside a cluster of them) is refined by a
// shift on the real axis at it, whose values replace the loose ones (run, drop_contradicted).
#include "dynalist/solve/least_damped.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <functional>
#include <limits>
#include <utility>
#include <vector>

#include "dynalist/core/error.hpp"
#include "dynalist/solve/sparse_direct.hpp"
#include "least_damped_krylov.hpp"

namespace dynalist::solve {
namespace {

constexpr double kTwoPi = 6.283185307179586476925286766559;
// Default spread (Hz): the rail-vehicle band (carbody modes near 1 Hz, hunting 1-10 Hz, bogie
// and wheelset modes up to 20 Hz), denser at the low end where the least-damped modes live.
const double kDefaultShiftsHz[] = {0.1, 0.3, 0.6, 1.0, 1.5, 2.0, 3.0, 4.5, 6.0, 8.0, 10.0, 13.0, 16.0, 20.0};
constexpr double kRealTolerance = 1e-9;  // |Im lambda| below this relative size: a real eigenvalue
// ... and so is one whose real projection (Re lambda, Re q) leaves a residual no larger than this
// many times the find's own, or than kRealFloor (rounding: residuals of converged values are
// 1e-19 to 1e-15), see merge.
constexpr double kRealProjection = 10;
constexpr double kRealFloor = 8 * std::numeric_limits<double>::epsilon();
constexpr double kSameValue = 1e-6;      // two finds of one eigenvalue agree to this relative size
constexpr double kSameSpace = 1e-3;      // ... and their vectors are dependent to this size
constexpr double kInside = 1e-6;         // relative margin of "inside a shift's disc"
constexpr double kNearReal = 1e-2;       // a non-real find below this relative Im is refined (see run)
constexpr int kMaxRefinements = 16;      // refinement shifts per search

struct Pencil {
  Eigen::Index n = 0;
  CSpMat m, c, k;
  double norm_m = 0, norm_c = 0, norm_k = 0;  // Frobenius norms

  CSpMat at(cplx s) const {
    CSpMat p = (s * s) * m + s * c + k;
    p.makeCompressed();
    return p;
  }
  double residual(cplx lambda, const CVec& q) const {
    const CVec r = (lambda * lambda) * (m * q) + lambda * (c * q) + k * q;
    const double a = std::abs(lambda);
    const double scale = (a * a * norm_m + a * norm_c + norm_k) * q.norm();
    return scale > 0 ? r.norm() / scale : r.norm();
  }
};

struct Mode {
  cplx value;       // Im >= 0 (the positive-imaginary member represents a pair)
  CVec q;           // unit norm, largest entry real positive
  double residual;  // Pencil::residual of (value, q)
  std::vector<int> found_by;  // the shifts (indices of their discs) whose values include it
};

// Unit norm, largest-magnitude entry real and positive (a deterministic phase).
void normalise(CVec& q) {
  Eigen::Index big = 0;
  q.cwiseAbs().maxCoeff(&big);
  const cplx top = q(big);
  if (std::abs(top) > 0) q *= std::conj(top) / std::abs(top);
  q /= q.norm();
  q(big) = cplx(q(big).real(), 0);
}

CVec start_vector(Eigen::Index dim, std::uint64_t state) {
  CVec v(dim);
  for (Eigen::Index i = 0; i < dim; ++i) {
    double part[2];
    for (double& p : part) {
      state = state * 6364136223846793005ULL + 1442695040888963407ULL;
      p = static_cast<double>(state >> 11) * 0x1.0p-53 - 0.5;
    }
    v(i) = cplx(part[0], part[1]);
  }
  return v;
}

struct ShiftResult {
  cplx sigma;
  int applications = 0;
  std::vector<cplx> values;
  std::vector<CVec> vectors;
  double radius = 0;     // every eigenvalue within it of the shift is among `values`
  bool complete = true;  // all per_shift values converged
  int restarts = 0;
};

ShiftResult solve_at_shift(const Pencil& p, ComplexSparseLu& lu, cplx sigma, int per_shift, int basis,
                           const LeastDampedOptions& options, const std::string& subject) {
  lu.factor(p.at(sigma));
  const Eigen::Index n = p.n;
  CMat rhs(n, 1);
  auto op = [&](const CVec& x, CVec& y) {
    rhs.col(0) = p.m * (x.tail(n) + sigma * x.head(n)) + p.c * x.head(n);
    const CMat y1 = -lu.solve(rhs);
    y.resize(2 * n);
    y.head(n) = y1.col(0);
    y.tail(n) = x.head(n) + sigma * y1.col(0);
  };
  // Start in the range of S (one application of S to a pseudo-random vector).
  CVec start;
  op(start_vector(2 * n, 0x2545F4914F6CDD1DULL), start);
  detail::KrylovOptions ko;
  ko.wanted = per_shift;
  ko.basis = basis;
  ko.tolerance = std::max(options.tolerance, 1e-15);
  ko.max_restarts = options.max_iterations;
  const detail::KrylovResult kr = detail::arnoldi_largest(op, start, ko, subject);

  ShiftResult out;
  out.sigma = sigma;
  out.applications = kr.operator_applications + 1;
  out.restarts = kr.restarts;
  out.complete = kr.converged >= std::min<Eigen::Index>(per_shift, 2 * n - 1);
  for (Eigen::Index i = 0; i < kr.values.size(); ++i) {
    const cplx lambda = sigma + cplx(1, 0) / kr.values(i);
    // z = [q ; lambda q]: least-squares q from both halves.
    const CVec z = kr.vectors.col(i);
    CVec q = (z.head(n) + std::conj(lambda) * z.tail(n)) / (1 + std::norm(lambda));
    out.values.push_back(lambda);
    out.vectors.push_back(std::move(q));
    out.radius = std::max(out.radius, std::abs(lambda - sigma));
  }
  // Values that converged out of order say nothing about what lies nearer: no disc.
  if (!out.complete) out.radius = 0;
  return out;
}

// Adds a find unless the same mode is already known (same eigenvalue, vector in the span of the
// vectors already kept for it: a multiple eigenvalue keeps one vector per dimension); a find of a
// known mode with a smaller residual replaces it (shifts far from a cluster converge its members
// less far than a shift near it).
//
// A real eigenvalue of the real pencil comes out of the complex iteration with an imaginary part
// of the size of its error, and its vector with an imaginary part too. The error is the
// eigenvalue's condition number times the backward error: for the overdamped modes of heavily
// damped couplers (a cluster of real eigenvalues, one per car, condition numbers of 1e8 at 20
// cars) it is far above any fixed relative size, and such a find taken for a pair would be
// listed twice (the pair's two members) and found again from the next shift as another "pair".
// So a find is also real when its real projection (Re lambda, Re q) is as good an eigenpair as
// the find itself: the projection of a true pair a +- ib leaves a residual of order b/|lambda|.
// Returns the find as classified (real, or the positive-imaginary member) and its residual.
std::pair<cplx, double> merge(std::vector<Mode>& modes, const Pencil& p, cplx lambda, CVec q, int shift) {
  const double a = std::max(std::abs(lambda), std::numeric_limits<double>::min());
  normalise(q);
  double residual = p.residual(lambda, q);
  bool real = std::abs(lambda.imag()) <= kRealTolerance * a;
  if (!real) {
    CVec projection = q.real().cast<cplx>();
    if (projection.norm() > 0) {
      normalise(projection);
      const double projected = p.residual(cplx(lambda.real(), 0), projection);
      real = projected <= std::max(kRealProjection * residual, kRealFloor);
    }
  }
  if (real) {
    lambda = cplx(lambda.real(), 0);
    q = q.real().cast<cplx>();  // a real eigenvalue of a real pencil has a real vector
    normalise(q);
    residual = p.residual(lambda, q);
  } else if (lambda.imag() < 0) {
    return {std::conj(lambda), residual};  // its conjugate is nearer the shift: found too
  }
  std::vector<Mode*> same;
  for (Mode& m : modes)
    if (std::abs(m.value - lambda) <= kSameValue * a) same.push_back(&m);
  if (!same.empty()) {
    CMat basis(q.size(), static_cast<Eigen::Index>(same.size()));
    for (std::size_t j = 0; j < same.size(); ++j) basis.col(static_cast<Eigen::Index>(j)) = same[j]->q;
    Eigen::HouseholderQR<CMat> qr(basis);
    const CMat Q = qr.householderQ() * CMat::Identity(q.size(), basis.cols());
    if ((q - Q * (Q.adjoint() * q)).norm() <= kSameSpace) {
      for (Mode* m : same) m->found_by.push_back(shift);
      if (same.size() == 1 && residual < same.front()->residual) {
        same.front()->value = lambda;
        same.front()->q = std::move(q);
        same.front()->residual = residual;
      }
      return {lambda, residual};
    }
  }
  modes.push_back({lambda, std::move(q), residual, {shift}});
  return {lambda, residual};
}

// Representatives ordered by decreasing real part, then increasing imaginary part.
void order(std::vector<Mode>& modes) {
  std::stable_sort(modes.begin(), modes.end(), [](const Mode& x, const Mode& y) {
    if (x.value.real() != y.value.real()) return x.value.real() > y.value.real();
    return x.value.imag() < y.value.imag();
  });
}

// Depth d of the count least-damped modes (pairs count as two); infinity when fewer are known.
double depth(const std::vector<Mode>& ordered, int count) {
  int taken = 0;
  for (const Mode& m : ordered) {
    taken += m.value.imag() > 0 ? 2 : 1;
    if (taken >= count) return -m.value.real();
  }
  return std::numeric_limits<double>::infinity();
}

std::string format_shift(cplx sigma) {
  char b[48];
  if (sigma.real() == 0)
    std::snprintf(b, sizeof b, "%.4g Hz", sigma.imag() / kTwoPi);
  else
    std::snprintf(b, sizeof b, "the real shift %.4g", sigma.real());
  return b;
}

struct Disc {
  cplx centre;  // the shift: i omega, or a real one that refines a nearly real find (see run)
  double radius;   // the farthest value: what the shifts cover (gaps)
  double trusted;  // every eigenvalue nearer than this is among the values (drop_contradicted)
  std::vector<cplx> values;  // the shift's values (Im >= 0: those merge kept or matched)
  std::vector<double> residuals;
};

// A non-real find with a relative imaginary part below kNearReal (see run).
bool nearly_real(cplx v) { return v.imag() > 0 && v.imag() < kNearReal * std::abs(v) && v.real() != 0; }

// A complete shift found every eigenvalue within its disc. A real or nearly real mode that lies
// inside a disc whose shift did not find it is a poorly converged value of another shift when its
// residual is larger than that of the shift's value nearest to it, or when it is nearly real and
// the disc is a refinement's (made to replace such values): when a shift's wanted values end
// inside a cluster of nearly equidistant eigenvalues (the overdamped modes of a train, all at one
// distance from a shift well above them), the iteration stops at its tolerance on the operator,
// and a cluster member with a condition number of 1e8 is then 1e-3 off, between the true members.
// Dropped. Complex clusters are left alone: one of a 100-car train with 1e4 lb/ft couplers (100
// members, condition numbers of 1e13) is cut by every shift's disc, so no disc vouches for them.
void drop_contradicted(std::vector<Mode>& modes, const std::vector<Disc>& discs) {
  std::erase_if(modes, [&](const Mode& m) {
    if (!(m.value.imag() == 0 || nearly_real(m.value))) return false;
    for (std::size_t a = 0; a < discs.size(); ++a) {
      const Disc& d = discs[a];
      if (!(d.trusted > 0) || d.values.empty() ||
          std::find(m.found_by.begin(), m.found_by.end(), static_cast<int>(a)) != m.found_by.end())
        continue;
      if (!(std::abs(m.value - d.centre) < d.trusted * (1 - kInside))) continue;
      std::size_t nearest = 0;
      for (std::size_t j = 1; j < d.values.size(); ++j)
        if (std::abs(d.values[j] - m.value) < std::abs(d.values[nearest] - m.value)) nearest = j;
      if (m.residual > d.residuals[nearest] || (d.centre.real() != 0 && nearly_real(m.value))) return true;
    }
    return false;
  });
}

// Midpoints of the stretches of [0, top] that no disc covers at distance d from the axis.
std::vector<double> gaps(std::vector<Disc> discs, double d, double top) {
  std::vector<std::pair<double, double>> cover;
  for (const Disc& c : discs)
    if (c.centre.real() == 0 && c.radius > d) {  // the shifts on the axis
      const double h = std::sqrt(c.radius * c.radius - d * d);
      cover.emplace_back(c.centre.imag() - h, c.centre.imag() + h);
    }
  std::sort(cover.begin(), cover.end());
  std::vector<double> mid;
  const double slack = 1e-9 * std::max(top, 1.0);
  double reached = 0;
  for (const auto& [lo, hi] : cover) {
    if (lo > reached + slack) mid.push_back(0.5 * (reached + std::min(lo, top)));
    reached = std::max(reached, hi);
    if (reached >= top) break;
  }
  if (reached + slack < top) mid.push_back(0.5 * (reached + top));
  return mid;
}

}  // namespace

LeastDampedModes least_damped_modes(const SpMat& mass, const SpMat& damping, const SpMat& stiffness,
                                    const LeastDampedOptions& options, const std::string& subject) {
  const Eigen::Index n = mass.rows();
  if (n == 0 || mass.cols() != n || damping.rows() != n || damping.cols() != n || stiffness.rows() != n ||
      stiffness.cols() != n)
    throw NumericalError(subject, "the M, C and K matrices of the least-damped mode search are not square of one size");
  if (options.count < 1 || !(options.tolerance > 0) || options.max_iterations < 1 || options.max_added_shifts < 0)
    throw NumericalError(subject, "least-damped mode search: count, tolerance and max_iterations must be positive");
  Pencil p;
  p.n = n;
  p.m = mass.cast<cplx>();
  p.c = damping.cast<cplx>();
  p.k = stiffness.cast<cplx>();
  p.norm_m = mass.norm();
  p.norm_c = damping.norm();
  p.norm_k = stiffness.norm();
  if (!std::isfinite(p.norm_m + p.norm_c + p.norm_k))
    throw NumericalError(subject, "the M, C and K matrices contain a non-finite value");

  std::vector<double> omegas;
  if (options.shifts_hz.empty())
    for (double f : kDefaultShiftsHz) omegas.push_back(kTwoPi * f);
  else
    for (double f : options.shifts_hz) omegas.push_back(kTwoPi * std::abs(f));
  std::sort(omegas.begin(), omegas.end());
  omegas.erase(std::unique(omegas.begin(), omegas.end()), omegas.end());
  const double top = omegas.back();
  // Enough per shift that one disc can hold all wanted modes, bounded by the dimension.
  const int per_shift = static_cast<int>(std::min<Eigen::Index>(std::max(options.count, 12), 2 * n));

  LeastDampedModes out;
  ComplexSparseLu lu(subject);
  std::vector<Mode> modes;
  std::vector<Disc> discs;
  // The Krylov basis: room for the wanted values and as many again; a shift whose values do
  // not all converge (a cluster larger than the basis) is solved once more with a basis three
  // times as large before its converged values are taken alone.
  const int basis = static_cast<int>(std::min<Eigen::Index>(std::max(2 * per_shift + 1, per_shift + 20), 2 * n));
  const int wide_basis = static_cast<int>(std::min<Eigen::Index>(3 * basis, 2 * n));
  int incomplete = 0;
  std::string incomplete_reason;
  auto at = [&](cplx sigma, int ncv) {
    try {
      return solve_at_shift(p, lu, sigma, per_shift, ncv, options, subject);
    } catch (const NumericalError&) {  // the shift hit an eigenvalue: move it slightly, once
      sigma = sigma * (1 + 1e-6) + cplx(0, 1e-9);
      return solve_at_shift(p, lu, sigma, per_shift, ncv, options, subject);
    }
  };
  int refinements = 0;
  // A shift far above a cluster of nearly real eigenvalues (the overdamped modes of heavily
  // damped couplers) sees them all at nearly one distance; where its wanted values end inside
  // such a cluster, the outer ones converge only to the iteration's tolerance on the operator,
  // which for members with condition numbers of 1e8 leaves them 1e-4 off and slightly complex:
  // a nearly real find (0 < Im < kNearReal |lambda|) that is not real. A shift on the real axis
  // at such a find sees the cluster spread out and finds its members to rounding;
  // drop_contradicted then drops the loose finds inside its disc.
  std::function<void(cplx)> run = [&](cplx sigma) {
    ShiftResult r = at(sigma, basis);
    if (!r.complete && wide_basis > basis) {
      out.operator_applications += r.applications;
      r = at(sigma, wide_basis);
    }
    if (!r.complete) {
      ++incomplete;
      incomplete_reason = "at " + format_shift(sigma) + " " + std::to_string(r.values.size()) + " of " +
                          std::to_string(per_shift) + " values converged in " + std::to_string(options.max_iterations) +
                          " restarts (a cluster of nearly equal eigenvalues)";
    }
    const int shift = static_cast<int>(discs.size());
    Disc disc{r.sigma, r.radius, r.radius, {}, {}};
    for (std::size_t i = 0; i < r.values.size(); ++i) {
      const auto [value, residual] = merge(modes, p, r.values[i], std::move(r.vectors[i]), shift);
      disc.values.push_back(value);
      disc.residuals.push_back(residual);
    }
    // The values are to be trusted only up to the first loose one.
    for (const cplx v : disc.values)
      if (nearly_real(v)) disc.trusted = std::min(disc.trusted, std::abs(v - disc.centre));
    discs.push_back(disc);
    ++out.shifts;
    out.operator_applications += r.applications;
    if (sigma.real() != 0) return;  // a refinement is not refined again
    for (const cplx v : disc.values) {
      if (!nearly_real(v) || refinements >= kMaxRefinements) continue;
      bool inside = false;
      for (const Disc& d : discs)
        inside = inside || (d.centre.real() != 0 && std::abs(v - d.centre) < d.trusted * (1 - kInside));
      if (inside) continue;
      ++refinements;
      run(cplx(v.real(), 0));
    }
  };
  for (double omega : omegas) run(cplx(0, omega));

  int added = 0;
  bool covered = per_shift >= 2 * n;  // every eigenvalue was found at each shift
  while (!covered) {
    drop_contradicted(modes, discs);
    order(modes);
    double d = depth(modes, options.count);
    if (!std::isfinite(d)) break;
    double right = 0;  // unstable modes reach into Re > 0: cover them as deep
    for (const Mode& m : modes) right = std::max(right, m.value.real());
    const std::vector<double> todo = gaps(discs, std::max(std::abs(d), right), top);
    if (todo.empty()) {
      covered = true;
      break;
    }
    if (added + static_cast<int>(todo.size()) > options.max_added_shifts) break;
    for (double omega : todo) run(cplx(0, omega));
    added += static_cast<int>(todo.size());
  }
  if (!covered)
    out.warnings.push_back("the shifts do not cover the least-damped strip after " + std::to_string(added) +
                           " added shifts: a least-damped mode may be missing");

  drop_contradicted(modes, discs);
  order(modes);
  std::vector<cplx> values;
  std::vector<CVec> vectors;
  for (const Mode& m : modes) {
    if (static_cast<int>(values.size()) >= options.count) break;
    if (m.value.imag() > 0) {  // a pair: negative-imaginary member first, kept whole
      values.push_back(std::conj(m.value));
      vectors.push_back(m.q.conjugate());
    }
    values.push_back(m.value);
    vectors.push_back(m.q);
  }
  const Eigen::Index k = static_cast<Eigen::Index>(values.size());
  out.eigenvalues.resize(k);
  out.vectors.resize(n, k);
  out.residuals.resize(k);
  int loose = 0;
  for (Eigen::Index j = 0; j < k; ++j) {
    out.eigenvalues(j) = values[static_cast<std::size_t>(j)];
    out.vectors.col(j) = vectors[static_cast<std::size_t>(j)];
    out.residuals(j) = p.residual(out.eigenvalues(j), out.vectors.col(j));
    if (!(out.residuals(j) <= options.tolerance)) ++loose;
  }
  if (loose > 0) {
    char tolerance[32];  // %g: std::to_string's fixed six decimals print 1e-10 as 0.000000
    std::snprintf(tolerance, sizeof tolerance, "%g", options.tolerance);
    out.warnings.push_back(std::to_string(loose) + " least-damped mode(s) have a relative residual above " + tolerance);
  }
  if (incomplete > 0)
    out.warnings.push_back("the Krylov iteration did not converge at " + std::to_string(incomplete) +
                           " shift(s), the converged modes are kept: " + incomplete_reason);
  if (k < options.count)
    out.warnings.push_back("only " + std::to_string(k) + " of the " + std::to_string(options.count) +
                           " requested least-damped modes were found" +
                           (incomplete > 0 ? " (the Krylov iteration did not converge at every shift)" : ""));
  return out;
}

}  // namespace dynalist::solve
