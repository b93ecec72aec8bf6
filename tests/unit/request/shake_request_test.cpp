// SHAKE namelist + wheelset cards -> ResponseRequest; each validation error at its element.
#include <gtest/gtest.h>

#include "dynalist/request/shake_request.hpp"
#include "dynalist/core/error.hpp"
#include "dynalist/deck/deck.hpp"

namespace dynalist::request {
namespace {

// Parses "title / START NTYPE=4 / <shake> / <cards> / START NTYPE=5" and builds the request.
ShakeRequest from_deck(const std::string& shake, const std::string& cards = "", int nu = 23) {
  const std::string text = " SHAKE TEST\n $START NTYPE=4,$END\n" + shake + "\n" + cards + " $START NTYPE=5,$END\n";
  Diagnostics diags;
  const deck::Deck d = deck::parse_deck(text, "t.dat", diags);
  EXPECT_GE(d.cases.size(), 1u);
  const deck::Case& c = d.cases.at(0);
  EXPECT_TRUE(c.group.has_value());
  return shake_request(*c.group, c.wheelsets, nu);
}

// The error message and its card:column.
std::string error_of(const std::string& shake, const std::string& cards = "", int nu = 23) {
  try {
    from_deck(shake, cards, nu);
  } catch (const InputError& e) {
    return e.formatted();
  }
  return "no error";
}

const std::string kWheelsets =
    "    4       5.0 1.3333333       .05     1.5E6      450.        0.\n"
    "    8       5.0 1.3333333       .05     1.5E6      450.        8.\n";

TEST(ShakeRequest, SampleProblemStyleWheelsetsGenerateForcesAndLags) {
  const ShakeRequest s = from_deck(
      " $SHAKE NAXLE=3,NWHEEL=2,LAXLE(1)=4,8,12,FORC0(3)=7.,LOOK(1)=10,11,NLOOK=2,\n"
      " NPLOT(1)=1,0,OMIN=0.1,OMAX=100,NFREQ=150,NFOUR=25,PERIOD=.2,NTIME=3,\n"
      " WAVE(1)=0,.02,0,TIME(1)=0,.1,.2,$END",
      kWheelsets);
  const solve::ResponseRequest& rq = s.request;
  ASSERT_EQ(rq.forces.u, (std::vector<int>{3, 7, 11}));
  EXPECT_NEAR(rq.forces.forc0(0), 2 * 1.5e6 * 0.05 * 2.5 / 1.3333333, 1e-6);
  EXPECT_NEAR(rq.forces.forc0(1), rq.forces.forc0(0), 1e-9);
  EXPECT_EQ(rq.forces.forc0(2), 7.0);  // not a wheelset: as given
  EXPECT_EQ(rq.forces.phas1(0), 0.0);
  EXPECT_NEAR(rq.forces.phas1(1), 8.0 / 450.0, 1e-15);  // 1.778E-02, Appendix C
  EXPECT_EQ(rq.look, (std::vector<int>{9, 10}));
  EXPECT_EQ(s.plot, (std::vector<int>{1, 0}));
  EXPECT_EQ(rq.nfreq, 150);
  EXPECT_TRUE(rq.static_correction);  // KONVS defaults to 1
  EXPECT_EQ(rq.nfour, 25);
  EXPECT_EQ(s.ntime, 3);
  ASSERT_EQ(rq.wave.size(), 3);
  EXPECT_EQ(rq.wave(1), 0.02);
}

TEST(ShakeRequest, LagOnlyCardSetsOnlyPhas1) {
  const ShakeRequest s = from_deck(" $SHAKE NAXLE=1,NWHEEL=1,LAXLE(1)=5,FORC0(1)=3.,NLOOK=1,LOOK(1)=5,$END",
                                   "    5                                              100.       25.\n");
  EXPECT_EQ(s.request.forces.forc0(0), 3.0);
  EXPECT_NEAR(s.request.forces.phas1(0), 0.25, 1e-15);
}

TEST(ShakeRequest, ValidationErrorsPointAtTheElement) {
  // LAXLE outside 1..NUNCOT: the card and column of LAXLE(2).
  EXPECT_NE(error_of(" $SHAKE NAXLE=2,LAXLE(1)=4,24,NLOOK=1,LOOK(1)=1,$END").find(
                "LAXLE(2) = 24 is not a system u-coordinate (1..23)"),
            std::string::npos);
  EXPECT_NE(error_of(" $SHAKE NAXLE=1,LAXLE(1)=4,NLOOK=1,LOOK(1)=0,$END").find("LOOK(1) = 0 is not a system u-coordinate"),
            std::string::npos);
  EXPECT_NE(error_of(" $SHAKE NAXLE=3,LAXLE(1)=4,8,NLOOK=1,LOOK(1)=1,$END").find("NAXLE = 3 but LAXLE has 2 entries"),
            std::string::npos);
  EXPECT_NE(error_of(" $SHAKE NAXLE=1,LAXLE(1)=4,NLOOK=1,LOOK(1)=1,2,$END").find("LOOK(2) given but NLOOK = 1"),
            std::string::npos);
  const std::string base = " $SHAKE NAXLE=1,LAXLE(1)=4,NLOOK=1,LOOK(1)=1,\n ";
  EXPECT_NE(error_of(base + "NFREQ=10,OMIN=0.,OMAX=10.,$END").find("OMIN = 0 must be greater than zero"), std::string::npos);
  EXPECT_NE(error_of(base + "NFREQ=10,OMIN=1.,OMAX=1.,$END").find("OMAX = 1 must be greater than OMIN = 1"),
            std::string::npos);
  EXPECT_NE(error_of(base + "NFREQ=10,OMIN=1.,OMAX=10.,KIND=3,$END").find("KIND = 3 must be 0, 1 or 2"), std::string::npos);
  const std::string freq = base + "NFREQ=10,OMIN=1.,OMAX=10.,\n ";
  EXPECT_NE(error_of(freq + "NPSD=2,CYCLS(1)=5.,1.,AMP(1)=1.,1.,$END").find("CYCLS must increase"), std::string::npos);
  EXPECT_NE(error_of(freq + "NPSD=2,CYCLS(1)=0.,20.,AMP(1)=1.,1.,$END").find("CYCLS(1) = 0 must be greater than zero"),
            std::string::npos);
  EXPECT_NE(error_of(freq + "NPSD=2,CYCLS(1)=2.,20.,AMP(1)=1.,1.,$END").find("CYCLS(1) = 2 must not exceed OMIN = 1"),
            std::string::npos);
  EXPECT_NE(error_of(freq + "NSINE=2,CYCLS(1)=1.,5.,AMP(1)=1.,1.,$END").find("CYCLS(2) = 5 must not be below OMAX = 10"),
            std::string::npos);
  EXPECT_NE(error_of(freq + "NPSD=2,NSINE=2,CYCLS(1)=1.,10.,AMP(1)=1.,1.,$END").find("NPSD and NSINE must not both"),
            std::string::npos);
  EXPECT_NE(error_of(base + "NFOUR=5,PERIOD=0.,$END").find("PERIOD = 0 must be greater than zero"), std::string::npos);
  EXPECT_NE(error_of(base + "NFOUR=5,PERIOD=1.,NTIME=3,TIME(1)=0.,.6,.5,WAVE(1)=0,1,0,$END").find("TIME must increase"),
            std::string::npos);
  EXPECT_NE(error_of(base + "NFOUR=5,PERIOD=1.,NTIME=2,TIME(1)=0.,.5,WAVE(1)=0,1,$END").find(
                "TIME(2) = 0.5 must equal PERIOD = 1"),
            std::string::npos);
  EXPECT_NE(error_of(base + "NFOUR=5,PERIOD=1.,NTIME=2,TIME(1)=.1,1.,WAVE(1)=0,1,$END").find("TIME(1) = 0.1 must be 0"),
            std::string::npos);
}

// Every circular frequency W = 2 pi f Segment 4 evaluates needs DBL_MIN <= W^2 <= DBL_MAX: the
// bounds in Hz are sqrt(DBL_MIN) / 2 pi = 2.374E-155 and sqrt(DBL_MAX) / 2 pi = 2.134E+153; for
// PERIOD with NFOUR = 5 harmonics, 2 pi 5 / sqrt(DBL_MAX) = 2.343E-153 and 2 pi / sqrt(DBL_MIN)
// = 4.212E+154. Values just inside each bound pass, just outside are refused at the element.
TEST(ShakeRequest, FrequenciesWhoseSquaresLeaveTheDoubleRangeAreRefused) {
  const std::string base = " $SHAKE NAXLE=1,LAXLE(1)=4,NLOOK=1,LOOK(1)=1,\n ";
  EXPECT_EQ(error_of(base + "NFREQ=10,OMIN=2.38E-155,OMAX=10.,$END"), "no error");
  EXPECT_EQ(error_of(base + "NFREQ=10,OMIN=2.37E-155,OMAX=10.,$END"),
            "t.dat:4:16: error: OMIN = 2.37e-155 is too small: (2 pi OMIN)^2 underflows (OMIN must be at least 2.374E-155 Hz)");
  EXPECT_EQ(error_of(base + "NFREQ=10,OMIN=1.,OMAX=2.13E153,$END"), "no error");
  EXPECT_EQ(error_of(base + "NFREQ=10,OMIN=1.,OMAX=2.14E153,$END"),
            "t.dat:4:24: error: OMAX = 2.14e+153 is too large: (2 pi OMAX)^2 overflows (OMAX must be at most 2.134E+153 Hz)");
  EXPECT_EQ(error_of(base + "NFOUR=5,PERIOD=2.35E-153,$END"), "no error");
  EXPECT_EQ(error_of(base + "NFOUR=5,PERIOD=2.34E-153,$END"),
            "t.dat:4:17: error: PERIOD = 2.34e-153 is too small: the highest harmonic's (2 pi NFOUR / PERIOD)^2 overflows "
            "(PERIOD must be at least 2.343E-153 for NFOUR = 5)");
  EXPECT_EQ(error_of(base + "NFOUR=5,PERIOD=4.21E154,$END"), "no error");
  EXPECT_EQ(error_of(base + "NFOUR=5,PERIOD=4.22E154,$END"),
            "t.dat:4:17: error: PERIOD = 4.22e+154 is too large: the fundamental's (2 pi / PERIOD)^2 underflows "
            "(PERIOD must be at most 4.212E+154)");
}

// A positive TIME step below DBL_EPSILON x PERIOD is rounding; a step of exactly that passes and
// equal times (a jump) pass.
TEST(ShakeRequest, TimeStepsBelowTheRoundingOfTheTimesAreRefused) {
  const std::string base = " $SHAKE NAXLE=1,LAXLE(1)=4,NLOOK=1,LOOK(1)=1,NFOUR=5,PERIOD=1.,NTIME=4,\n ";
  EXPECT_EQ(error_of(base + "TIME(1)=0.,.5,.5,1.,WAVE(1)=0,1,0,0,$END"), "no error");
  EXPECT_EQ(error_of(base + "TIME(1)=0.,.5,.5000000000000002,1.,WAVE(1)=0,1,0,0,$END"), "no error");
  EXPECT_EQ(error_of(base + "TIME(1)=0.,.5,.5000000000000001,1.,WAVE(1)=0,1,0,0,$END"),
            "t.dat:4:16: error: TIME(3) - TIME(2) = 1.110E-16 is below the rounding of the times "
            "(DBL_EPSILON x PERIOD = 2.220E-16): give equal times for a jump");
}

TEST(ShakeRequest, ErrorLocationIsTheElementsCard) {
  const std::string e = error_of(" $SHAKE NAXLE=1,LAXLE(1)=4,NLOOK=1,\n LOOK(1)=99,$END");
  EXPECT_EQ(e.rfind("t.dat:4:", 0), 0u) << e;  // card 4 holds LOOK
}

TEST(ShakeRequest, WheelsetCardErrors) {
  // The card's u must be named in LAXLE; the error points at that card.
  const std::string e = error_of(" $SHAKE NAXLE=1,NWHEEL=1,LAXLE(1)=5,NLOOK=1,LOOK(1)=1,$END",
                                 "    6       5.0 1.3333333       .05     1.5E6      450.        0.\n");
  EXPECT_NE(e.find("t.dat:4"), std::string::npos) << e;
  EXPECT_NE(e.find("wheelset card coordinate u6 is not named in LAXLE"), std::string::npos) << e;
}

TEST(ShakeRequest, FewerWheelsetCardsThanNwheel) {
  // Build the group directly: the deck reader would already stop at the deck's end.
  const std::string text = " T\n $START NTYPE=4,$END\n $SHAKE NAXLE=1,NWHEEL=1,LAXLE(1)=5,NLOOK=1,LOOK(1)=1,$END\n" +
                           std::string("    5       5.0 1.3333333       .05     1.5E6      450.        0.\n") +
                           " $START NTYPE=5,$END\n";
  Diagnostics diags;
  const deck::Deck d = deck::parse_deck(text, "t.dat", diags);
  try {
    shake_request(*d.cases.at(0).group, {}, 23);
    FAIL();
  } catch (const InputError& err) {
    EXPECT_NE(std::string(err.what()).find("NWHEEL = 1 but only 0 wheelset cards follow SHAKE"), std::string::npos);
  }
}

}  // namespace
}  // namespace dynalist::request
