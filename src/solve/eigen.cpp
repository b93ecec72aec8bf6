// Complex modes of E x' = F x: D = E^-1 F, Hessenberg-QR (Eigen), biorthogonal left vectors.
#include "dynalist/solve/eigen.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <numeric>

#include <Eigen/Eigenvalues>
#include <Eigen/LU>
#include <Eigen/QR>

#include "dynalist/core/error.hpp"

namespace dynalist::solve {
namespace {

constexpr double kTieTolerance = 1e-10;  // |lambda| equal within this relative size: same magnitude
constexpr double kPairTolerance = 1e-8;  // lambda_b = conj(lambda_a) within this: one conjugate pair

template <class M>
void check_pencil(const M& E, const M& F, const std::string& subject) {
  if (E.rows() == 0 || E.rows() != E.cols() || F.rows() != E.rows() || F.cols() != E.cols())
    throw NumericalError(subject, "the E and F matrices of the eigenproblem are not square of one size");
  if (!E.allFinite() || !F.allFinite())
    throw NumericalError(subject, "the eigenproblem matrices contain a non-finite value");
}

std::string sci(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.3e", v);
  return buf;
}

// Shared tail of solve_real / solve_complex: scale, order, pair, left vectors, check.
EigenResult finish(const CMat& E, const CMat& F, const CMat& D, CVec values, CMat vectors, bool real_system,
                   const std::string& subject, const EigenOptions& options) {
  const Eigen::Index m = values.size();
  for (Eigen::Index k = 0; k < m; ++k) {
    double nrm = vectors.col(k).norm();
    if (nrm > 0) vectors.col(k) /= nrm;
  }
  EigenResult r;
  r.modes.eigenvalues = std::move(values);
  r.modes.right = std::move(vectors);
  order_modes(r.modes);

  // A real D has conjugate pairs; make the members exact conjugates so printed pairs agree digit
  // for digit and the trace stays real.
  std::vector<bool> pair_second(static_cast<std::size_t>(m), false);
  if (real_system) {
    for (Eigen::Index k = 0; k + 1 < m; ++k) {
      cplx a = r.modes.eigenvalues(k), b = r.modes.eigenvalues(k + 1);
      if (a.imag() < 0 && std::abs(b - std::conj(a)) <= 1e-12 * std::abs(a)) {
        r.modes.eigenvalues(k + 1) = std::conj(a);
        r.modes.right.col(k + 1) = r.modes.right.col(k).conjugate();
        pair_second[static_cast<std::size_t>(k + 1)] = true;
        ++k;
      }
    }
  }
  r.trace = D.trace();

  // chi^T E psi = I  <=>  chi = E^-T (psi^-1)^T. A defective D gives a (nearly) singular psi:
  // then the pseudo-inverse still yields the partially diagonalized matrix the listing prints.
  const CMat& psi = r.modes.right;
  Eigen::FullPivLU<CMat> psi_lu(psi);
  const bool invertible = psi_lu.isInvertible();
  const double rcond = invertible ? psi_lu.rcond() : 0.0;  // Eigen's estimate is meaningless when singular
  r.condition = rcond > 0 ? 1.0 / rcond : std::numeric_limits<double>::infinity();
  CMat psi_inverse;
  if (invertible) {
    psi_inverse = psi_lu.inverse();
  } else {
    Eigen::CompleteOrthogonalDecomposition<CMat> cod(psi);
    psi_inverse = cod.pseudoInverse();
  }
  Eigen::FullPivLU<CMat> et_lu(E.transpose());
  if (!et_lu.isInvertible()) throw NumericalError(subject, "the E matrix of the eigenproblem is singular");
  r.modes.left = et_lu.solve(psi_inverse.transpose());
  for (Eigen::Index k = 0; k < m; ++k)
    if (pair_second[static_cast<std::size_t>(k)]) r.modes.left.col(k) = r.modes.left.col(k - 1).conjugate();

  // Orthogonality check on chi^T E D psi = chi^T F psi (E D = F). Each off-diagonal term is
  // measured against the eigenvalues it couples, so a nearly defective block (a free-free pair
  // split into +-1e-9 i by rounding) fails even when it is tiny beside the largest eigenvalue.
  r.diagonalized = r.modes.left.transpose() * (F * psi);
  double max_lambda = 0;
  for (Eigen::Index k = 0; k < m; ++k) max_lambda = std::max(max_lambda, std::abs(r.modes.eigenvalues(k)));
  const double floor = options.orthogonality_tolerance * max_lambda;
  double worst = 0;
  for (Eigen::Index i = 0; i < m; ++i)
    for (Eigen::Index j = 0; j < m; ++j) {
      if (i == j) continue;
      double a = std::abs(r.diagonalized(i, j));
      if (a == 0) continue;
      double scale = std::max({std::abs(r.modes.eigenvalues(i)), std::abs(r.modes.eigenvalues(j)), floor});
      worst = std::max(worst, scale > 0 ? a / scale : std::numeric_limits<double>::infinity());
    }
  r.off_diagonal = worst;
  r.diagonalizes = invertible && r.off_diagonal <= options.orthogonality_tolerance;
  if (r.condition > options.condition_warning)
    r.warnings.push_back("the eigenvector matrix is ill-conditioned (condition estimate " + sci(r.condition) +
                         "): the modes are nearly dependent");
  return r;
}

}  // namespace

std::vector<int> mode_order(const CVec& eigenvalues) {
  const int m = static_cast<int>(eigenvalues.size());
  std::vector<int> idx(static_cast<std::size_t>(m));
  std::iota(idx.begin(), idx.end(), 0);
  std::vector<double> mag(static_cast<std::size_t>(m));
  for (int k = 0; k < m; ++k) mag[static_cast<std::size_t>(k)] = std::abs(eigenvalues(k));
  std::stable_sort(idx.begin(), idx.end(), [&](int a, int b) { return mag[a] < mag[b]; });
  // Runs of magnitudes equal within rounding sort by imaginary, then real part.
  std::size_t start = 0;
  while (start < idx.size()) {
    std::size_t end = start + 1;
    double base = mag[static_cast<std::size_t>(idx[start])];
    while (end < idx.size() && mag[static_cast<std::size_t>(idx[end])] - base <=
                                   kTieTolerance * std::max(base, mag[static_cast<std::size_t>(idx[end])]))
      ++end;
    std::stable_sort(idx.begin() + static_cast<long>(start), idx.begin() + static_cast<long>(end), [&](int a, int b) {
      cplx la = eigenvalues(a), lb = eigenvalues(b);
      if (la.imag() != lb.imag()) return la.imag() < lb.imag();
      return la.real() < lb.real();
    });
    start = end;
  }
  // A conjugate pair of a complex (synthesised) D may differ in |lambda| by more than the tie
  // tolerance; keep its negative-imaginary member first all the same.
  for (std::size_t k = 0; k + 1 < idx.size(); ++k) {
    cplx a = eigenvalues(idx[k]), b = eigenvalues(idx[k + 1]);
    if (a.imag() > 0 && b.imag() < 0 && std::abs(a - std::conj(b)) <= kPairTolerance * std::abs(a)) {
      std::swap(idx[k], idx[k + 1]);
      ++k;
    }
  }
  return idx;
}

void order_modes(ModalBasis& modes) {
  std::vector<int> idx = mode_order(modes.eigenvalues);
  const Eigen::Index m = modes.eigenvalues.size();
  CVec values(m);
  CMat right(modes.right.rows(), modes.right.cols() == m ? m : 0);
  CMat left(modes.left.rows(), modes.left.cols() == m ? m : 0);
  for (Eigen::Index k = 0; k < m; ++k) {
    Eigen::Index from = idx[static_cast<std::size_t>(k)];
    values(k) = modes.eigenvalues(from);
    if (right.cols() == m) right.col(k) = modes.right.col(from);
    if (left.cols() == m) left.col(k) = modes.left.col(from);
  }
  modes.eigenvalues = std::move(values);
  if (right.cols() == m) modes.right = std::move(right);
  if (left.cols() == m) modes.left = std::move(left);
}

EigenResult solve_real(const Mat& E, const Mat& F, const std::string& subject, const EigenOptions& options) {
  check_pencil(E, F, subject);
  Eigen::FullPivLU<Mat> lu(E);
  if (!lu.isInvertible()) throw NumericalError(subject, "the E matrix of the eigenproblem is singular");
  Mat D = lu.solve(F);
  if (!D.allFinite()) throw NumericalError(subject, "the dynamic matrix E^-1 F is not finite");
  Eigen::EigenSolver<Mat> es(D, true);
  if (es.info() != Eigen::Success)
    throw NumericalError(subject, "the QR algorithm did not converge for the dynamic matrix");
  return finish(E.cast<cplx>(), F.cast<cplx>(), D.cast<cplx>(), es.eigenvalues(), es.eigenvectors(), true, subject,
                options);
}

EigenResult solve_complex(const CMat& E, const CMat& F, const std::string& subject, const EigenOptions& options) {
  check_pencil(E, F, subject);
  Eigen::FullPivLU<CMat> lu(E);
  if (!lu.isInvertible()) throw NumericalError(subject, "the E matrix of the eigenproblem is singular");
  CMat D = lu.solve(F);
  if (!D.allFinite()) throw NumericalError(subject, "the dynamic matrix E^-1 F is not finite");
  Eigen::ComplexEigenSolver<CMat> es(D, true);
  if (es.info() != Eigen::Success)
    throw NumericalError(subject, "the QR algorithm did not converge for the dynamic matrix");
  return finish(E, F, D, es.eigenvalues(), es.eigenvectors(), false, subject, options);
}

int largest_index(const CVec& v) {
  int best = -1;
  double best_mag = -1;
  for (Eigen::Index i = 0; i < v.size(); ++i) {
    double a = std::abs(v(i));
    if (a > best_mag) {
      best_mag = a;
      best = static_cast<int>(i);
    }
  }
  return best;
}

cplx scale_to_unit_max(CVec& v) {
  int k = largest_index(v);
  if (k < 0 || v(k) == cplx(0, 0)) return {1, 0};
  cplx factor = cplx(1, 0) / v(k);
  v *= factor;
  v(k) = cplx(1, 0);  // exactly, not 1 + rounding
  return factor;
}

std::vector<int> principal_indices(const CVec& v, int count) {
  // Picked one at a time like the 1976 scan: amplitudes equal within rounding (u14 = u16 tied by a
  // constraint) go to the higher coordinate number first, as Appendix C lists "10, 16, 14".
  constexpr double kAmplitudeTie = 1e-9;
  std::vector<int> out;
  std::vector<bool> taken(static_cast<std::size_t>(v.size()), false);
  const int wanted = count < 0 ? static_cast<int>(v.size()) : std::min(count, static_cast<int>(v.size()));
  for (int r = 0; r < wanted; ++r) {
    double top = -1;
    for (Eigen::Index i = 0; i < v.size(); ++i)
      if (!taken[static_cast<std::size_t>(i)]) top = std::max(top, std::abs(v(i)));
    int pick = -1;
    for (Eigen::Index i = 0; i < v.size(); ++i)
      if (!taken[static_cast<std::size_t>(i)] && std::abs(v(i)) >= top * (1 - kAmplitudeTie)) pick = static_cast<int>(i);
    taken[static_cast<std::size_t>(pick)] = true;
    out.push_back(pick);
  }
  return out;
}

}  // namespace dynalist::solve
