// The sweep summary: velocities with their unit, and the sensitivity table in aligned columns.
#include "dynalist/report/sweep_summary.hpp"

#include <gtest/gtest.h>

#include "support/golden.hpp"

namespace dynalist::report {
namespace {

using testing::text_lines;

TEST(SweepSummary, VelocityUnits) {
  EXPECT_EQ(velocity_unit("ft"), "ft/s");
  EXPECT_EQ(velocity_unit("m"), "m/s");
  EXPECT_EQ(velocity_unit("in"), "in/s");
  EXPECT_EQ(velocity_unit(""), "length units/s");
}

TEST(SweepSummary, CriticalSpeedAndRangeCarryTheUnit) {
  SweepSummary s;
  s.title = "T";
  s.from = 50;
  s.to = 700;
  s.steps = 10;
  s.modes = 4;
  s.velocity_unit = "ft/s";
  s.critical.kind = solve::CriticalSpeed::Kind::critical;
  s.critical.mode = 0;
  s.critical.velocity = 632.849979;
  s.critical.bracket_lo = 632.849731;
  s.critical.bracket_hi = 632.850227;
  s.critical.eigenvalue = {-2.5e-6, -28.5};
  s.critical.frequency_hz = 4.5;
  s.critical.principal_u = {20, 18};
  EXPECT_EQ(sweep_summary(s),
            " DYNALIST SWEEP  T\n"
            " VELOCITY 50 TO 700 FT/S IN 10 STEPS, 4 SYSTEM MODES TRACKED\n"
            " SYSTEM METHOD DENSE: EVERY SYSTEM MODE AT EACH SPEED\n"
            " CRITICAL SPEED 632.849979 FT/S (MODE 1, BRACKET 632.849731 - 632.850227 FT/S)\n"
            "   EIGENVALUE -2.5e-06 - 28.5i, FREQUENCY 4.5 HZ, PRINCIPAL U-COORDINATES 20, 18\n");
  s.velocity_unit = velocity_unit("");
  s.critical.kind = solve::CriticalSpeed::Kind::stable;
  s.sparse = true;
  EXPECT_EQ(sweep_summary(s),
            " DYNALIST SWEEP  T\n"
            " VELOCITY 50 TO 700 LENGTH UNITS/S IN 10 STEPS, 4 SYSTEM MODES TRACKED\n"
            " SYSTEM METHOD SPARSE: THE 4 LEAST-DAMPED MODES AT EACH SPEED\n"
            " STABLE OVER THE WHOLE RANGE 50 TO 700 LENGTH UNITS/S\n");
}

TEST(SweepSummary, SensitivityColumnsLineUp) {
  const std::vector<SensitivityRow> rows{{"case 2 node 6 mass My", 60, 3.0571448},
                                         {"case 2 spring 2 stiffness", 5000000, -2.82855021},
                                         {"case 12 spring 1 damping", 1550, -0.451722784},
                                         {"case 2 spring 1 stiffness", 17500, 0.0765012166}};
  const std::string table = sensitivity_table(rows);
  EXPECT_EQ(table,
            "   D RE(LAMBDA)/DP * P   PARAMETER                     VALUE\n"
            "             3.0571448   case 2 node 6 mass My            60\n"
            "           -2.82855021   case 2 spring 2 stiffness   5000000\n"
            "          -0.451722784   case 12 spring 1 damping       1550\n"
            "          0.0765012166   case 2 spring 1 stiffness     17500\n");
  // Every line: the first number ends, the name starts and the value ends in the same column.
  const auto lines = text_lines(table);
  ASSERT_EQ(lines.size(), rows.size() + 1);
  const std::size_t name_at = lines[0].find("PARAMETER"), end = lines[0].size();
  for (std::size_t k = 1; k < lines.size(); ++k) {
    EXPECT_EQ(lines[k].size(), end) << lines[k];
    EXPECT_EQ(lines[k].find(rows[k - 1].parameter), name_at) << lines[k];
    EXPECT_NE(lines[k][name_at - 4], ' ') << "the number ends just before the gap: " << lines[k];
    EXPECT_EQ(lines[k].substr(name_at - 3, 3), "   ");
  }
}

TEST(SweepSummary, PrintsTheFirstTwentySensitivities) {
  SweepSummary s;
  s.velocity_unit = "m/s";
  s.critical.kind = solve::CriticalSpeed::Kind::critical;
  for (int k = 0; k < 25; ++k) s.sensitivities.push_back({"p" + std::to_string(k), 1.0 + k, 25.0 - k});
  const auto lines = text_lines(sweep_summary(s));
  std::size_t head = 0;
  while (head < lines.size() && lines[head].rfind(" SENSITIVITY", 0) != 0) ++head;
  ASSERT_LT(head, lines.size());
  EXPECT_EQ(lines[head], " SENSITIVITY OF THE CRITICAL MODE (D RE(LAMBDA)/DP * P, LARGEST FIRST; 20 OF 25, ALL IN THE JSON)");
  EXPECT_EQ(lines.size() - head - 2, 20u);  // the heading, the column header, 20 rows
}

}  // namespace
}  // namespace dynalist::report
