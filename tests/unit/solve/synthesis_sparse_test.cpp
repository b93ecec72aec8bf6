// The sparse assembly (assemble_sparse) against the dense synthesis' assembled block and the
// constraint itself (G PHI beta = 0), a sparse G against a dense one, and the large-NROWG rank
// test by sparse LU.
#include <gtest/gtest.h>

#include "dynalist/core/error.hpp"
#include "dynalist/solve/synthesis.hpp"
#include "sp1_models.hpp"

namespace dynalist::solve {
namespace {

using namespace sp1;

double max_abs(const Mat& m) { return m.size() ? m.cwiseAbs().maxCoeff() : 0.0; }

// SP1 (truck without modes) and SP3's truck (NCON = 2 with all its component modes).
std::vector<std::vector<ComponentData>> sample_cdfs() {
  return {{without_modes(carbody()), without_modes(truck(8))}, {without_modes(carbody()), with_all_modes(truck(2))}};
}

TEST(SparseAssembly, EqualsTheDenseSynthesisBlockAndSatisfiesTheConstraints) {
  for (const auto& cdf : sample_cdfs()) {
    const SynthesisInput in = sp1_syn();
    const ModalData dense = synthesize(cdf, in).assembled;
    const ModalData sparse = assemble_sparse(cdf, in);
    EXPECT_EQ(max_abs(Mat(dense.phi - sparse.phi)), 0.0);
    EXPECT_EQ(max_abs(Mat(dense.mass - sparse.mass)), 0.0);
    EXPECT_EQ(max_abs(Mat(dense.damping - sparse.damping)), 0.0);
    EXPECT_EQ(max_abs(Mat(dense.stiffness - sparse.stiffness)), 0.0);
    EXPECT_LT(max_abs(Mat(dense.beta - sparse.beta)), 1e-14);
    ASSERT_EQ(sparse.beta.rows(), 20);
    ASSERT_EQ(sparse.beta.cols(), 16);
    // Independent truth: every column of beta satisfies G PHI p = 0, identity on the independent rows.
    EXPECT_LT(max_abs(in.g * Mat(sparse.phi) * Mat(sparse.beta)), 1e-14);
    const Mat b(sparse.beta);
    int col = 0;
    for (int p = 0; p < 20; ++p) {
      if (std::find(in.kdep.begin(), in.kdep.end(), p) != in.kdep.end()) continue;
      Vec e = Vec::Zero(16);
      e(col++) = 1.0;
      EXPECT_EQ((b.row(p).transpose() - e).cwiseAbs().maxCoeff(), 0.0) << "p" << p + 1;
    }
    EXPECT_EQ(sparse.component_names, (std::vector<double>{2.0, 1.0, 2.0}));
  }
}

TEST(SparseAssembly, ReducedMatricesAreBetaTransposeTimesMatrixTimesBeta) {
  const auto cdf = sample_cdfs().front();
  const ModalData md = assemble_sparse(cdf, sp1_syn());
  const ReducedSystem r = reduce(md);
  const Mat b(md.beta);
  EXPECT_LT(max_abs(Mat(r.stiffness) - b.transpose() * Mat(md.stiffness) * b), 1e-9 * max_abs(Mat(md.stiffness)));
  EXPECT_LT(max_abs(Mat(r.damping) - b.transpose() * Mat(md.damping) * b), 1e-9 * max_abs(Mat(md.damping)));
  EXPECT_LT(max_abs(Mat(r.mass) - b.transpose() * Mat(md.mass) * b), 1e-9 * max_abs(Mat(md.mass)));
  EXPECT_TRUE(r.stiffness.isCompressed());
}

TEST(SparseAssembly, SparseGGivesTheDenseNumbersExactly) {
  const auto cdf = sample_cdfs().back();
  const SynthesisInput dense_in = sp1_syn();
  SynthesisInput sparse_in = dense_in;
  sparse_in.g_sparse = dense_in.g.sparseView();
  sparse_in.g = Mat();
  EXPECT_EQ(constraint_rows(sparse_in), 4);
  EXPECT_EQ(Mat(constraint_matrix(sparse_in, 23)), dense_in.g);
  const SystemModel a = synthesize(cdf, dense_in), b = synthesize(cdf, sparse_in);
  EXPECT_EQ(a.E.complex(), b.E.complex());
  EXPECT_EQ(a.F.complex(), b.F.complex());
  EXPECT_EQ(a.force_to_state.complex(), b.force_to_state.complex());
  EXPECT_EQ(Mat(a.assembled.beta), Mat(b.assembled.beta));
}

TEST(SparseAssembly, ColumnsBeyondNuncotAreReportedFromTheSparseG) {
  const auto cdf = sample_cdfs().front();
  SynthesisInput in = sp1_syn();
  Mat wide = Mat::Zero(4, 25);
  wide.leftCols(23) = in.g;
  wide(2, 24) = 1.0;
  in.g_sparse = wide.sparseView();
  in.g = Mat();
  const auto problems = check_synthesis(cdf, in);
  ASSERT_EQ(problems.size(), 1u);
  EXPECT_EQ(problems[0].message, "G(3,25) is beyond the 23 system u-coordinates (NUNCOT)");
}

// n single-coordinate links u_i = p_i tied u_i = u_{i+1}: NROWG = n - 1 above the dense rank-check
// size, so the sparse LU decides. beta is the rigid motion (a column of ones).
struct Chain {
  std::vector<ComponentData> cdf;
  SynthesisInput in;
  explicit Chain(int n) {
    model::ComponentModel link;
    link.name = 7.0;
    link.nu = 1;
    link.ncon = 1;
    link.nfree = 0;
    link.mass = Mat::Constant(1, 1, 2.0);
    link.damping = Mat::Zero(1, 1);
    link.stiffness = Mat::Constant(1, 1, 3.0);
    link.phi = Mat::Identity(1, 1);
    cdf.push_back(without_modes(link));
    in.components.assign(static_cast<std::size_t>(n), 0);
    std::vector<Eigen::Triplet<double>> t;
    for (int i = 0; i + 1 < n; ++i) {
      t.emplace_back(i, i, 1.0);
      t.emplace_back(i, i + 1, -1.0);
      in.kdep.push_back(i + 1);
    }
    in.g_sparse.resize(n - 1, n);
    in.g_sparse.setFromTriplets(t.begin(), t.end());
  }
};

TEST(SparseAssembly, LongChainUsesTheSparseRankTestAndEliminatesToRigidMotion) {
  Chain ch(450);
  EXPECT_TRUE(check_synthesis(ch.cdf, ch.in).empty());
  const ModalData md = assemble_sparse(ch.cdf, ch.in);
  ASSERT_EQ(md.beta.cols(), 1);
  EXPECT_LT((Mat(md.beta) - Mat::Ones(450, 1)).cwiseAbs().maxCoeff(), 1e-12);
  EXPECT_EQ(md.beta.nonZeros(), 450);
  const ReducedSystem r = reduce(md);
  EXPECT_NEAR(Mat(r.mass)(0, 0), 900.0, 1e-9);  // total mass
  EXPECT_NEAR(Mat(r.stiffness)(0, 0), 1350.0, 1e-9);
}

TEST(SparseAssembly, LongChainWithADependentRowNamesItAsTheDenseCheckDoes) {
  Chain ch(450);
  // Row 449 repeats row 448: KDEP(449) = p450 is then in no constraint.
  std::vector<Eigen::Triplet<double>> t;
  for (int i = 0; i + 1 < 450; ++i) {
    const int r = i == 448 ? 447 : i;
    t.emplace_back(i, r, 1.0);
    t.emplace_back(i, r + 1, -1.0);
  }
  ch.in.g_sparse.setZero();
  ch.in.g_sparse.setFromTriplets(t.begin(), t.end());
  const auto problems = check_synthesis(ch.cdf, ch.in);
  ASSERT_EQ(problems.size(), 1u);
  EXPECT_NE(problems[0].message.find("(G PHI)_d is singular (rank 448 of 449)"), std::string::npos)
      << problems[0].message;
  EXPECT_THROW((void)assemble_sparse(ch.cdf, ch.in), NumericalError);
}

}  // namespace
}  // namespace dynalist::solve
