// Sample Problem 1 end to end against Appendix C of the manual: component matrices, the system eigenvalue table, eigenvalue 31,
// eigenvector 1's scaling, the trace, the wheelset forces, the frequency response at u10 and the
// periodic input summary. Numbers are compared at the precision the 1976 printout gives them.
#include <gtest/gtest.h>

#include <cmath>
#include <sstream>

#include "run_support.hpp"

namespace dynalist::testing {
namespace {

struct Sp1 : ::testing::Test {
  static void SetUpTestSuite() {
    folder = new TempFolder("sp1");
    run = new DeckRun(run_deck("decks/sample1.dat", folder->path(), folder->path()));
  }
  static void TearDownTestSuite() {
    delete run;
    delete folder;
  }
  static TempFolder* folder;
  static DeckRun* run;

  // Lines of the listing that follow the first line containing `marker`.
  static std::vector<std::string> after(const std::string& marker, int count) {
    std::vector<std::string> out;
    auto pos = run->listing.find(marker);
    if (pos == std::string::npos) return out;
    std::istringstream in(run->listing.substr(pos));
    std::string line;
    std::getline(in, line);
    while (static_cast<int>(out.size()) < count && std::getline(in, line)) out.push_back(line);
    return out;
  }
  static bool has(const std::string& text) { return run->listing.find(text) != std::string::npos; }
};
TempFolder* Sp1::folder = nullptr;
DeckRun* Sp1::run = nullptr;

// |a - b| within half a unit of the last digit b is printed with (plus rounding of our own print).
void expect_printed(double actual, double expected, double unit, const std::string& what) {
  EXPECT_LE(std::fabs(actual - expected), 0.5 * unit + 1e-12 * std::fabs(expected))
      << what << ": got " << actual << ", Appendix C prints " << expected;
}

TEST_F(Sp1, RunsCleanly) {
  ASSERT_EQ(run->status, 0) << run->output;
  EXPECT_EQ(run->json["status"], 0);
  EXPECT_TRUE(run->json["diagnostics"].empty()) << run->json["diagnostics"].dump();
}

TEST_F(Sp1, TapeMessagesAlternate) {
  auto first = run->listing.find("THE LATEST VERSION OF THE COMPONENT DATA FILE IS NOW ON TAPE 11");
  auto second = run->listing.find("THE LATEST VERSION OF THE COMPONENT DATA FILE IS NOW ON TAPE 10");
  ASSERT_NE(first, std::string::npos);
  ASSERT_NE(second, std::string::npos);
  EXPECT_LT(first, second);
  EXPECT_TRUE(has("SOLUTION OF THE COMPONENT EIGENPROBLEM HAS BEEN BYPASSED."));
  EXPECT_TRUE(has("THE MODAL DATA FILE TO GENERATE SYSTEM RESPONSE IS ON TAPE 12"));
}

TEST_F(Sp1, SystemHeaderLines) {
  EXPECT_TRUE(has("THE STRUCTURE IS TO BE CONSTRUCTED OF 3 COMPONENTS"));
  EXPECT_TRUE(has("THE NUMBER OF ROWS OF G IS 4"));
  EXPECT_TRUE(has("THE TOTAL NUMBER OF SYSTEM U-COORDINATES IS 23"));
  const auto& sys = run->json["cases"][2];
  EXPECT_EQ(sys["components"], nlohmann::json({"2.00", "1.00", "2.00"}));
  EXPECT_EQ(sys["dependent_p"], nlohmann::json({1, 2, 13, 14}));
  EXPECT_EQ(sys["ncolt"], 32);
}

TEST_F(Sp1, EigenvalueTableMatchesAppendixC) {
  struct Row {
    double magnitude, magnitude_unit, frequency, damping;
  };
  const Row rows[16] = {
      {4.443, 1e-3, 0.695, .184},    {6.898, 1e-3, 1.065, .243},   {22.537, 1e-3, 3.470, .253},
      {23.490, 1e-3, 3.655, .210},   {32.37, 1e-2, 5.137, .074},   {82.75, 1e-2, 12.517, .311},
      {82.79, 1e-2, 12.552, .304},   {86.12, 1e-2, 10.903, .606},  {86.48, 1e-2, 10.929, .608},
      {88.28, 1e-2, 14.047, .023},   {172.55, 1e-2, 1.172, .999},  {172.55, 1e-2, 1.171, .999},
      {320.12, 1e-2, 45.495, .450},  {320.12, 1e-2, 45.495, .450}, {332.86, 1e-2, 49.836, .339},
      {332.86, 1e-2, 49.836, .339}};
  auto lines = after("*** SYSTEM EIGENVALUES ***", 19);
  std::vector<std::vector<std::string>> table;
  for (const auto& l : lines) {
    std::istringstream in(l);
    std::vector<std::string> t;
    std::string w;
    while (in >> w) t.push_back(w);
    if (t.size() >= 9 && std::isdigit(static_cast<unsigned char>(t[0][0]))) table.push_back(t);
  }
  ASSERT_EQ(table.size(), 16u) << "eigenvalue table rows";
  for (int k = 0; k < 16; ++k) {
    const auto& t = table[static_cast<std::size_t>(k)];
    std::string mode = "complex mode " + std::to_string(k + 1);
    EXPECT_EQ(std::stoi(t[0]), k + 1);
    expect_printed(std::stod(t[3]), rows[k].magnitude, rows[k].magnitude_unit, mode + " magnitude");
    expect_printed(std::stod(t[4]), rows[k].frequency, 1e-3, mode + " frequency");
    expect_printed(std::stod(t[5]), rows[k].damping, 1e-3, mode + " damping ratio");
  }
  // Legible principal u-coordinates.
  EXPECT_EQ(table[0][6] + " " + table[0][7] + " " + table[0][8], "10 16 14");
  EXPECT_EQ(table[15][6] + " " + table[15][7] + " " + table[15][8], "22 19 23");
}

TEST_F(Sp1, EigenvalueThirtyOneAndTrace) {
  EXPECT_TRUE(has("EIGENVALUE NO. 31 = (-1.12901E+02, -3.13128E+02)"));
  EXPECT_TRUE(has("EIGENVALUE NO. 32 = (-1.12901E+02, 3.13128E+02)"));
  EXPECT_TRUE(has("TRACE OF MATRIX = (-2.063962860E+03, 0.)"));
  EXPECT_TRUE(has("THE EIGENVECTORS DIAGONALIZE THE DYNAMIC MATRIX"));
  // The trace is the sum of the 32 eigenvalues (an invariant, independent of the printout).
  const auto& sys = run->json["cases"][2];
  double re = 0, im = 0;
  for (const auto& e : sys["eigenvalues"]) re += e[0].get<double>(), im += e[1].get<double>();
  EXPECT_NEAR(re, sys["trace"][0].get<double>(), 1e-9 * std::fabs(re));
  EXPECT_NEAR(im, 0.0, 1e-9 * std::fabs(re));
}

TEST_F(Sp1, EigenvectorOneScaling) {
  const auto& v = run->json["cases"][2]["u_eigenvectors"][0];
  EXPECT_DOUBLE_EQ(v[9][0].get<double>(), 1.0);  // u10 = 1 + 0i
  EXPECT_DOUBLE_EQ(v[9][1].get<double>(), 0.0);
  // u2 = (-3.07790E-03, 1.02469E-03) in the OCR; we print (-3.07758E-03, 1.02445E-03): the
  // difference is in the digits the OCR confuses (5/9, 8/0, 4/6), so compare to 1e-3 relative.
  EXPECT_NEAR(v[1][0].get<double>(), -3.07790e-3, 1e-3 * 3.0779e-3);
  EXPECT_NEAR(v[1][1].get<double>(), 1.02469e-3, 1e-3 * 1.02469e-3);
}

TEST_F(Sp1, WheelsetForcesAndLags) {
  auto lines = after("ZERO-ORDER FORCE", 4);
  ASSERT_EQ(lines.size(), 4u);
  const char* lag[4] = {".0", "1.778E-02", "1.844E-01", "2.022E-01"};
  const char* u[4] = {"4", "8", "19", "23"};
  for (int k = 0; k < 4; ++k) {
    std::istringstream in(lines[static_cast<std::size_t>(k)]);
    std::vector<std::string> t;
    std::string w;
    while (in >> w) t.push_back(w);
    ASSERT_EQ(t.size(), 6u) << lines[static_cast<std::size_t>(k)];
    EXPECT_EQ(t[0], u[k]);
    EXPECT_EQ(t[1], "2.813E+05");
    EXPECT_EQ(t[5], lag[k]);
  }
}

TEST_F(Sp1, FrequencyResponseAtU10) {
  EXPECT_TRUE(has("WE ARE LOOKING FOR 0 -ORDER RESPONSE AT 3 COORDINATES."));
  EXPECT_TRUE(has("THE FREQUENCY RANGES FROM 1.000E-01 HERTZ TO 1.000E+02 HERTZ CUT INTO 150 DIVISIONS."));
  EXPECT_TRUE(has("DISPL FREQUENCY RESPONSE AT COORDINATE 10 (FREQUENCY IN HERTZ, PHASE IN DEGREES)"));
  auto lines = after("DISPL FREQUENCY RESPONSE AT COORDINATE 10", 3);
  ASSERT_EQ(lines.size(), 3u);
  std::istringstream in(lines[2]);
  std::vector<std::string> t;
  std::string w;
  while (in >> w) t.push_back(w);
  ASSERT_GE(t.size(), 9u) << lines[2];
  EXPECT_EQ(t[0], "1.000E-01");
  EXPECT_EQ(t[1], "1.021E+00");
  EXPECT_EQ(t[2], "4");
  EXPECT_EQ(t[6], "1.096E-01");
  EXPECT_EQ(t[7], "1.025E+00");
  const auto& fr = run->json["cases"][3]["frequency_response"][0];
  EXPECT_EQ(fr["u"], 10);
  ASSERT_EQ(fr["freq_hz"].size(), 151u);
  EXPECT_NEAR(fr["freq_hz"][1].get<double>() / 0.1, std::pow(10.0, 3.0 / 150.0), 1e-12);
}

TEST_F(Sp1, PeriodicInputSummary) {
  EXPECT_TRUE(has("THE PERIOD IS .20000 SECONDS AND THE FUNDAMENTAL FREQUENCY IS 5.0000 HERTZ."));
  EXPECT_TRUE(has("THE RMS AMPLITUDE ABOUT EQUILIBRIUM = 5.77348E-03"));
  EXPECT_TRUE(has("THE MINIMUM AMPLITUDE IS 1.55802E-04 OCCURRING AT .0 SECONDS."));
  EXPECT_TRUE(has("THE MAXIMUM AMPLITUDE IS 1.98442E-02 OCCURRING AT 1.00000E-01 SECONDS."));
  const auto& in = run->json["cases"][3]["periodic"]["input"];
  EXPECT_NEAR(in["a0_over_2"].get<double>(), 1.0e-2, 1e-15);
}

TEST_F(Sp1, TruckMatricesMatchAppendixC) {
  // The second component's (the truck's) matrices, as the listing prints them (1PE10.3).
  auto pos = run->listing.find("COMPONENT 2.00");
  ASSERT_NE(pos, std::string::npos);
  std::string truck = run->listing.substr(pos);
  for (const char* v : {"1.550E+03", "-1.550E+03", "1.333E+04", "8.333E+04", "-6.000E+06", "2.813E+05", "-5.000E+05", "-2.000E+06"})
    EXPECT_NE(truck.find(v), std::string::npos) << v;
}

TEST_F(Sp1, SameDeckGivesByteIdenticalResults) {
  TempFolder again("sp1_again");
  DeckRun second = run_deck("decks/sample1.dat", again.path(), again.path());
  ASSERT_EQ(second.status, 0);
  EXPECT_EQ(second.listing, run->listing);
  nlohmann::json a = run->json, b = second.json;
  EXPECT_EQ(a.dump(), b.dump());
}

}  // namespace
}  // namespace dynalist::testing
