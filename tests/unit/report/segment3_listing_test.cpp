// Segment 2/3 printout and JSON for Sample Problem 1 (Appendix C layout and values).
#include <gtest/gtest.h>

#include <sstream>

#include "dynalist/report/json_system.hpp"
#include "dynalist/report/segment2_listing.hpp"
#include "dynalist/report/segment3_listing.hpp"
#include "support/json_object.hpp"
#include "unit/solve/sp1_models.hpp"

namespace dynalist::report {
namespace {

using namespace solve::sp1;

struct Sp1 {
  std::vector<solve::ComponentData> cdf = {without_modes(carbody()), without_modes(truck(8))};
  solve::SynthesisInput in = sp1_syn();
  solve::SystemModes modes = solve::solve_system(solve::synthesize(cdf, in));
  SystemSummary summary{{2.0, 1.0, 2.0}, 4, 23, {0, 1, 12, 13}, 12};
};

std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream in(text);
  for (std::string l; std::getline(in, l);) out.push_back(l);
  return out;
}

bool has_line(const std::vector<std::string>& lines, const std::string& l) {
  return std::find(lines.begin(), lines.end(), l) != lines.end();
}

TEST(Segment3Listing, SummaryLinesAsAppendixC) {
  const Sp1 sp;
  std::ostringstream os;
  Listing out(os);
  print_system_summary(out, sp.summary);
  const auto lines = lines_of(os.str());
  EXPECT_TRUE(has_line(lines, " THE FOLLOWING INFORMATION IS FOR THE FINAL SYSTEM"));
  EXPECT_TRUE(has_line(lines, " THE STRUCTURE IS TO BE CONSTRUCTED OF 3 COMPONENTS."));
  EXPECT_TRUE(has_line(lines, "        1                 2.00"));
  EXPECT_TRUE(has_line(lines, "        2                 1.00"));
  EXPECT_TRUE(has_line(lines, " THE NUMBER OF ROWS OF G IS 4"));
  EXPECT_TRUE(has_line(lines, " THE TOTAL NUMBER OF SYSTEM U-COORDINATES IS 23"));
  EXPECT_TRUE(has_line(lines, " THE DEPENDENT SYSTEM P-COORDINATES ARE"));
  EXPECT_TRUE(has_line(lines, "    1    2   13   14"));
  EXPECT_TRUE(has_line(lines, " THE MODAL DATA FILE TO GENERATE SYSTEM RESPONSE IS ON TAPE 12"));
}

TEST(Segment3Listing, SparseConstraintMatrixPrintsAsTheDenseOne) {
  const Sp1 sp;
  std::ostringstream dense_text, sparse_text;
  Listing dense(dense_text), sparse(sparse_text);
  print_constraint_matrix(dense, sp.in.g, PrintFlags{});
  print_constraint_matrix(sparse, SpMat(sp.in.g.sparseView()), PrintFlags{});
  EXPECT_EQ(dense_text.str(), sparse_text.str());
  EXPECT_NE(sparse_text.str().find(" ROW    1"), std::string::npos);
  PrintFlags no_matrix;
  no_matrix.imatx = 1;
  std::ostringstream none;
  Listing quiet(none);
  print_constraint_matrix(quiet, SpMat(sp.in.g.sparseView()), no_matrix);
  EXPECT_TRUE(none.str().empty());
}

TEST(Segment3Listing, SparseSystemSizesAndLeastDampedTable) {
  const Sp1 sp;
  solve::LeastDampedModes ld;
  ld.eigenvalues = sp.modes.eigen.modes.eigenvalues.head(4);  // two conjugate pairs
  ld.residuals = Vec::Zero(4);
  const CMat u = sp.modes.u_vectors.leftCols(4);
  SparseSystemSizes sizes{20, 23, 4, 16, 80, 34, 20, 4};
  std::ostringstream os;
  Listing out(os);
  print_segment3_sparse(out, sp.summary, SpMat(sp.in.g.sparseView()), sizes, {&ld, &u}, PrintFlags{});
  const auto lines = lines_of(os.str());
  EXPECT_TRUE(has_line(lines, " THE NUMBER OF DEGREES OF FREEDOM (NCTOTS - NROWG) IS 16"));
  EXPECT_TRUE(has_line(lines, " NON-ZEROS OF THE REDUCED K, C, M ARE 80, 34, 20"));
  EXPECT_TRUE(has_line(lines, " *** LEAST-DAMPED SYSTEM EIGENVALUES ***"));
  // Appendix C's first system mode, one row per conjugate pair as the dense table prints it.
  EXPECT_TRUE(has_line(lines, "       1       -8.15784E-01  -4.36749E+00    4.4430E+00            0.695           .184    10  16  14"));
  const nlohmann::json j = sparse_system_json(sp.summary, sizes, {&ld, &u});
  EXPECT_EQ(j["system_method"], "sparse");
  EXPECT_EQ(j["dof"], 16);
  EXPECT_EQ(j["least_damped"].size(), 4u);
  EXPECT_EQ(j["least_damped"][0]["principal_u"], (std::vector<int>{10, 16, 14}));
}

TEST(Segment3Listing, ConstraintMatrixAndModes) {
  const Sp1 sp;
  std::ostringstream os;
  Listing out(os);
  print_segment3(out, sp.summary, sp.in.g, sp.modes.eigen, sp.modes.modal, PrintFlags{});
  const std::string text = os.str();
  const auto lines = lines_of(text);
  EXPECT_NE(text.find(" THE CONSTRAINT MATRIX (G) LISTED BY ROWS."), std::string::npos);
  EXPECT_NE(text.find("*** SYSTEM EIGENVECTORS ***"), std::string::npos);
  EXPECT_NE(text.find("*** SYSTEM EIGENVALUES ***"), std::string::npos);
  EXPECT_NE(text.find("-2.063962860E+03"), std::string::npos);
  EXPECT_NE(text.find("THE EIGENVECTORS DIAGONALIZE THE DYNAMIC MATRIX"), std::string::npos);
  // The eigenvalue table: one row per complex mode, 16 rows; row 3 is 2.2537E+01, 3.470 Hz, .253.
  const auto at = std::find_if(lines.begin(), lines.end(),
                               [](const std::string& l) { return l.find("*** SYSTEM EIGENVALUES ***") != std::string::npos; });
  ASSERT_NE(at, lines.end());
  std::vector<std::string> rows;
  for (auto it = at + 3; it != lines.end() && !it->empty(); ++it) rows.push_back(*it);
  EXPECT_EQ(rows.size(), 16u);
  ASSERT_GE(rows.size(), 3u);
  EXPECT_NE(rows[2].find("2.2537E+01"), std::string::npos) << rows[2];
  EXPECT_NE(rows[2].find("3.470"), std::string::npos) << rows[2];
  EXPECT_NE(rows[2].find(".253"), std::string::npos) << rows[2];

  std::ostringstream quiet;
  Listing q(quiet);
  PrintFlags flags;
  flags.imatx = 1;
  print_segment3(q, sp.summary, sp.in.g, sp.modes.eigen, sp.modes.modal, flags);
  EXPECT_EQ(quiet.str().find("THE CONSTRAINT MATRIX"), std::string::npos);
}

TEST(SystemJson, ComponentsAndComplexModes) {
  const Sp1 sp;
  const nlohmann::json j = dynalist::testing::parsed(system_json(sp.summary, sp.modes.eigen, sp.modes.modal));
  EXPECT_EQ(j["components"], nlohmann::json({"2.00", "1.00", "2.00"}));
  EXPECT_EQ(j["dependent_p"], nlohmann::json({1, 2, 13, 14}));
  EXPECT_EQ(j["ncolt"], 32);
  EXPECT_EQ(j["eigenvalues"].size(), 32u);
  ASSERT_EQ(j["complex_modes"].size(), 16u);
  EXPECT_NEAR(j["complex_modes"][0]["frequency_hz"].get<double>(), 0.695, 1e-3);
  EXPECT_NEAR(j["complex_modes"][0]["damping_ratio"].get<double>(), 0.184, 1.5e-3);
  EXPECT_EQ(j["complex_modes"][0]["principal_u"][0], 10);
  EXPECT_NEAR(j["trace"][0].get<double>(), -2.063962860e3, 5e-6);
  EXPECT_TRUE(j["diagonalizes"].get<bool>());
}

TEST(Segment2Listing, DeletionAndKeptModes) {
  std::ostringstream os;
  Listing out(os);
  print_deletion(out, 2.0);
  std::vector<solve::ComponentData> cdf = {without_modes(carbody()), with_all_modes(truck(2))};
  solve::keep_modes(cdf, {{}, {1, 2, 3, 4, 5, 6, 7, 8}});
  print_mode_edit(out, cdf);
  const auto lines = lines_of(os.str());
  EXPECT_TRUE(has_line(lines, " COMPONENT 2.00 HAS BEEN DELETED FROM THE COMPONENT DATA FILE"));
  EXPECT_TRUE(has_line(lines, " COMPONENT 1.00 RETAINS 0 MODES."));
  EXPECT_TRUE(has_line(lines, " COMPONENT 2.00 RETAINS 8 MODES. THE MODES RETAINED ARE"));
  EXPECT_TRUE(has_line(lines, "    1    2    3    4    5    6    7    8"));
}

}  // namespace
}  // namespace dynalist::report
