// Modes printout: Appendix C line formats, amplitude/phase columns, flags, Segment 1 layout, JSON.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <sstream>

#include "dynalist/report/fortran_format.hpp"
#include "dynalist/report/json_modes.hpp"
#include "dynalist/report/modes_listing.hpp"
#include "dynalist/report/segment1_listing.hpp"
#include "support/json_object.hpp"

using namespace dynalist;
using namespace dynalist::report;

namespace {

int count(const std::string& text, const std::string& what) {
  int n = 0;
  for (auto p = text.find(what); p != std::string::npos; p = text.find(what, p + 1)) ++n;
  return n;
}

// m p'' + c p' + k p = 0 with f_n = 1.5 Hz and zeta = 0.1; u = [p, -2p].
model::ComponentModel oscillator() {
  const double w = 2 * std::numbers::pi * 1.5;
  model::ComponentModel c;
  c.name = 1.0;
  c.nu = 2;
  c.nfree = 1;
  c.mass = Mat::Constant(1, 1, 1.0);
  c.damping = Mat::Constant(1, 1, 2 * 0.1 * w);
  c.stiffness = Mat::Constant(1, 1, w * w);
  c.phi = Mat(2, 1);
  c.phi << 1, -2;
  return c;
}

std::string segment1_text(const model::ComponentModel& c, const solve::ComponentModes* modes, PrintFlags flags) {
  std::ostringstream os;
  Listing out(os);
  Segment1Printout what;
  what.title = "OSCILLATOR";
  what.component = &c;
  what.modes = modes;
  print_segment1(out, what, flags);
  return os.str();
}

}  // namespace

TEST(ModesListing, AppendixCLineFormats) {
  // Appendix C: eigenvalue 31 (legible) and eigenvalue 1 of Sample Problem 1 (OCR "(-0.18704E-01,
  // -0.36709E-00)" keeps the 1P exponents of (-0.81578, -4.3675)).
  EXPECT_EQ(eigenvalue_line(31, cplx(-112.901, -313.128)), " EIGENVALUE NO. 31 = (-1.12901E+02, -3.13128E+02)");
  EXPECT_EQ(eigenvalue_line(1, cplx(-0.81578, -4.3675)), " EIGENVALUE NO. 1 = (-8.15780E-01, -4.36750E+00)");
  EXPECT_EQ(principal_line({10, 16, 14}), " PRINCIPAL U-COORDINATES = 10, 16, 14");
  EXPECT_EQ(trace_line(cplx(-2063.962860, 0.0)), " TRACE OF MATRIX = (-2.063962860E+03, 0.)");
  // Rounding noise of a synthesised complex trace is not printed as a value.
  EXPECT_EQ(trace_line(cplx(-2063.962860, 3e-12)), " TRACE OF MATRIX = (-2.063962860E+03, 0.)");
}

TEST(ModesListing, VectorRowAmplitudeAndPhaseColumns) {
  // Appendix C, system eigenvector 1, u2 (legible): (-3.07790E-03, 1.02469E-03), phase 162.
  std::string row = vector_row(2, cplx(-3.07790e-3, 1.02469e-3));
  EXPECT_EQ(row.substr(0, 10), "         2");
  EXPECT_EQ(row.substr(18, 15), pad_left("-3.07790E-03", 15));
  EXPECT_EQ(row.substr(33, 15), pad_left("1.02469E-03", 15));
  EXPECT_EQ(row.substr(48, 20), pad_left(".00324", 20));  // |u2| = 3.2440E-03, CDC style
  EXPECT_EQ(row.substr(68), "          162");
  // The scaled maximum: 1 + 0i, amplitude 1, phase 0.
  std::string unit = vector_row(10, cplx(1, 0));
  EXPECT_NE(unit.find("1.00000E+00"), std::string::npos);
  EXPECT_NE(unit.find(" 1.00000"), std::string::npos);
  EXPECT_EQ(unit.substr(unit.size() - 5), "    0");
  EXPECT_EQ(phase_degrees(cplx(-1, 0)), 180);
  EXPECT_EQ(phase_degrees(cplx(-1, -1e-300)), 180);
  EXPECT_EQ(phase_degrees(cplx(0, -1)), -90);
}

