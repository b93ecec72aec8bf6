// The windowed Schur reordering against LAPACK's trsen on random real and complex Schur forms:
// the selected eigenvalues end on top, Q stays orthogonal (unitary), Q T Q^H is still the matrix,
// and the leading invariant subspace is trsen's.
#include "../../../src/solve/schur_reorder.hpp"

#include <gtest/gtest.h>

#include <complex>
#define lapack_complex_float std::complex<float>
#define lapack_complex_double std::complex<double>
#include <lapacke.h>

#include <Eigen/SVD>
#include <algorithm>
#include <random>
#include <type_traits>
#include <vector>

#include "support/build_kind.hpp"

namespace dynalist::solve::detail {
namespace {

using Index = Eigen::Index;

template <class MatT>
struct Schur {
  MatT a, t, q;
};

// A random matrix and its Schur form by gees (a real one has many 2 x 2 blocks).
Schur<Mat> random_schur(Index n, std::mt19937& gen, const Mat*) {
  std::normal_distribution<double> g;
  Schur<Mat> s{Mat::NullaryExpr(n, n, [&] { return g(gen); }), Mat(), Mat(n, n)};
  s.t = s.a;
  Vec wr(n), wi(n);
  lapack_int sdim = 0;
  const lapack_int info =
      LAPACKE_dgees(LAPACK_COL_MAJOR, 'V', 'N', nullptr, static_cast<lapack_int>(n), s.t.data(),
                    static_cast<lapack_int>(n), &sdim, wr.data(), wi.data(), s.q.data(), static_cast<lapack_int>(n));
  EXPECT_EQ(info, 0);
  return s;
}
Schur<CMat> random_schur(Index n, std::mt19937& gen, const CMat*) {
  std::normal_distribution<double> g;
  Schur<CMat> s{CMat::NullaryExpr(n, n, [&] { return cplx(g(gen), g(gen)); }), CMat(), CMat(n, n)};
  s.t = s.a;
  CVec w(n);
  lapack_int sdim = 0;
  const lapack_int info =
      LAPACKE_zgees(LAPACK_COL_MAJOR, 'V', 'N', nullptr, static_cast<lapack_int>(n), s.t.data(),
                    static_cast<lapack_int>(n), &sdim, w.data(), s.q.data(), static_cast<lapack_int>(n));
  EXPECT_EQ(info, 0);
  return s;
}

// trsen's reordering (job 'N'), the reference. Returns the number of selected rows.
lapack_int trsen(const std::vector<char>& select, Mat& t, Mat& q) {
  const auto n = static_cast<lapack_int>(t.rows());
  std::vector<lapack_logical> sel(select.begin(), select.end());
  Vec wr(n), wi(n), work(n);
  std::vector<lapack_int> iwork(1);
  lapack_int m = 0;
  double s = 0, sep = 0;
  EXPECT_EQ(LAPACKE_dtrsen_work(LAPACK_COL_MAJOR, 'N', 'V', sel.data(), n, t.data(), n, q.data(), n, wr.data(),
                                wi.data(), &m, &s, &sep, work.data(), n, iwork.data(), 1),
            0);
  return m;
}
lapack_int trsen(const std::vector<char>& select, CMat& t, CMat& q) {
  const auto n = static_cast<lapack_int>(t.rows());
  std::vector<lapack_logical> sel(select.begin(), select.end());
  CVec w(n);
  lapack_int m = 0;
  double s = 0, sep = 0;
  EXPECT_EQ(LAPACKE_ztrsen(LAPACK_COL_MAJOR, 'N', 'V', sel.data(), n, t.data(), n, q.data(), n, w.data(), &m, &s, &sep),
            0);
  return m;
}

// T's eigenvalues in its diagonal order (a 2 x 2 block in LAPACK's standard form: a -+ i sqrt(|b c|)).
CVec diagonal_eigenvalues(const Mat& t) {
  const Index n = t.rows();
  CVec w(n);
  for (Index k = 0; k < n; ++k) {
    if (k + 1 < n && t(k + 1, k) != 0.0) {
      const double im = std::sqrt(std::abs(t(k, k + 1))) * std::sqrt(std::abs(t(k + 1, k)));
      w(k) = cplx(t(k, k), im);
      w(k + 1) = cplx(t(k + 1, k + 1), -im);
      ++k;
    } else {
      w(k) = t(k, k);
    }
  }
  return w;
}
CVec diagonal_eigenvalues(const CMat& t) { return t.diagonal(); }

// Largest |T(i, j)| below the (sub)diagonal that a Schur form must hold zero.
template <class MatT>
double below_the_form(const MatT& t) {
  double worst = 0;
  for (Index j = 0; j < t.cols(); ++j)
    for (Index i = j + (std::is_same_v<MatT, Mat> ? 2 : 1); i < t.rows(); ++i)
      worst = std::max(worst, std::abs(t(i, j)));
  if constexpr (std::is_same_v<MatT, Mat>)
    for (Index k = 0; k + 2 < t.rows(); ++k)  // no two consecutive subdiagonal entries
      if (t(k + 1, k) != 0.0 && t(k + 2, k + 1) != 0.0) worst = INFINITY;
  return worst;
}

// The selection patterns: spread over the diagonal, bunched at the bottom, at the top, the whole.
std::vector<std::vector<char>> selections(Index n, std::mt19937& gen) {
  std::vector<std::vector<char>> out;
  std::bernoulli_distribution pick(0.3);
  std::vector<char> spread(static_cast<std::size_t>(n));
  for (char& c : spread) c = pick(gen) ? 1 : 0;
  out.push_back(spread);
  std::vector<char> bottom(static_cast<std::size_t>(n), 0);
  std::fill(bottom.end() - n / 3, bottom.end(), char{1});
  out.push_back(bottom);
  std::vector<char> ends(static_cast<std::size_t>(n), 0);
  std::fill(ends.begin(), ends.begin() + 3, char{1});
  std::fill(ends.end() - 4, ends.end(), char{1});
  out.push_back(ends);
  out.emplace_back(static_cast<std::size_t>(n), char{1});
  return out;
}

template <class MatT>
void check_against_trsen(Index n, unsigned seed) {
  std::mt19937 gen(seed);
  const Schur<MatT> s = random_schur(n, gen, static_cast<const MatT*>(nullptr));
  const CVec before = diagonal_eigenvalues(s.t);
  const double a_norm = s.a.norm();
  // Windows far smaller than the selection (a 2 x 2 block must not be split at their edges),
  // and the defaults.
  const std::vector<SchurReorderOptions> windows{{2, 4}, {3, 7}, {5, 11}, {}};
  for (const std::vector<char>& select : selections(n, gen)) {
    MatT t_ref = s.t, q_ref = s.q;
    const lapack_int m = trsen(select, t_ref, q_ref);
    const CVec w_ref = diagonal_eigenvalues(t_ref);
    // The rows that move to the top: a 2 x 2 block's both rows when either is selected.
    std::vector<char> chosen = select;
    for (Index k = 0; k + 1 < n; ++k)
      if (std::abs(s.t(k + 1, k)) != 0.0) chosen[k] = chosen[k + 1] = (select[k] || select[k + 1]) ? 1 : 0;
    for (const SchurReorderOptions& options : windows) {
      SCOPED_TRACE(::testing::Message() << "n " << n << ", window " << options.window << ", batch " << options.batch
                                        << ", selected " << m);
      MatT t = s.t, q = s.q;
      const SchurReorderResult r = reorder_schur(select, t, q, options);
      ASSERT_TRUE(r.complete);
      ASSERT_EQ(r.selected, m);
      EXPECT_EQ(below_the_form(t), 0.0);
      EXPECT_LT((q.adjoint() * q - MatT::Identity(n, n)).norm(), 1e-12);
      EXPECT_LT((q * t * q.adjoint() - s.a).norm() / a_norm, 1e-12);
      // The same eigenvalues in the same order as trsen's, and where `from` says they came from.
      const CVec w = diagonal_eigenvalues(t);
      const double w_scale = before.cwiseAbs().maxCoeff();
      EXPECT_LT((w - w_ref).cwiseAbs().maxCoeff() / w_scale, 1e-10);
      ASSERT_EQ(r.from.size(), static_cast<std::size_t>(n));
      for (Index i = 0; i < n; ++i) {
        EXPECT_LT(std::abs(w(i) - before(r.from[static_cast<std::size_t>(i)])) / w_scale, 1e-10) << "row " << i;
        EXPECT_EQ(i < m, chosen[static_cast<std::size_t>(r.from[static_cast<std::size_t>(i)])] != 0) << "row " << i;
      }
      // The leading invariant subspace is trsen's: the sine of the largest principal angle between
      // the two m-column bases.
      if (m > 0 && m < n) {
        const double sine =
            Eigen::JacobiSVD<MatT>(q_ref.rightCols(n - m).adjoint() * q.leftCols(m)).singularValues()(0);
        EXPECT_LT(sine, 1e-9);
      }
    }
  }
}

Index size() { return testing::kSanitizedBuild ? 24 : 64; }

TEST(SchurReorder, RealSchurFormAgreesWithTrsen) {
  for (unsigned seed : {1u, 2u, 3u}) check_against_trsen<Mat>(size(), seed);
}

TEST(SchurReorder, ComplexSchurFormAgreesWithTrsen) {
  for (unsigned seed : {4u, 5u}) check_against_trsen<CMat>(size(), seed);
}

TEST(SchurReorder, NothingSelectedLeavesTheFormAlone) {
  std::mt19937 gen(6);
  const Schur<Mat> s = random_schur(20, gen, static_cast<const Mat*>(nullptr));
  Mat t = s.t, q = s.q;
  const SchurReorderResult r = reorder_schur(std::vector<char>(20, 0), t, q, {3, 7});
  EXPECT_TRUE(r.complete);
  EXPECT_EQ(r.selected, 0);
  EXPECT_EQ(t, s.t);
  EXPECT_EQ(q, s.q);
}

}  // namespace
}  // namespace dynalist::solve::detail
