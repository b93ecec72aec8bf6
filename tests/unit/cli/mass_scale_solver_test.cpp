// The model stage's mass-scale rule (model::mass_scale_problem) against the solver it protects:
// where the rule says a term is out of scale, solve_component reports E singular; just inside the
// limit the solver gives the closed-form frequency sqrt(k/m).
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "dynalist/core/error.hpp"
#include "dynalist/model/builders.hpp"
#include "dynalist/solve/component_modes.hpp"

namespace dynalist {
namespace {

model::ComponentModel two_masses(double m2) {
  model::ComponentModel c;
  c.name = 1.0;
  c.nu = 2;
  c.nfree = 2;
  c.mass = Mat::Identity(2, 2);
  c.mass(1, 1) = m2;
  c.damping = Mat::Zero(2, 2);
  c.stiffness = Mat::Identity(2, 2);
  c.phi = Mat::Identity(2, 2);
  return c;
}

TEST(MassScaleSolver, RuleAndSolverAgreeAtTheLimit) {
  const double limit = 1.0 / (4 * std::numeric_limits<double>::epsilon());  // 1 / (2 NFREE eps)
  for (double m2 : {limit * 1.01, limit * 4, 1e300}) {
    SCOPED_TRACE(m2);
    EXPECT_TRUE(model::mass_scale_problem(two_masses(m2)));
    EXPECT_THROW(solve::solve_component(two_masses(m2)), NumericalError);
  }
  for (double m2 : {limit / 1.01, 1e10, 1.0}) {
    SCOPED_TRACE(m2);
    EXPECT_FALSE(model::mass_scale_problem(two_masses(m2)));
    const solve::ComponentModes modes = solve::solve_component(two_masses(m2));
    double smallest = std::numeric_limits<double>::infinity();
    for (Eigen::Index k = 0; k < modes.eigen.modes.eigenvalues.size(); ++k)
      smallest = std::min(smallest, std::abs(modes.eigen.modes.eigenvalues(k)));
    EXPECT_NEAR(smallest, std::sqrt(1.0 / m2), 1e-6 * std::sqrt(1.0 / m2));
  }
}

}  // namespace
}  // namespace dynalist
