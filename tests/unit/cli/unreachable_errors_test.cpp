// Input errors no bad deck can show (docs/errors.md says why for each): the deck reader or an
// earlier request check reports first, or they belong to the sweep command or to library callers.
// Each is forced here through the library the way the program calls it.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "dynalist/cli/driver.hpp"
#include "dynalist/request/shake_request.hpp"
#include "dynalist/cli/strict_limits.hpp"
#include "dynalist/cli/sweep.hpp"
#include "dynalist/deck/deck.hpp"
#include "dynalist/deck/variables.hpp"
#include "dynalist/solve/component_modes.hpp"
#include "dynalist/solve/response.hpp"
#include "dynalist/solve/synthesis.hpp"
#include "support/temp_folder.hpp"

namespace dynalist::cli {
namespace {

template <class F>
std::string error_of(F&& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "no error";
}

deck::Deck parse(const std::string& text) {
  Diagnostics diags;
  return deck::parse_deck(text, "t.dat", diags);
}

void set(deck::GroupValues& g, const std::string& name, double v) {
  g.array(*deck::find_variable(g.group(), name)).elements[{1, 1}] = deck::Element{v, g.loc()};
}

const std::string kOneDof =
    " T\n $START NTYPE=1,$END\n $COMPO COMNAM=1.00,NU=1,NCON=0,NFREE=1,\n AMASS(1,1)=1.,STIFF(1,1)=4.,PHI(1,1)=1.,$END\n";

// ---- sweep: the sweep's own requests ----

// The main program gives "(tape 11); delete it first ..." for the same deck (a bad deck shows it).
TEST(UnreachableCli, SweepOfADuplicateComponent) {
  const std::vector<deck::Case> cases =
      parse(kOneDof + " $START NTYPE=1,NEWTAP=1,$END\n $COMPO COMNAM=1.00,NU=1,NCON=1,NFREE=0,$END\n"
                      " $START NTYPE=3,$END\n $SYN NCOMP=1,PRENAM(1)=1.,$END\n $START NTYPE=5,$END\n")
          .cases;
  Diagnostics diags;
  EXPECT_EQ(error_of([&] { evaluate_deck(cases, diags); }), "component 1.00 is already on the component data file");
}

std::string sweep_output(const std::string& deck_text, const std::vector<std::string>& extra) {
  const dynalist::testing::TempFolder folder("dynalist_unreachable_sweep");
  const std::string path = folder / "deck.dat";
  std::ofstream(path) << deck_text;
  std::vector<std::string> args{path};
  args.insert(args.end(), extra.begin(), extra.end());
  std::ostringstream out, err;
  const int status = run_sweep_command(args, out, err);
  return std::to_string(status) + " " + err.str();
}

TEST(UnreachableCli, SweepRequestsTheDeckCannotAnswer) {
  const std::string no_syn = kOneDof + " $START NTYPE=5,$END\n";
  const std::string e1 = sweep_output(no_syn, {});
  EXPECT_EQ(e1.rfind("1 ", 0), 0U) << e1;
  EXPECT_NE(e1.find("give --from and --to: the deck has no wheelset velocity"), std::string::npos) << e1;
  const std::string e2 = sweep_output(no_syn, {"--from", "1", "--to", "2"});
  EXPECT_EQ(e2.rfind("1 ", 0), 0U) << e2;
  EXPECT_NE(e2.find("the deck has no Segment 3 (NTYPE=3) case to sweep"), std::string::npos) << e2;
}

// ---- SHAKE: the case driver refuses a negative NWHEEL first ----

TEST(UnreachableCli, NegativeNwheel) {
  deck::Case c = parse(" T\n $START NTYPE=4,$END\n $SHAKE NAXLE=0,$END\n $START NTYPE=5,$END\n").cases.at(0);
  set(*c.group, "NWHEEL", -1);
  EXPECT_EQ(error_of([&] { request::shake_request(*c.group, c.wheelsets, 1); }), "NWHEEL must not be negative");
}

// ---- Segment 4 library guards: shake_request has checked all of these, so what reaches the
// solver is a caller's mistake, a numerical error against the system ----

TEST(UnreachableCli, ResponseRequestGuards) {
  model::ComponentModel m;
  m.name = 1.0;
  m.nu = 1;
  m.nfree = 1;
  m.mass = Mat::Constant(1, 1, 1.0);
  m.damping = Mat::Zero(1, 1);
  m.stiffness = Mat::Constant(1, 1, 4.0);
  m.phi = Mat::Constant(1, 1, 1.0);
  const solve::ModalData mdf = solve::component_modal_data(m, solve::solve_component(m));
  auto error = [&](void (*change)(solve::ResponseRequest&)) {
    solve::ResponseRequest rq;
    rq.forces.u = {0};
    rq.look = {0};
    rq.omin = 1;
    rq.omax = 10;
    rq.nfreq = 5;
    change(rq);
    try {
      solve::compute_response(mdf, rq);
    } catch (const NumericalError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_EQ(error([](solve::ResponseRequest& r) { r.forces.u = {4}; }), "invalid response request: force coordinate u5 outside 1..1");
  EXPECT_EQ(error([](solve::ResponseRequest& r) { r.look = {2}; }), "invalid response request: response coordinate u3 outside 1..1");
  EXPECT_EQ(error([](solve::ResponseRequest& r) { r.forces.forc0 = Vec::Ones(2); }), "invalid response request: force coefficients do not match LAXLE");
  EXPECT_EQ(error([](solve::ResponseRequest& r) { r.kind = 3; }), "invalid response request: KIND must be 0, 1 or 2");
  EXPECT_EQ(error([](solve::ResponseRequest& r) { r.omin = 0; }), "invalid response request: frequency range needs 0 < OMIN < OMAX");
  EXPECT_EQ(error([](solve::ResponseRequest& r) {
              r.nfreq = 0;
              r.psd = true;
            }),
            "invalid response request: PSD or sine response needs NFREQ > 0");
  EXPECT_EQ(error([](solve::ResponseRequest& r) { r.nfour = 3; }), "invalid response request: periodic response needs PERIOD > 0");
}

// ---- SYN library checks: syn_request has checked these ----

TEST(UnreachableCli, SynthesisChecksBehindTheSynRequest) {
  model::ComponentModel m;
  m.name = 1.0;
  m.nu = 1;
  m.ncon = 1;
  m.mass = m.damping = m.stiffness = Mat::Zero(1, 1);
  m.phi = Mat::Constant(1, 1, 1.0);
  std::vector<solve::ComponentData> cdf(1);
  cdf[0].model = m;
  solve::SynthesisInput in;
  auto first = [&] {
    const auto p = solve::check_synthesis(cdf, in);
    return p.empty() ? std::string("no problem") : p.front().message;
  };
  EXPECT_EQ(first(), "no components are to be assembled (NCOMP = 0)");
  in.components = {0};
  in.g = Mat::Constant(1, 1, 1.0);
  EXPECT_EQ(first(), "KDEP names 0 dependent p-coordinates but NROWG = 1: each constraint row must eliminate one p-coordinate");
}

// ---- --strict-limits: an option, so the bad-deck walk (default options) cannot show it ----

TEST(UnreachableCli, StrictLimitsRefuseBeyondTheSection26Limits) {
  const deck::Case c = parse(" T\n $START NTYPE=1,$END\n $COMPO COMNAM=1.00,NU=51,NCON=1,NFREE=0,$END\n $START NTYPE=5,$END\n")
                           .cases.at(0);
  const std::string e = error_of([&] { check_legacy_limits(c); });
  EXPECT_NE(e.find("NU = 51 exceeds the 1976 program limit of 50 (Section 2.6; drop --strict-limits to lift it)"),
            std::string::npos)
      << e;
}

}  // namespace
}  // namespace dynalist::cli
