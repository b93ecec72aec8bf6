// The mode ordering convention, equal-eigenvalue groups and the mode-shape helpers, on small
// vectors whose answers are worked by hand.
#include "dynalist/solve/mode_order.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

using namespace dynalist;

namespace {

TEST(ModeOrder, MagnitudeThenNegativeImaginaryFirstRobustToRounding) {
  CVec v(6);
  v << cplx(3, 0), cplx(-1, 1), cplx(-1, -1), cplx(0.5, 0), cplx(-0.5, 0), cplx(-1, -1) * (1 - 1e-12);
  std::vector<int> order = solve::mode_order(v);
  // |0.5| tie: imag equal, real ascending -> -0.5 first. Then the three of |lambda| = sqrt 2 by
  // imaginary part, although v(5) is smaller by rounding (a strict sort would put it first); then 3.
  std::vector<int> expected = {4, 3, 2, 5, 1, 0};
  EXPECT_EQ(order, expected);
}

TEST(ModeOrder, NearConjugatePairKeepsNegativeImaginaryFirst) {
  // |lambda| of the partners differs by 1e-9 relative (beyond the tie tolerance), as rounding in
  // a synthesised complex dynamic matrix can leave them.
  CVec v(3);
  v << cplx(-1, -1) * (1 + 1e-9), cplx(-1, 1), cplx(0.1, 0);
  EXPECT_EQ(solve::mode_order(v), (std::vector<int>{2, 0, 1}));
}

TEST(Scaling, UnitMaxAndPrincipalIndices) {
  CVec v(4);
  v << cplx(0.1, 0), cplx(0, -2), cplx(1, 1), cplx(-0.5, 0);
  CVec original = v;
  cplx f = solve::scale_to_unit_max(v);
  EXPECT_EQ(v(1), cplx(1, 0));
  EXPECT_NEAR(std::abs(f - cplx(0, 0.5)), 0.0, 1e-15);
  EXPECT_NEAR(std::abs(v(2) - original(2) * f), 0.0, 1e-15);
  EXPECT_EQ(solve::principal_indices(v), (std::vector<int>{1, 2, 3}));
  EXPECT_EQ(solve::principal_indices(v, 10).size(), 4u);
  CVec ties(3);
  ties << cplx(1, 0), cplx(0, 1), cplx(-1, 0);
  EXPECT_EQ(solve::principal_indices(ties, 2), (std::vector<int>{2, 1}));
  // Within rounding counts as a tie; a real difference does not.
  ties(0) = cplx(1 + 1e-13, 0);
  EXPECT_EQ(solve::principal_indices(ties, 3), (std::vector<int>{2, 1, 0}));
  ties(0) = cplx(1 + 1e-6, 0);
  EXPECT_EQ(solve::principal_indices(ties, 3), (std::vector<int>{0, 2, 1}));
  CVec zero = CVec::Zero(2);
  EXPECT_EQ(solve::scale_to_unit_max(zero), cplx(1, 0));
}

TEST(EqualEigenvalueClusters, GroupsTransitivelyWithinTheToleranceAndIndexesThePositions) {
  // Ordered by |lambda|. 1, 1 + 6e-9 and 1 + 1.2e-8 form one group at 1e-8 although the outer two
  // are 1.2e-8 apart (single link); -1 has the same magnitude but is not equal; the pair 2 +- 1e-9 i
  // is one group, 3 is alone.
  CVec v(7);
  v << cplx(1, 0), cplx(-1, 0), cplx(1 + 6e-9, 0), cplx(1 + 1.2e-8, 0), cplx(2, -1e-9), cplx(2, 1e-9), cplx(3, 0);
  const std::vector<Eigen::Index> all = {0, 1, 2, 3, 4, 5, 6};
  using Groups = std::vector<std::vector<Eigen::Index>>;
  EXPECT_EQ(solve::equal_eigenvalue_clusters(v, all, 1e-8), (Groups{{0, 2, 3}, {1}, {4, 5}, {6}}));
  // A tighter tolerance splits the chain: 1 + 6e-9 is within 1e-8 of both, not within 5e-9 of either.
  EXPECT_EQ(solve::equal_eigenvalue_clusters(v, all, 5e-9), (Groups{{0}, {1}, {2}, {3}, {4, 5}, {6}}));
  // Groups are indices into the positions given, not the positions themselves.
  EXPECT_EQ(solve::equal_eigenvalue_clusters(v, {1, 3, 4, 5}, 1e-8), (Groups{{0}, {1}, {2, 3}}));
}

}  // namespace
