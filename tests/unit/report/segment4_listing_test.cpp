// Segment 4 listing lines against Appendix C's wording and values; JSON fields.
#include <gtest/gtest.h>

#include <sstream>

#include "dynalist/report/fortran_format.hpp"
#include "dynalist/report/json_response.hpp"
#include "dynalist/report/segment4_listing.hpp"

namespace dynalist::report {
namespace {

// A 1-DOF oscillator at u10 as modal data (two conjugate modes), so real results are printed.
solve::ModalData oscillator() {
  solve::ModalData d;
  d.nu = 23;
  const double m = 1, c = 2, k = 400;
  const cplx disc = std::sqrt(cplx(c * c - 4 * m * k, 0));
  const cplx l1 = (-c - disc) / (2 * m), l2 = (-c + disc) / (2 * m), r = 1.0 / (m * (l1 - l2));
  d.eigenvalues.resize(2);
  d.eigenvalues << l1, l2;
  d.u_vectors = CMat::Zero(23, 2);
  d.u_vectors.row(9).setOnes();
  d.force_projection = CMat::Zero(2, 23);
  d.force_projection(0, 3) = r;
  d.force_projection(1, 3) = -r;
  return d;
}

struct Printed {
  solve::ResponseRequest rq;
  solve::ResponseResult result;
  std::vector<deck::WheelsetForceCard> cards;
  std::string text;
};

Printed sample_problem_like() {
  Printed p;
  p.rq.forces.u = {3};
  p.rq.forces.forc0 = Vec::Constant(1, 2.8125e5);
  p.rq.forces.forc1 = p.rq.forces.forc2 = p.rq.forces.phas0 = Vec::Zero(1);
  p.rq.forces.phas1 = Vec::Constant(1, 1.778e-2);
  p.rq.look = {9};
  p.rq.omin = 0.1;
  p.rq.omax = 100;
  p.rq.nfreq = 150;
  p.rq.nfour = 25;
  p.rq.period = 0.2;
  p.rq.wave_time = Vec(3);
  p.rq.wave_time << 0, 0.1, 0.2;
  p.rq.wave = Vec(3);
  p.rq.wave << 0, 0.02, 0;
  deck::WheelsetForceCard w;
  w.u = 4;
  w.gauge = 5;
  w.radius = 1.3333333;
  w.cone_angle = 0.05;
  w.creep = 1.5e6;
  w.velocity = 450;
  w.distance = 8;
  p.cards = {w};
  p.result = solve::compute_response(oscillator(), p.rq);
  std::ostringstream os;
  Listing out(os);
  print_segment4(out, {&p.rq, &p.cards, 3, &p.result});
  p.text = os.str();
  return p;
}

bool has_line(const std::string& text, const std::string& line) {
  std::istringstream in(text);
  for (std::string l; std::getline(in, l);) {
    while (!l.empty() && l.back() == ' ') l.pop_back();
    if (l == line) return true;
  }
  return false;
}

TEST(Segment4Listing, HeadersAndAppendixCSentences) {
  const Printed p = sample_problem_like();
  const std::string& t = p.text;
  EXPECT_TRUE(has_line(t, " *** SYSTEM RESPONSE ***")) << t.substr(0, 400);
  EXPECT_TRUE(has_line(t, " THE NUMBER OF PHYSICAL COORDINATES HAVING APPLIED FORCES = 1"));
  EXPECT_TRUE(has_line(t, " FORCES FOR LATERAL WHEELSETS AND PHASE LAGS ARE BEING GENERATED"));
  EXPECT_TRUE(has_line(t, " WE ARE LOOKING FOR 0 -ORDER RESPONSE AT 1 COORDINATES."));
  EXPECT_TRUE(has_line(t, " THE FREQUENCY RANGES FROM 1.000E-01 HERTZ TO 1.000E+02 HERTZ CUT INTO 150 DIVISIONS."));
  EXPECT_TRUE(has_line(t, " DISPL FREQUENCY RESPONSE AT COORDINATE 10 (FREQUENCY IN HERTZ, PHASE IN DEGREES)"));
  EXPECT_TRUE(has_line(t, " SYSTEM RESPONSE TO A PERIODIC INPUT IS BEING COMPUTED."));
  EXPECT_TRUE(has_line(t, " THE PERIOD IS .20000 SECONDS AND THE FUNDAMENTAL FREQUENCY IS 5.0000 HERTZ."));
  EXPECT_TRUE(has_line(t, " THE PERIODIC EXCITATION HAS BEEN GIVEN AS A FUNCTION OF TIME OVER ONE PERIOD AT 3 POINTS."));
  EXPECT_TRUE(has_line(t, " THE PERIODIC EXCITATION IS BEING APPROXIMATED AS A FOURIER SERIES HAVING 25 TERMS."));
  // Appendix C's input-series values (the manual's printout of Sample Problem 1).
  EXPECT_TRUE(has_line(t, " THE RMS AMPLITUDE ABOUT EQUILIBRIUM = 5.77348E-03"));
  EXPECT_TRUE(has_line(t, " THE MINIMUM AMPLITUDE IS 1.55802E-04 OCCURRING AT .0 SECONDS."));
  EXPECT_TRUE(has_line(t, " THE MAXIMUM AMPLITUDE IS 1.98442E-02 OCCURRING AT 1.00000E-01 SECONDS."));
  // The forces table: the generated FORC0 and the lag in 1PE10.3.
  EXPECT_NE(t.find("2.813E+05"), std::string::npos);
  EXPECT_NE(t.find("1.778E-02"), std::string::npos);
}

TEST(Segment4Listing, FrequencyTableReadsAcrossFourGroupsPerLine) {
  const Printed p = sample_problem_like();
  std::istringstream in(p.text);
  std::string l;
  while (std::getline(in, l) && l.find("DISPL FREQUENCY RESPONSE") == std::string::npos) {
  }
  std::getline(in, l);  // blank
  std::getline(in, l);  // header
  EXPECT_EQ(l.substr(0, 28), "   FREQUENCY AMPLITUDE PHASE");
  std::getline(in, l);
  const solve::FrequencyCurve& c = p.result.frequency[0];
  // Second group on the first line is the second frequency (1.047E-01).
  EXPECT_EQ(l.substr(2, 10), fmt_1pe(c.freq_hz(0), 10, 3));
  EXPECT_EQ(l.substr(30, 10), " 1.047E-01");
  EXPECT_EQ(l.size(), 4u * 28u);
  const long lag = std::lround(solve::phase_lag_degrees(c.response(1)));
  EXPECT_EQ(l.substr(50, 6), fmt_i(lag, 6));
}

TEST(JsonResponse, FieldsMatchTheResult) {
  const Printed p = sample_problem_like();
  const nlohmann::json j = response_json(p.rq, p.result);
  EXPECT_EQ(j["kind"], "displacement");
  ASSERT_EQ(j["frequency_response"].size(), 1u);
  EXPECT_EQ(j["frequency_response"][0]["u"], 10);
  EXPECT_EQ(j["frequency_response"][0]["freq_hz"].size(), 151u);
  EXPECT_DOUBLE_EQ(j["frequency_response"][0]["amplitude"][5].get<double>(), std::abs(p.result.frequency[0].response(5)));
  EXPECT_NEAR(j["periodic"]["input"]["rms"].get<double>(), 5.77348e-3, 5e-9);
  EXPECT_EQ(j["periodic"]["response"][0]["u"], 10);
  EXPECT_EQ(j["periodic"]["response"][0]["time"].size(), 101u);
}

}  // namespace
}  // namespace dynalist::report
