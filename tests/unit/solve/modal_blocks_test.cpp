// Near-defective clusters kept as blocks: found where the eigenvalue condition
// numbers say the modal sum cancels, and the blocked modal response equals the
// exact resolvent where the plain modal sum of the same modes does not.
#include "dynalist/solve/modal_blocks.hpp"

#include <gtest/gtest.h>

#include <Eigen/LU>
#include <numbers>
#include <random>

#include "dynalist/solve/eigen.hpp"
#include "dynalist/solve/response.hpp"

namespace dynalist::solve {
namespace {

constexpr double kTwoPi = 2 * std::numbers::pi;

// D = S J S^-1 with J = diag(J1, J2, well-separated values), J1 = [l 1; d l]
// (eigenvalues l -+ sqrt(d): nearly defective for small d), and J2 the same
// around l2.
struct NearDefective {
  CMat e, f, s;
  explicit NearDefective(double d) {
    const int n = 8;
    CMat j = CMat::Zero(n, n);
    const cplx l1(-0.5, 20.0), l2(-1.0, -40.0);
    j(0, 0) = j(1, 1) = l1;
    j(0, 1) = 1.0;
    j(1, 0) = d;
    j(2, 2) = j(3, 3) = l2;
    j(2, 3) = 2.0;
    j(3, 2) = d;
    const cplx others[4] = {{-2, 5}, {-3, -60}, {-0.1, 90}, {-8, 0}};
    for (int k = 0; k < 4; ++k) j(4 + k, 4 + k) = others[k];
    std::mt19937 gen(7);
    std::uniform_real_distribution<double> u(-1, 1);
    s = CMat::Identity(n, n);
    for (int r = 0; r < n; ++r)
      for (int c = 0; c < n; ++c) s(r, c) += 0.3 * cplx(u(gen), u(gen));
    f = s * j * s.inverse();
    e = CMat::Identity(n, n);
    for (int k = 0; k < n; ++k) e(k, k) = 1.0 + 0.25 * k;  // E need not be I: D = E^-1 F
    f = e * f;
  }
};

// A real system with the same clusters and their mirror images: D = [[Re Dc, -Im Dc], [Im Dc, Re Dc]]
// has the eigenvalues of Dc and of conj(Dc). Its real Schur form keeps each cluster with its mirror.
struct RealNearDefective {
  CMat e, f;
  explicit RealNearDefective(double d) {
    const NearDefective c(d);
    const CMat dc = c.e.inverse() * c.f;
    const Eigen::Index n = dc.rows();
    Mat r(2 * n, 2 * n);
    r << dc.real(), -dc.imag(), dc.imag(), dc.real();
    Mat mass = Mat::Identity(2 * n, 2 * n);
    for (Eigen::Index k = 0; k < 2 * n; ++k) mass(k, k) = 1.0 + 0.125 * static_cast<double>(k);
    e = mass.cast<cplx>();
    f = (mass * r).cast<cplx>();
  }
};

template <class Sys>
ModalData modal_data(const Sys& sys, const EigenResult& r, bool with_blocks, std::vector<std::string>& warnings) {
  const auto n = sys.e.rows();
  ModalData md;
  md.system = true;
  md.nu = static_cast<int>(n);
  md.eigenvalues = r.modes.eigenvalues;
  md.u_vectors = r.modes.right;                    // to_u = I
  md.force_projection = r.modes.left.transpose();  // chi^T E psi = I, force_to_state = I
  if (with_blocks)
    md.blocks = near_defective_blocks(sys.e, sys.f, r, CMat::Identity(n, n), CMat::Identity(n, n), warnings);
  return md;
}

// Largest error of the modal response against (iW E - F)^-1 g over 60
// frequencies through both near-defective pairs, relative to the largest
// response.
template <class Sys>
double modal_error(const Sys& sys, const ModalData& md) {
  const auto n = sys.e.rows();
  ResponseRequest rq;
  for (int k = 0; k < static_cast<int>(n); ++k) rq.look.push_back(k);
  rq.forces.u = {0, 3, 5};
  rq.forces.forc0 = Vec(3);
  rq.forces.forc0 << 1.0, -0.5, 2.0;
  rq.omin = 0.5;
  rq.omax = 20.0;
  rq.nfreq = 60;
  const ResponseResult res = compute_response(md, rq);
  double worst = 0, peak = 0;
  for (Eigen::Index k = 0; k < res.frequency[0].freq_hz.size(); ++k) {
    const double w = kTwoPi * res.frequency[0].freq_hz(k);
    CVec g = CVec::Zero(n);
    g(0) = 1.0, g(3) = -0.5, g(5) = 2.0;
    const CVec exact = (cplx(0, w) * sys.e - sys.f).partialPivLu().solve(g);
    for (int i = 0; i < n; ++i) {
      peak = std::max(peak, std::abs(exact(i)));
      worst = std::max(worst, std::abs(res.frequency[static_cast<std::size_t>(i)].response(k) - exact(i)));
    }
  }
  return worst / peak;
}

TEST(ModalBlocks, ConditionNumbersAreOneForANormalMatrix) {
  Mat a = Mat::Random(6, 6);
  const Mat sym = a + a.transpose();
  const EigenResult r = solve_real(Mat::Identity(6, 6), sym, "test");
  const Vec kappa = eigenvalue_conditions(CMat::Identity(6, 6), r.modes);
  for (Eigen::Index k = 0; k < kappa.size(); ++k) EXPECT_NEAR(kappa(k), 1.0, 1e-10);
}

TEST(ModalBlocks, NearDefectivePairsBecomeBlocksWithTheirEigenvalueSums) {
  const NearDefective sys(1e-14);  // pairs 1e-7 apart: condition numbers ~1e7
  const EigenResult r = solve_complex(sys.e, sys.f, "test");
  const Vec kappa = eigenvalue_conditions(sys.e, r.modes);
  EXPECT_GT(kappa.maxCoeff(), 1e6);
  std::vector<std::string> warnings;
  const auto blocks =
      near_defective_blocks(sys.e, sys.f, r, CMat::Identity(8, 8), CMat::Identity(8, 8), warnings);
  EXPECT_TRUE(warnings.empty());
  ASSERT_EQ(blocks.size(), 2u);
  std::vector<char> seen(8, 0);
  for (const ModalBlock& b : blocks) {
    ASSERT_EQ(b.modes.size(), 2u);
    cplx sum(0, 0);
    for (int k : b.modes) {
      sum += r.modes.eigenvalues(k);
      EXPECT_FALSE(seen[static_cast<std::size_t>(k)]);
      seen[static_cast<std::size_t>(k)] = 1;
      EXPECT_GT(kappa(k), 1e5);
    }
    EXPECT_LT(std::abs(b.matrix.trace() - sum), 1e-10 * std::abs(sum));
    EXPECT_GT(b.condition, 1e6);
    // Basis and projection are biorthonormal: Y = L E^-1 with L U = I.
    EXPECT_LT((b.projection * sys.e * b.u_basis - CMat::Identity(2, 2)).norm(), 1e-10);
  }
}

TEST(ModalBlocks, WellSeparatedModesNeedNoBlock) {
  const NearDefective sys(1.0);  // pairs 2 apart
  const EigenResult r = solve_complex(sys.e, sys.f, "test");
  std::vector<std::string> warnings;
  EXPECT_TRUE(
      near_defective_blocks(sys.e, sys.f, r, CMat::Identity(8, 8), CMat::Identity(8, 8), warnings).empty());
}

TEST(ModalBlocks, BlockedModalResponseEqualsTheResolventWhereThePlainSumDoesNot) {
  for (double d : {1e-14, 1e-18, 0.0}) {  // near-defective, closer, exactly defective (a Jordan block)
    const NearDefective sys(d);
    // automatic: n = 8 starts on the Eigen path, whose left vectors (rows of
    // psi^-1) carry cond(psi) * eps into every mode, and is redone by LAPACK
    // for that reason.
    for (EigenBackend backend : {EigenBackend::automatic, EigenBackend::lapack}) {
      EigenOptions o;
      o.backend = backend;
      const EigenResult r = solve_complex(sys.e, sys.f, "test", o);
      EXPECT_EQ(r.used, EigenBackend::lapack);
      std::vector<std::string> warnings;
      const double plain = modal_error(sys, modal_data(sys, r, false, warnings));
      const double blocked = modal_error(sys, modal_data(sys, r, true, warnings));
      EXPECT_TRUE(warnings.empty()) << d;
      EXPECT_GT(plain, 1e-9) << d;  // the cancellation the blocks remove
      EXPECT_LT(blocked, 1e-12) << d << " (plain sum: " << plain << ") " << backend_name(r.used);
    }
  }
}

TEST(ModalBlocks, RealSystemKeepsEachClusterWithItsMirrorInOneRealBlock) {
  const RealNearDefective sys(1e-14);
  const EigenResult r = solve_real(sys.e.real(), sys.f.real(), "test");
  EXPECT_EQ(r.used, EigenBackend::lapack);  // cond(psi) above 1e6: the Eigen path's left vectors would not do
  std::vector<std::string> warnings;
  const ModalData md = modal_data(sys, r, true, warnings);
  EXPECT_TRUE(warnings.empty()) << warnings.front();
  ASSERT_EQ(md.blocks.size(), 2u);
  for (const ModalBlock& b : md.blocks) {
    ASSERT_EQ(b.modes.size(), 4u);  // a pair of near-defective values and their conjugates
    cplx sum(0, 0);
    for (int k : b.modes) sum += r.modes.eigenvalues(k);
    EXPECT_LT(std::abs(sum.imag()), 1e-9 * std::abs(sum));
    EXPECT_EQ(b.matrix.imag().norm(), 0.0);  // a block of the real Schur form
    EXPECT_LT((b.projection * sys.e * b.u_basis - CMat::Identity(4, 4)).norm(), 1e-10);
  }
  std::vector<std::string> unused;
  const double plain = modal_error(sys, modal_data(sys, r, false, unused));
  const double blocked = modal_error(sys, md);
  EXPECT_GT(plain, 1e-9);
  EXPECT_LT(blocked, 1e-12) << "plain sum: " << plain;
}

// A block need not be quasi-triangular: an M.D.F. may hold any basis of the cluster's subspace.
// The same blocks under a random change of basis (B' = S^-1 B S, u-basis U S, projection S^-1 P),
// whose matrices are full and take the LU solve instead of back substitution, give the same
// response, both equal to the resolvent.
TEST(ModalBlocks, AFullBlockMatrixGivesTheResponseOfItsSchurBlock) {
  const RealNearDefective sys(1e-14);
  const EigenResult r = solve_real(sys.e.real(), sys.f.real(), "test");
  std::vector<std::string> warnings;
  const ModalData schur = modal_data(sys, r, true, warnings);
  ASSERT_EQ(schur.blocks.size(), 2u);
  ModalData full = schur;
  std::mt19937 gen(5);
  std::uniform_real_distribution<double> u(-1, 1);
  for (ModalBlock& b : full.blocks) {
    const Eigen::Index m = b.matrix.rows();
    CMat s = CMat::Identity(m, m);
    for (Eigen::Index i = 0; i < m; ++i)
      for (Eigen::Index j = 0; j < m; ++j) s(i, j) += 0.5 * cplx(u(gen), u(gen));
    const Eigen::PartialPivLU<CMat> lu(s);
    b.matrix = lu.solve(b.matrix * s);
    b.u_basis = b.u_basis * s;
    b.projection = lu.solve(b.projection);
    EXPECT_GT(b.matrix.bottomLeftCorner(m - 2, m - 2).norm(), 1e-3);  // full, not quasi-triangular
  }
  EXPECT_LT(modal_error(sys, schur), 1e-12);
  EXPECT_LT(modal_error(sys, full), 1e-12);
}

// The eigen solve's condition numbers (from E^T chi before its last solve, O(n^2)) against the
// direct product of eigenvalue_conditions, for each backend and a near-defective case.
TEST(ModalBlocks, SolveConditionNumbersEqualTheDirectProduct) {
  const NearDefective complex_sys(1e-14);
  const RealNearDefective real_sys(1e-14);
  Mat a = Mat::Random(12, 12);
  const Mat mass = Mat(Vec::LinSpaced(12, 1.0, 4.0).asDiagonal());
  std::vector<std::pair<EigenResult, CMat>> cases;
  cases.emplace_back(solve_complex(complex_sys.e, complex_sys.f, "test"), complex_sys.e);
  cases.emplace_back(solve_real(real_sys.e.real(), real_sys.f.real(), "test"), real_sys.e);
  for (EigenBackend backend : {EigenBackend::eigen, EigenBackend::lapack}) {
    EigenOptions o;
    o.backend = backend;
    cases.emplace_back(solve_real(mass, a, "test", o), mass.cast<cplx>());
  }
  for (const auto& [r, e] : cases) {
    const Vec direct = eigenvalue_conditions(e, r.modes);
    ASSERT_EQ(r.conditions.size(), direct.size());
    for (Eigen::Index k = 0; k < direct.size(); ++k)
      EXPECT_NEAR(r.conditions(k), direct(k), 1e-6 * direct(k)) << "mode " << k + 1;
  }
}

// The LAPACK backend's kept Schur form: Q orthogonal, T quasi-upper-triangular with the solve's
// eigenvalues, B Q T Q^T B^-1 = E^-1 F, and its E^-T solve undoes E^T.
TEST(ModalBlocks, KeptSchurFormReproducesTheDynamicMatrix) {
  const int n = 40;
  std::mt19937 gen(11);
  std::uniform_real_distribution<double> u(-1, 1);
  Mat e = Mat::Identity(n, n), f(n, n);
  for (int r = 0; r < n; ++r)
    for (int c = 0; c < n; ++c) f(r, c) = u(gen) * std::pow(10.0, (r - c) / 10.0);  // badly scaled: dgebal scales
  for (int r = n / 2; r < n; ++r)
    for (int c = n / 2; c < n; ++c) e(r, c) = (r == c ? 3.0 : 0.1 * u(gen));
  EigenOptions o;
  o.backend = EigenBackend::lapack;
  o.keep_schur = true;
  const EigenResult r = solve_real(e, f, "test", o);
  ASSERT_TRUE(r.schur);
  const RealSchurForm& s = *r.schur;
  EXPECT_EQ(s.identity_rows, n / 2);
  EXPECT_LT((s.q.transpose() * s.q - Mat::Identity(n, n)).norm(), 1e-12);
  for (int c = 0; c < n; ++c)
    for (int row = c + 2; row < n; ++row) EXPECT_EQ(s.t(row, c), 0.0);
  Mat x = s.q * s.t * s.q.transpose();
  Mat xt = x.transpose();
  s.balance_left(xt);  // B^-T X^T
  Mat d = xt.transpose();
  s.balance_right(d);  // B X B^-1
  const Mat exact = e.partialPivLu().solve(f);
  EXPECT_LT((d - exact).norm(), 1e-11 * exact.norm());
  Mat probe = Mat::Random(n, 3);
  Mat solved = probe;
  s.solve_e_transposed(solved);
  EXPECT_LT((e.transpose() * solved - probe).norm(), 1e-12 * probe.norm());
  for (Eigen::Index k = 0; k < r.modes.eigenvalues.size(); ++k)
    EXPECT_LT((s.eigenvalues.array() - r.modes.eigenvalues(k)).abs().minCoeff(), 1e-12 * exact.norm());
}

// The modes of `sys` with the solve's Schur form kept, as Segment 3 asks for them.
EigenResult with_schur(const RealNearDefective& sys) {
  EigenOptions o;
  o.keep_schur = true;
  return solve_real(sys.e.real(), sys.f.real(), "test", o);
}

// Without a kept Schur form (an Eigen solve) the blocks take the same steps on their own.
TEST(ModalBlocks, BlocksWithoutAKeptSchurFormAgree) {
  const RealNearDefective sys(1e-14);
  const EigenResult kept = with_schur(sys);
  ASSERT_TRUE(kept.schur);
  EigenResult own = kept;
  own.schur.reset();
  std::vector<std::string> warnings;
  const ModalData a = modal_data(sys, kept, true, warnings), b = modal_data(sys, own, true, warnings);
  EXPECT_TRUE(warnings.empty());
  ASSERT_EQ(a.blocks.size(), b.blocks.size());
  for (std::size_t k = 0; k < a.blocks.size(); ++k) {
    EXPECT_EQ(a.blocks[k].modes, b.blocks[k].modes);
    EXPECT_LT(std::abs(a.blocks[k].matrix.trace() - b.blocks[k].matrix.trace()), 1e-12 * a.blocks[k].matrix.norm());
  }
  EXPECT_LT(modal_error(sys, b), 1e-12);
}

// Taking the eigen solve's Schur form reorders it in place: the same blocks, bit for bit, as from
// a copy, and the result no longer holds the form; a form still held elsewhere is copied, not changed.
TEST(ModalBlocks, TakingTheSchurFormGivesTheSameBlocks) {
  const RealNearDefective sys(1e-14);
  const EigenResult kept = with_schur(sys);
  ASSERT_TRUE(kept.schur);
  const Mat e = sys.e.real(), f = sys.f.real(), id = Mat::Identity(8, 8);
  std::vector<std::string> warnings;
  const std::vector<ModalBlock> copied = near_defective_blocks(e, f, kept, id, id, warnings);
  ASSERT_FALSE(copied.empty());
  const Mat t_before = kept.schur->t;
  EigenResult shared = kept;  // the form is held by `kept` too: copied
  const std::vector<ModalBlock> from_shared = take_near_defective_blocks(e, f, shared, id, id, warnings);
  EXPECT_FALSE(shared.schur);
  EXPECT_EQ(kept.schur->t, t_before);
  EigenResult alone = with_schur(sys);  // the only holder: reordered in place
  const std::vector<ModalBlock> in_place = take_near_defective_blocks(e, f, alone, id, id, warnings);
  EXPECT_FALSE(alone.schur);
  EXPECT_TRUE(warnings.empty());
  for (const auto* taken : {&from_shared, &in_place}) {
    ASSERT_EQ(taken->size(), copied.size());
    for (std::size_t k = 0; k < copied.size(); ++k) {
      EXPECT_EQ((*taken)[k].modes, copied[k].modes);
      EXPECT_EQ((*taken)[k].matrix, copied[k].matrix);
      EXPECT_EQ((*taken)[k].u_basis, copied[k].u_basis);
      EXPECT_EQ((*taken)[k].projection, copied[k].projection);
    }
  }
}

// The sum over a result's blocks of V (iW - T11)^-1 Z at frequency w (to_u = force_to_state = I).
CMat blocks_resolvent(const std::vector<ModalBlock>& blocks, Eigen::Index n, double w) {
  CMat sum = CMat::Zero(n, n);
  for (const ModalBlock& b : blocks) {
    const Eigen::Index m = b.matrix.rows();
    const CMat inner = (cplx(0, w) * CMat::Identity(m, m) - b.matrix).partialPivLu().solve(b.projection);
    sum += b.u_basis * inner;
  }
  return sum;
}

// A system as large as the long trains' (the blocks then solve with a sparse LU of E^T, not the
// eigen solve's dense factors) gives the blocks of the same clusters alone: the real near-defective
// system beside well-separated modes with a coupled (tridiagonal) mass, D block-diagonal, so that
// the blocks' resolvent is the small system's in its rows and columns and zero elsewhere.
TEST(ModalBlocks, ALargeSystemHasTheBlocksOfItsClustersAlone) {
  const RealNearDefective small(1e-14);
  const Eigen::Index k = small.e.rows(), n = 208;
  Mat e = Mat::Zero(n, n), d = Mat::Zero(n, n);
  e.topLeftCorner(k, k) = small.e.real();
  d.topLeftCorner(k, k) = Mat(small.e.real()).partialPivLu().solve(Mat(small.f.real()));
  for (Eigen::Index i = k; i < n; ++i) {
    e(i, i) = 2.0;
    if (i + 1 < n) e(i, i + 1) = e(i + 1, i) = 0.5;
    d(i, i) = -(3.0 + static_cast<double>(i));
  }
  const Mat f = e * d;
  EigenOptions o;
  o.keep_schur = true;
  const EigenResult big = solve_real(e, f, "test", o);
  const EigenResult alone = with_schur(small);
  std::vector<std::string> warnings;
  const std::vector<ModalBlock> big_blocks =
      near_defective_blocks(e, f, big, Mat::Identity(n, n), Mat::Identity(n, n), warnings);
  const Mat small_e = small.e.real(), small_f = small.f.real(), id = Mat::Identity(k, k);
  const std::vector<ModalBlock> small_blocks = near_defective_blocks(small_e, small_f, alone, id, id, warnings);
  EXPECT_TRUE(warnings.empty());
  ASSERT_FALSE(small_blocks.empty());
  ASSERT_EQ(big_blocks.size(), small_blocks.size());
  for (std::size_t b = 0; b < big_blocks.size(); ++b)
    EXPECT_EQ(big_blocks[b].modes.size(), small_blocks[b].modes.size());
  for (double w : {19.0, 20.0, 41.0}) {
    const CMat r_big = blocks_resolvent(big_blocks, n, w), r_small = blocks_resolvent(small_blocks, k, w);
    const double scale = r_small.norm();
    EXPECT_LT((r_big.topLeftCorner(k, k) - r_small).norm(), 1e-9 * scale) << w;
    EXPECT_LT(r_big.rightCols(n - k).norm() + r_big.bottomRows(n - k).norm(), 1e-9 * scale) << w;
  }
}

// A block must reproduce its cluster: eigenvalues that do not belong to F (a basis from another
// model) fail the trace check, and the cluster is reported and left as separate modes (W-024).
TEST(ModalBlocks, UnseparableClusterIsReportedAndLeftAsModes) {
  const NearDefective sys(1e-14);
  EigenResult r = solve_complex(sys.e, sys.f, "test");
  const Vec kappa = eigenvalue_conditions(sys.e, r.modes);
  for (Eigen::Index k = 0; k < kappa.size(); ++k)
    if (kappa(k) > 1e5) r.modes.eigenvalues(k) += cplx(1e-3, 0);
  std::vector<std::string> warnings;
  EXPECT_TRUE(
      near_defective_blocks(sys.e, sys.f, r, CMat::Identity(8, 8), CMat::Identity(8, 8), warnings).empty());
  ASSERT_EQ(warnings.size(), 2u);
  EXPECT_EQ(warnings[0].rfind("modes ", 0), 0u) << warnings[0];
  EXPECT_NE(warnings[0].find("are nearly defective (eigenvalue condition "), std::string::npos) << warnings[0];
  EXPECT_NE(warnings[0].find("the modal response keeps their separate terms"), std::string::npos) << warnings[0];
}

}  // namespace
}  // namespace dynalist::solve
