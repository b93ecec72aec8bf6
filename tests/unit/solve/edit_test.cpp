// Segment 2: mode selection rules, truncation, split conjugate pairs, deletion by name.
#include <gtest/gtest.h>

#include "dynalist/solve/synthesis.hpp"

namespace dynalist::solve {
namespace {

// A one-degree-of-freedom oscillator per free coordinate: modes come in conjugate pairs.
ComponentData oscillators(double name, int nfree) {
  ComponentData d;
  d.model.name = name;
  d.model.nu = nfree;
  d.model.ncon = 0;
  d.model.nfree = nfree;
  d.model.mass = Mat::Identity(nfree, nfree);
  d.model.damping = 0.1 * Mat::Identity(nfree, nfree);
  d.model.stiffness = Mat::Zero(nfree, nfree);
  for (int i = 0; i < nfree; ++i) d.model.stiffness(i, i) = (i + 1.0) * (i + 1.0);
  d.model.phi = Mat::Identity(nfree, nfree);
  const ComponentModes m = solve_component(d.model);
  d.modes = m.eigen.modes;
  d.modes_computed = static_cast<int>(d.modes.eigenvalues.size());
  for (int k = 1; k <= d.modes_computed; ++k) d.mode_numbers.push_back(k);
  return d;
}

ComponentData no_modes(double name) {
  ComponentData d;
  d.model.name = name;
  d.model.nu = 1;
  d.model.ncon = 1;
  d.model.mass = d.model.damping = d.model.stiffness = d.model.phi = Mat::Identity(1, 1);
  return d;
}

TEST(EditCheck, CountMustMatchTheFile) {
  const std::vector<ComponentData> cdf = {no_modes(1.0), oscillators(2.0, 3)};
  auto p = check_mode_selection(cdf, {{}});
  ASSERT_EQ(p.size(), 1u);
  EXPECT_EQ(p[0].component, -1);
  EXPECT_EQ(p[0].message,
            "NMODE2 must have one entry for each of the 2 components on the component data file, but has 1");
  EXPECT_TRUE(check_mode_selection(cdf, {{}, {1, 2, 3, 4}}).empty());
}

TEST(EditCheck, ModeNumbersInRangeAndUnique) {
  const std::vector<ComponentData> cdf = {no_modes(1.0), oscillators(2.0, 3)};
  auto p = check_mode_selection(cdf, {{1}, {}});
  ASSERT_EQ(p.size(), 1u);
  EXPECT_EQ(p[0].component, 0);
  EXPECT_EQ(p[0].entry, -1);
  EXPECT_EQ(p[0].message, "NMODE2(1) = 1 but component 1.00 has only 0 modes on the component data file");

  p = check_mode_selection(cdf, {{}, {1, 7, 2, 2, 0}});
  ASSERT_EQ(p.size(), 3u);
  EXPECT_EQ(p[0].entry, 1);
  EXPECT_EQ(p[0].message,
            "MODES(2,2) = 7 is not a mode of component 2.00 (modes 1 to 6 are on the component data file)");
  EXPECT_EQ(p[1].entry, 3);
  EXPECT_EQ(p[1].message, "MODES(4,2) = 2 names mode 2 twice");
  EXPECT_EQ(p[2].entry, 4);

  p = check_mode_selection(cdf, {{}, {1, 2, 3, 4, 5, 6, 1}});
  ASSERT_EQ(p.size(), 1u);
  EXPECT_EQ(p[0].entry, -1);
}

TEST(Edit, KeepModesSelectsColumnsAndRenumbers) {
  std::vector<ComponentData> cdf = {oscillators(2.0, 3)};
  const ComponentData before = cdf[0];
  auto w = keep_modes(cdf, {{5, 6, 1, 2}});
  EXPECT_TRUE(w.empty());
  ASSERT_EQ(cdf[0].modes.eigenvalues.size(), 4);
  EXPECT_EQ(cdf[0].mode_numbers, (std::vector<int>{5, 6, 1, 2}));
  EXPECT_EQ(cdf[0].modes.eigenvalues[0], before.modes.eigenvalues[4]);
  EXPECT_EQ(cdf[0].modes.right.col(2), before.modes.right.col(0));
  EXPECT_EQ(cdf[0].modes.left.col(3), before.modes.left.col(1));
  // A second edit refers to positions on the edited file, but keeps Segment 1 numbers.
  w = keep_modes(cdf, {{3, 4}});
  EXPECT_EQ(cdf[0].mode_numbers, (std::vector<int>{1, 2}));
  EXPECT_TRUE(w.empty());
}

TEST(Edit, SplitConjugatePairWarns) {
  std::vector<ComponentData> cdf = {oscillators(2.0, 2)};
  // Modes 1, 2 are the lowest pair (negative imaginary first); keep only mode 2 and pair 3-4.
  ASSERT_LT(cdf[0].modes.eigenvalues[0].imag(), 0.0);
  const auto w = keep_modes(cdf, {{2, 3, 4}});
  ASSERT_EQ(w.size(), 1u);
  EXPECT_EQ(w[0],
            "component 2.00: mode 2 is kept without its conjugate mode 1; the system matrices and trace become "
            "complex (Section 4.3)");
}

TEST(Edit, DeleteByName) {
  std::vector<ComponentData> cdf = {no_modes(1.0), oscillators(2.0, 1)};
  EXPECT_EQ(check_delete(cdf, 2.0), "");
  EXPECT_EQ(find_component(cdf, 2.001), 1);
  EXPECT_EQ(check_delete(cdf, 3.0),
            "DELETE = 3.00 names no component on the component data file (it holds 1.00 2.00)");
  EXPECT_EQ(delete_component(cdf, 2.0), 1);
  ASSERT_EQ(cdf.size(), 1u);
  EXPECT_EQ(cdf[0].model.name, 1.0);
  EXPECT_EQ(delete_component(cdf, 2.0), 0);
  EXPECT_EQ(check_delete({}, 1.0), "DELETE = 1.00 names no component on the component data file (the file is empty)");
}

}  // namespace
}  // namespace dynalist::solve
