// The block-wise (sparse) synthesis products against the dense ones on the same input: real
// (no component modes), complex (every truck mode kept) and truncated systems, one train of
// Sample Problem 1 cars and a chain of them, and the independent truth that the block-wise
// system's eigenvalues are the directly assembled system's; a large real system's packed modes give
// the modal data of their complex columns.
#include <gtest/gtest.h>

#include "../../../src/solve/synthesis_internal.hpp"
#include "dynalist/solve/synthesis.hpp"
#include "sp1_models.hpp"

namespace dynalist::solve {
namespace {

using namespace sp1;
using detail::Products;

double relative_difference(const CMat& a, const CMat& b) {
  const double scale = std::max(a.cwiseAbs().maxCoeff(), 1e-300);
  return (a - b).cwiseAbs().maxCoeff() / scale;
}

// `copies` Sample Problem 1 vehicles side by side (components and G repeated block-diagonally).
SynthesisInput repeated(const SynthesisInput& one, int copies, int nu_per_copy, int np_per_copy) {
  SynthesisInput in;
  in.g = Mat::Zero(one.g.rows() * copies, one.g.cols() * copies);
  for (int c = 0; c < copies; ++c) {
    for (int ci : one.components) in.components.push_back(ci);
    in.g.block(c * one.g.rows(), c * nu_per_copy, one.g.rows(), one.g.cols()) = one.g;
    for (int p : one.kdep) in.kdep.push_back(p + c * np_per_copy);
  }
  return in;
}

void expect_same_system(const std::vector<ComponentData>& cdf, const SynthesisInput& in, const char* what) {
  const SystemModel dense = detail::synthesize_with(cdf, in, Products::dense);
  const SystemModel blockwise = detail::synthesize_with(cdf, in, Products::blockwise);
  ASSERT_EQ(blockwise.ncolt, dense.ncolt) << what;
  EXPECT_EQ(blockwise.real, dense.real) << what;
  EXPECT_LT(relative_difference(dense.E.complex(), blockwise.E.complex()), 1e-13) << what;
  EXPECT_LT(relative_difference(dense.F.complex(), blockwise.F.complex()), 1e-13) << what;
  EXPECT_LT(relative_difference(dense.to_u.complex(), blockwise.to_u.complex()), 1e-13) << what;
  EXPECT_LT(relative_difference(dense.force_to_state.complex(), blockwise.force_to_state.complex()), 1e-13) << what;
  // A real system's matrices are held real, a complex one's complex, by either way of forming them.
  for (const SystemModel* s : {&dense, &blockwise})
    for (const SystemMatrix* m : {&s->E, &s->F, &s->to_u, &s->force_to_state}) {
      EXPECT_EQ(m->re.size() > 0, s->real) << what;
      EXPECT_EQ(m->cx.size() > 0, !s->real) << what;
    }
}

TEST(SynthesisBlockwise, MatchesTheDenseProducts) {
  const SynthesisInput in = sp1_syn();
  expect_same_system({without_modes(carbody()), without_modes(truck(8))}, in, "real");
  expect_same_system({without_modes(carbody()), with_all_modes(truck(2))}, in, "complex");
  std::vector<ComponentData> truncated = {without_modes(carbody()), with_all_modes(truck(2))};
  ASSERT_TRUE(keep_modes(truncated, {{}, {1, 2, 3, 4, 5, 6, 7, 8}}).empty());
  expect_same_system(truncated, in, "truncated");
  expect_same_system({without_modes(carbody()), with_all_modes(truck(2))}, repeated(in, 3, 23, 20), "three vehicles");
}

TEST(SynthesisBlockwise, EigenvaluesAreTheDirectlyAssembledOnes) {
  const SynthesisInput in = repeated(sp1_syn(), 2, 23, 20);
  const CVec exact =
      solve_system(detail::synthesize_with({without_modes(carbody()), without_modes(truck(8))}, in, Products::dense))
          .eigen.modes.eigenvalues;
  for (const auto& cdf : {std::vector<ComponentData>{without_modes(carbody()), without_modes(truck(8))},
                          std::vector<ComponentData>{without_modes(carbody()), with_all_modes(truck(2))}}) {
    const SystemModel sys = detail::synthesize_with(cdf, in, Products::blockwise);
    const CVec lam = solve_system(sys).eigen.modes.eigenvalues;
    ASSERT_EQ(lam.size(), exact.size());
    for (Eigen::Index k = 0; k < lam.size(); ++k)  // each exact eigenvalue is found (pairs may swap)
      EXPECT_LT((lam.array() - exact(k)).abs().minCoeff(), 1e-8 * std::abs(exact(k))) << "mode " << k + 1;
  }
}

TEST(SynthesisBlockwise, AutomaticChoiceFollowsTheSize) {
  const std::vector<ComponentData> cdf = {without_modes(carbody()), without_modes(truck(8))};
  const SynthesisInput small = sp1_syn();
  const SystemModel s = synthesize(cdf, small);
  EXPECT_EQ(s.E.re, detail::synthesize_with(cdf, small, Products::dense).E.re);
  const int copies = detail::kBlockwiseFrom / 40 + 1;  // 40 stacked z-coordinates per vehicle
  const SynthesisInput large = repeated(small, copies, 23, 20);
  EXPECT_EQ(synthesize(cdf, large).E.re, detail::synthesize_with(cdf, large, Products::blockwise).E.re);
}

// A large real system's modes kept packed (EigenOptions::keep_packed, as Segment 3 asks): the
// u-vectors, the normalisations and the force projection are real products with the packed
// columns, the same numbers as the complex columns' products, over real modes and conjugate pairs.
TEST(SynthesisBlockwise, PackedModesGiveTheModalDataOfComplexColumns) {
  // Vehicles side by side, each car body a little stiffer than the last, so that no two vehicles
  // share an eigenvalue exactly (keep_pairs_adjacent would then reorder, and unpack, the modes),
  // and each damped more than the last, up to past critical damping (real modes).
  const int copies = detail::kBlockwiseFrom / 32 + 1;  // 32 state coordinates per vehicle
  SynthesisInput in = repeated(sp1_syn(), copies, 23, 20);
  std::vector<ComponentData> cdf;
  for (int c = 0; c < copies; ++c) {
    ComponentModel car = carbody();
    car.stiffness *= 1.0 + 0.05 * c;
    car.damping *= 1.0 + 100.0 * c;
    cdf.push_back(without_modes(car));
    cdf.push_back(without_modes(truck(8)));
    for (int k = 0; k < 3; ++k) in.components[static_cast<std::size_t>(3 * c + k)] += 2 * c;
  }
  const SystemModel sys = synthesize(cdf, in);
  ASSERT_TRUE(sys.real);
  ASSERT_GE(sys.ncolt, detail::kBlockwiseFrom);
  EigenOptions keep_packed;
  keep_packed.keep_packed = true;
  SystemModes packed = system_modes(sys, keep_packed), columns = system_modes(sys);
  ASSERT_TRUE(packed.eigen.modes.packed());
  EXPECT_FALSE(columns.eigen.modes.packed());
  const CVec& lam = columns.eigen.modes.eigenvalues;
  ASSERT_EQ(packed.eigen.modes.eigenvalues, lam);
  EXPECT_TRUE((lam.imag().array() == 0.0).any());
  EXPECT_TRUE((lam.imag().array() != 0.0).any());
  EXPECT_EQ(packed.u_vectors, columns.u_vectors);
  std::vector<std::string> warnings;
  const ModalData from_packed = take_modal_data(sys, packed, warnings);
  const ModalData from_columns = take_modal_data(sys, columns, warnings);
  EXPECT_EQ(from_packed.u_vectors, from_columns.u_vectors);
  EXPECT_EQ(from_packed.force_projection, from_columns.force_projection);
  EXPECT_FALSE(packed.eigen.modes.packed());  // released with the complex columns' storage
}

}  // namespace
}  // namespace dynalist::solve
