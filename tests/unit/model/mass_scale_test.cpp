// Free mass terms out of scale for the eigen solution, E = diag(I, M_ff): the limits are
// Eigen's full-pivot rank rule (pivot <= 2 NFREE eps x largest pivot counts as zero).
#include <gtest/gtest.h>

#include <limits>

#include "dynalist/model/builders.hpp"

namespace dynalist::model {
namespace {

ComponentModel diagonal(std::vector<double> masses, int ncon = 0) {
  ComponentModel c;
  c.ncon = ncon;
  c.nfree = static_cast<int>(masses.size()) - ncon;
  c.nu = c.n();
  c.mass = Mat::Zero(c.n(), c.n());
  for (int i = 0; i < c.n(); ++i) c.mass(i, i) = masses[static_cast<std::size_t>(i)];
  return c;
}

const double eps = std::numeric_limits<double>::epsilon();

TEST(MassScale, TermAtOneOverTwoNfreeEpsIsTooLarge) {
  const double limit = 1.0 / (4 * eps);  // NFREE = 2
  auto p = mass_scale_problem(diagonal({1.0, limit}));
  ASSERT_TRUE(p);
  EXPECT_TRUE(p->too_large);
  EXPECT_EQ(p->row, 2);
  EXPECT_EQ(p->col, 2);
  EXPECT_DOUBLE_EQ(p->limit, limit);
  EXPECT_FALSE(mass_scale_problem(diagonal({1.0, limit / 2})));
}

TEST(MassScale, DecoupledTinyTermIsTooSmallButACoupledOneIsNot) {
  auto p = mass_scale_problem(diagonal({1.0, 1e-300}));
  ASSERT_TRUE(p);
  EXPECT_FALSE(p->too_large);
  EXPECT_EQ(p->row, 2);
  EXPECT_FALSE(mass_scale_problem(diagonal({1.0, 4 * eps * 2})));
  ComponentModel coupled = diagonal({1.0, 1e-300});
  coupled.mass(0, 1) = coupled.mass(1, 0) = 0.5;  // its pivot is not the diagonal term
  EXPECT_FALSE(mass_scale_problem(coupled));
  ComponentModel all_tiny = diagonal({1e-17, 1e-17});
  all_tiny.mass(0, 1) = all_tiny.mass(1, 0) = 0.5e-17;  // coupled, but every term is below the floor
  auto q = mass_scale_problem(all_tiny);
  ASSERT_TRUE(q);
  EXPECT_FALSE(q->too_large);
}

TEST(MassScale, ConstrainedTermsAreNotInTheEigenproblem) {
  EXPECT_FALSE(mass_scale_problem(diagonal({1e300, 1.0}, 1)));
  auto p = mass_scale_problem(diagonal({1.0, 1.0, 1e300}, 1));
  ASSERT_TRUE(p);
  EXPECT_EQ(p->row, 3);  // p-coordinate numbering includes NCON
  EXPECT_EQ(mass_scale_message(*p).rfind("AMASS(3,3) = 1.00E+300 is too large for the eigen solution", 0), 0U);
}

}  // namespace
}  // namespace dynalist::model
