// Conjugate pairs of equal |lambda| from different subsystems (identical trucks, a train's
// wheelsets) must keep their own partners: pairing by value alone joined members of different
// pairs when their eigenvalues agreed to 1e-14, leaving a singular eigenvector matrix.
#include <gtest/gtest.h>

#include <cmath>

#include "dynalist/solve/eigen.hpp"

namespace dynalist::solve {
namespace {

// copies x copies block-diagonal state matrix of identical damped oscillators, each k perturbed by
// a relative 1e-14 * i and chained by a weak spring `link` (so the eigenvalues differ by rounding only).
Mat repeated_oscillators(int copies, double link) {
  const int n = copies;
  Mat k = Mat::Zero(n, n), c = Mat::Zero(n, n);
  for (int i = 0; i < n; ++i) {
    k(i, i) = 3.0e7 / 290.0 * (1.0 + 1e-14 * i);
    c(i, i) = 8.3e4 / 290.0;
    if (i + 1 < n) {
      k(i, i) += link;
      k(i + 1, i + 1) += link;
      k(i, i + 1) -= link;
      k(i + 1, i) -= link;
    }
  }
  Mat d = Mat::Zero(2 * n, 2 * n);
  d.topRightCorner(n, n).setIdentity();
  d.bottomLeftCorner(n, n) = -k;
  d.bottomRightCorner(n, n) = -c;
  return d;
}

void expect_true_pairs(const EigenResult& r, const Mat& d) {
  const CVec& lam = r.modes.eigenvalues;
  const CMat& psi = r.modes.right;
  ASSERT_EQ(lam.size(), d.rows());
  for (Eigen::Index k = 0; k < lam.size(); ++k) {
    const double res = (d.cast<cplx>() * psi.col(k) - lam(k) * psi.col(k)).norm() / (std::abs(lam(k)) * psi.col(k).norm());
    EXPECT_LT(res, 1e-9) << "column " << k << " is not an eigenvector of its eigenvalue";
    if (lam(k).imag() < 0) {
      ASSERT_LT(k + 1, lam.size());
      EXPECT_EQ(lam(k + 1), std::conj(lam(k)));
    }
  }
  const Mat e = Mat::Identity(d.rows(), d.cols());
  EXPECT_LT((r.modes.left.transpose() * e.cast<cplx>() * psi - CMat::Identity(d.rows(), d.cols())).norm(), 1e-6);
  EXPECT_TRUE(r.diagonalizes);
  EXPECT_LT(r.condition, 1e8);
  EXPECT_TRUE(r.warnings.empty());
}

TEST(EigenPairing, RepeatedPairsKeepTheirOwnPartnersOnBothBackends) {
  for (EigenBackend backend : {EigenBackend::eigen, EigenBackend::lapack})
    for (int copies : {2, 5, 20}) {
      SCOPED_TRACE("copies " + std::to_string(copies) + (backend == EigenBackend::eigen ? " eigen" : " lapack"));
      const Mat d = repeated_oscillators(copies, 1e-9);
      EigenOptions options;
      options.backend = backend;
      const EigenResult r = solve_real(Mat::Identity(d.rows(), d.cols()), d, "test", options);
      expect_true_pairs(r, d);
    }
}

}  // namespace
}  // namespace dynalist::solve