TEST(ModesListing, Segment1OscillatorPrintsModesTraceAndTable) {
  auto c = oscillator();
  auto modes = solve::solve_component(c);
  std::string text = segment1_text(c, &modes, {});
  EXPECT_NE(text.find(" THE FOLLOWING INFORMATION IS FOR COMPONENT 1.00\n"), std::string::npos);
  EXPECT_NE(text.find(" THE NUMBER OF UNCONSTRAINED DYNAMIC DOF (NFREE) = 1\n"), std::string::npos);
  EXPECT_EQ(text.find("BYPASSED"), std::string::npos);
  EXPECT_NE(text.find(" THE MASS MATRIX (AMASS) LISTED BY ROWS."), std::string::npos);
  EXPECT_NE(text.find("(MATRIX PHI)."), std::string::npos);
  EXPECT_NE(text.find(" *** COMPONENT EIGENVECTORS ***"), std::string::npos);
  EXPECT_EQ(count(text, " EIGENVALUE NO. "), 2);
  EXPECT_EQ(count(text, "P-SYSTEM (DYNAMIC) EIGENVECTORS"), 2);
  // u = [p, -2p]: u2 is the largest (scaled to 1 + 0i), so u1 = -0.5: amplitude .5, phase 180.
  EXPECT_NE(text.find(" PRINCIPAL U-COORDINATES = 2, 1\n"), std::string::npos);
  ScaledMode first = scaled_mode(modes.u_vectors, &modes.p_vectors, 0);
  EXPECT_EQ(first.u(1), cplx(1, 0));
  EXPECT_NEAR(std::abs(first.u(0) - cplx(-0.5, 0)), 0.0, 1e-14);
  EXPECT_EQ(phase_degrees(first.u(0)), 180);
  EXPECT_NE(text.find(vector_row(1, first.u(0))), std::string::npos) << text;
  EXPECT_NE(text.find(" THE EIGENVECTORS DIAGONALIZE THE DYNAMIC MATRIX\n"), std::string::npos);
  // Trace = -c/m.
  EXPECT_NE(text.find(trace_line(cplx(-2 * 0.1 * 2 * std::numbers::pi * 1.5, 0))), std::string::npos);
  EXPECT_NE(text.find(" *** COMPONENT EIGENVALUES ***"), std::string::npos);
  // One complex mode: f = 1.5 sqrt(1 - 0.01) Hz = 1.492 Hz, damping ratio 0.100.
  auto pos = text.find(" *** COMPONENT EIGENVALUES ***");
  std::istringstream table(text.substr(pos));
  std::string line, row;
  while (std::getline(table, line))
    if (line.rfind("       1", 0) == 0) row = line;
  ASSERT_FALSE(row.empty()) << text.substr(pos);
  std::istringstream tokens(row);
  std::string number, re, im, mag, freq, zeta, p1, p2;
  tokens >> number >> re >> im >> mag >> freq >> zeta >> p1 >> p2;
  EXPECT_EQ(re, "-9.42478E-01");
  EXPECT_EQ(im, "-9.37754E+00");
  EXPECT_EQ(mag, "9.4248E+00");
  EXPECT_EQ(freq, "1.492");
  EXPECT_EQ(zeta, ".100");  // CDC style, as Appendix C prints it
  EXPECT_EQ(p1 + " " + p2, "2 1");
}

TEST(ModesListing, FlagsSuppressVectorsAndMatrices) {
  auto c = oscillator();
  auto modes = solve::solve_component(c);
  PrintFlags ialt;
  ialt.ialt = 1;
  EXPECT_EQ(count(segment1_text(c, &modes, ialt), " EIGENVALUE NO. "), 1);
  PrintFlags quiet;
  quiet.inovec = 1;
  quiet.imatx = 1;
  std::string text = segment1_text(c, &modes, quiet);
  EXPECT_EQ(count(text, " EIGENVALUE NO. "), 0);
  EXPECT_EQ(text.find("LISTED BY ROWS"), std::string::npos);
  EXPECT_NE(text.find(" TRACE OF MATRIX = "), std::string::npos);
  EXPECT_NE(text.find(" *** COMPONENT EIGENVALUES ***"), std::string::npos);
}

TEST(ModesListing, NonDiagonalizingPrintsTheMatrixUnlessInovec) {
  model::ComponentModel c;  // free-free pair of masses: a double zero eigenvalue
  c.name = 3.0;
  c.nu = 2;
  c.nfree = 2;
  c.mass = Mat::Identity(2, 2);
  c.damping = Mat::Zero(2, 2);
  c.stiffness = (Mat(2, 2) << 1, -1, -1, 1).finished();
  c.phi = Mat::Identity(2, 2);
  auto modes = solve::solve_component(c);
  ASSERT_FALSE(modes.eigen.diagonalizes);
  std::string text = segment1_text(c, &modes, {});
  EXPECT_NE(text.find(" THE EIGENVECTORS DO NOT DIAGONALIZE THE DYNAMIC MATRIX\n"), std::string::npos);
  EXPECT_NE(text.find("THE PARTIALLY DIAGONALIZED DYNAMIC MATRIX"), std::string::npos);
  PrintFlags quiet;
  quiet.inovec = 1;
  EXPECT_EQ(segment1_text(c, &modes, quiet).find("PARTIALLY DIAGONALIZED"), std::string::npos);
}

TEST(ModesListing, TableRowsPairConjugatesOnly) {
  CVec v(5);
  v << cplx(-1, 0), cplx(-1, -2), cplx(-1, 2), cplx(-3, 0), cplx(-4, 0);
  auto groups = table_groups(v, TableRows::per_pair);
  ASSERT_EQ(groups.size(), 4u);
  EXPECT_EQ(groups[1], (std::vector<int>{1, 2}));
  EXPECT_EQ(table_groups(v, TableRows::per_eigenvalue).size(), 5u);
}

