// KLU wrapper against dense LU; singular matrices are NumericalErrors.
#include <gtest/gtest.h>

#include "dynalist/core/error.hpp"
#include "dynalist/solve/sparse_direct.hpp"

namespace dynalist::solve {
namespace {

CMat test_matrix(double w) {
  CMat a = CMat::Zero(6, 6);
  for (int i = 0; i < 6; ++i) {
    a(i, i) = cplx(4.0 + i, w * (i + 1));
    if (i + 1 < 6) a(i, i + 1) = cplx(-1.0, 0.2 * i);
    if (i >= 2) a(i, i - 2) = cplx(0.5, -w);
  }
  a(0, 5) = cplx(0.3, 0.0);  // non-symmetric, non-banded
  return a;
}

TEST(ComplexSparseLu, MatchesDenseLuAcrossRefactorisations) {
  ComplexSparseLu lu;
  CMat b(6, 2);
  for (int i = 0; i < 6; ++i) b(i, 0) = cplx(i + 1, -i), b(i, 1) = cplx(0.5, i * i);
  bool analysed = false;
  for (double w : {0.0, 1.0, 10.0}) {
    const CMat dense = test_matrix(w);
    CSpMat a = dense.sparseView(0.0, 0.0);
    // Keep the pattern fixed across w (w = 0 would drop entries otherwise).
    for (int i = 0; i < 6; ++i)
      for (int j = 0; j < 6; ++j)
        if (test_matrix(1.0)(i, j) != cplx(0, 0)) a.coeffRef(i, j) = dense(i, j);
    a.makeCompressed();
    if (!analysed) lu.analyze(a), analysed = true;
    lu.factor(a);
    const CMat x = lu.solve(b);
    const CMat truth = dense.fullPivLu().solve(b);
    EXPECT_LT((x - truth).norm() / truth.norm(), 1e-13) << "w = " << w;
    EXPECT_GT(lu.reciprocal_pivot_ratio(), 1e-3);
  }
}

TEST(ComplexSparseLu, SingularIsNumericalError) {
  CMat d = test_matrix(1.0);
  d.row(3).setZero();
  d(3, 3) = 0;
  CSpMat a = d.sparseView();
  a.makeCompressed();
  ComplexSparseLu lu("component 2.00");
  try {
    lu.factor(a);
    FAIL() << "no error";
  } catch (const NumericalError& e) {
    EXPECT_EQ(e.subject(), "component 2.00");
    EXPECT_NE(std::string(e.what()).find("singular"), std::string::npos);
  }
}

TEST(RealSparseLu, SolvesAndDetectsSingular) {
  Mat d(3, 3);
  d << 4, -1, 0, -1, 4, -1, 0, -2, 4;
  SpMat a = d.sparseView();
  a.makeCompressed();
  RealSparseLu lu;
  lu.factor(a);
  const Mat b = Mat::Identity(3, 3);
  EXPECT_LT((lu.solve(b) - d.inverse()).norm(), 1e-14);
  Mat s(2, 2);
  s << 1, 2, 2, 4;  // rank 1: pivots 1 and 0 (to rounding)
  SpMat sa = s.sparseView();
  sa.makeCompressed();
  EXPECT_THROW(lu.factor(sa), NumericalError);
}

}  // namespace
}  // namespace dynalist::solve