TEST(Segment1Listing, BypassedComponentAndUpdates) {
  model::ComponentModel c;
  c.name = 2.0;
  c.nu = 1;
  c.ncon = 1;
  c.mass = Mat::Constant(1, 1, 0.5);
  c.damping = Mat::Zero(1, 1);
  c.stiffness = Mat::Zero(1, 1);
  c.phi = Mat::Identity(1, 1);
  c.updates.push_back({'M', 4, 4, 0.3, 0.5});
  PrintFlags flags;
  flags.imatx = 1;
  std::string text = segment1_text(c, nullptr, flags);
  EXPECT_NE(text.find(" THE FOLLOWING INFORMATION IS FOR COMPONENT 2.00\n"), std::string::npos);
  EXPECT_NE(text.find(" SOLUTION OF THE COMPONENT EIGENPROBLEM HAS BEEN BYPASSED.\n"), std::string::npos);
  EXPECT_NE(text.find(" AMASS(4,4) UPDATED FROM 3.000E-01 TO 5.000E-01\n"), std::string::npos);
  EXPECT_EQ(text.find("EIGENVALUE"), std::string::npos);
}

TEST(JsonModes, FieldsInPrintedOrderAndScaling) {
  auto c = oscillator();
  auto modes = solve::solve_component(c);
  nlohmann::json j = dynalist::testing::parsed(modes_json(modes.eigen, modes.u_vectors, &modes.p_vectors));
  ASSERT_EQ(j["eigenvalues"].size(), 2u);
  EXPECT_DOUBLE_EQ(j["eigenvalues"][0][1].get<double>(), modes.eigen.modes.eigenvalues(0).imag());
  EXPECT_LT(j["eigenvalues"][0][1].get<double>(), 0.0);
  EXPECT_TRUE(j["diagonalizes"].get<bool>());
  EXPECT_NEAR(j["trace"][0].get<double>(), -0.2 * 2 * std::numbers::pi * 1.5, 1e-12);
  // u-vector scaled so u2 = 1 + 0i, u1 = -0.5.
  EXPECT_DOUBLE_EQ(j["u_eigenvectors"][0][1][0].get<double>(), 1.0);
  EXPECT_DOUBLE_EQ(j["u_eigenvectors"][0][1][1].get<double>(), 0.0);
  EXPECT_NEAR(j["u_eigenvectors"][0][0][0].get<double>(), -0.5, 1e-14);
  EXPECT_NEAR(j["modes"][0]["frequency_hz"].get<double>(), 1.5 * std::sqrt(0.99), 1e-12);
  EXPECT_NEAR(j["modes"][1]["damping_ratio"].get<double>(), 0.1, 1e-12);
  EXPECT_EQ(j["modes"][0]["principal_u"], nlohmann::json::array({2, 1}));
  EXPECT_EQ(j["p_eigenvectors"].size(), 2u);
}

TEST(Segment1Listing, AppendixCOrderThenTheCaseJson) {
  auto c = oscillator();
  auto modes = solve::solve_component(c);
  std::string text = segment1_text(c, &modes, {});
  // Title, summary, modes, the tape message, then the matrices (Appendix C's order).
  const auto title = text.find(" OSCILLATOR\n"), summary = text.find("INFORMATION IS FOR COMPONENT 1.00"),
             table = text.find(" *** COMPONENT EIGENVALUES ***"), tape = text.find("IS NOW ON TAPE 10\n"),
             mass = text.find("THE MASS MATRIX (AMASS)");
  ASSERT_NE(mass, std::string::npos);
  EXPECT_LT(title, summary);
  EXPECT_LT(summary, table);
  EXPECT_LT(table, tape);
  EXPECT_LT(tape, mass);
  // Every eigenvalue has its own table row (Segment 2 selects modes by eigenvalue number).
  EXPECT_NE(text.find("\n       2 ", table), std::string::npos) << text.substr(table);

  Segment1Printout what;
  what.component = &c;
  what.modes = &modes;
  what.latest_tape = 11;
  nlohmann::json j = dynalist::testing::parsed(segment1_json(what));
  EXPECT_EQ(j.at("ntype"), 1);
  EXPECT_EQ(j.at("component"), "1.00");
  EXPECT_EQ(j.at("nfree"), 1);
  EXPECT_EQ(j.at("cdf_tape"), 11);
  EXPECT_EQ(j.at("mdf_tape"), 12);
  EXPECT_EQ(j.at("eigenvalues").size(), 2u);
  what.modes = nullptr;
  j = dynalist::testing::parsed(segment1_json(what));
  EXPECT_EQ(j.at("eigenproblem"), "bypassed");
  EXPECT_FALSE(j.contains("mdf_tape"));
}
