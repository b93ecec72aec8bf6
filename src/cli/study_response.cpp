// The response RMS of a study point (study_response.hpp): Segments 1-3 in memory at the speed,
// the system's M.D.F. content as Segment 3 makes it, the Segment 4 case's request with its
// wheelset cards at the speed, and the Segment 4 response.
#include "dynalist/cli/study_response.hpp"

#include <algorithm>
#include <stdexcept>

#include "dynalist/cli/sweep.hpp"
#include "dynalist/core/error.hpp"
#include "dynalist/core/format.hpp"
#include "dynalist/request/shake_request.hpp"
#include "dynalist/request/sweep_parameters.hpp"
#include "dynalist/solve/response.hpp"
#include "dynalist/solve/synthesis.hpp"

namespace dynalist::cli {
namespace {

constexpr std::size_t kNone = static_cast<std::size_t>(-1);

std::size_t response_case(const std::vector<deck::Case>& cases) {
  std::size_t last3 = kNone;
  for (std::size_t i = 0; i < cases.size() && cases[i].ntype != 5; ++i)
    if (cases[i].ntype == 3) last3 = i;
  if (last3 == kNone) return kNone;
  for (std::size_t i = last3 + 1; i < cases.size() && cases[i].ntype != 5; ++i) {
    const deck::Case& c = cases[i];
    if (c.ntype == 1 && c.group && c.group->integer("NFREE") > 0) break;
    if (c.ntype == 4 && c.group) return i;
  }
  return kNone;
}

// "psd", "periodic" or "" (neither is computed).
std::string rms_kind(const deck::Case& c) {
  if (c.group->integer("NPSD") != 0) return "psd";
  if (c.group->integer("NFOUR") > 0) return "periodic";
  return "";
}

// The case's request with every wheelset card after SHAKE at velocity v (PHAS1 = distance / v).
request::ShakeRequest shake_at(const deck::Case& c, double v, int nu) {
  std::vector<deck::WheelsetForceCard> cards = c.wheelsets;
  for (deck::WheelsetForceCard& w : cards) w.velocity = v;
  return request::shake_request(*c.group, cards, nu);
}

}  // namespace

std::size_t study_response_case(const deck::Deck& deck) {
  const std::size_t k = response_case(deck.cases);
  if (k == kNone)
    throw InputError(SourceLoc{deck.name, 0, 0},
                     "--look needs a Segment 4 (NTYPE=4) case after the deck's last Segment 3 case; the deck has none");
  return k;
}

std::string study_rms_of(const deck::Deck& deck) {
  const deck::Case& c = deck.cases[study_response_case(deck)];
  std::string of = rms_kind(c);
  if (of.empty())
    throw InputError(c.group->loc(), "--look: this Segment 4 case computes no response RMS; it needs NPSD (random "
                                     "response) or NFOUR (periodic response)");
  return of;
}

void check_study_response(const deck::Deck& deck, const std::vector<int>& look, double v) {
  const deck::Case& c = deck.cases[study_response_case(deck)];
  study_rms_of(deck);
  std::vector<deck::Case> at = deck.cases;
  request::set_wheelset_velocity(at, v);
  Diagnostics quiet;  // the run's own warnings are shown once, by the command
  const int nu = synthesize_deck(at, quiet).system.nu;
  for (int u : look)
    if (u < 1 || u > nu)
      throw InputError(SourceLoc{"--look", 0, 0}, "u" + std::to_string(u) + " is not a system u-coordinate: the system has u1 to u" +
                                                      std::to_string(nu));
  const request::ShakeRequest shake = shake_at(c, v, nu);
  const solve::ForceDistribution& f = shake.request.forces;
  for (std::size_t j = 0; j < f.u.size(); ++j) {
    const bool from_card = std::any_of(shake.wheelsets.begin(), shake.wheelsets.end(),
                                       [&](const deck::WheelsetForceCard& w) { return w.u - 1 == f.u[j]; });
    if (f.phas1(static_cast<Eigen::Index>(j)) != 0.0 && !from_card)
      throw InputError(c.group->loc_of("PHAS1", static_cast<long>(j) + 1),
                       "--at-speed: PHAS1(" + std::to_string(j + 1) +
                           ") is a time lag at the deck's own speed; give it on a wheelset card after SHAKE (velocity "
                           "and distance, the other fields blank) so that it follows the speed");
  }
}

std::vector<double> response_rms(const std::vector<deck::Case>& cases, double v, const std::vector<int>& look) {
  const std::size_t k = response_case(cases);
  if (k == kNone) throw std::logic_error("response_rms: a deck without a Segment 4 case (check_study_response first)");
  std::vector<deck::Case> at = cases;
  request::set_wheelset_velocity(at, v);
  Diagnostics quiet;  // the warnings of the normal run; not repeated at every point
  const DeckSystem d = evaluate_deck(at, quiet);
  std::vector<std::string> warnings;
  const solve::ModalData mdf = solve::system_modal_data(d.system, d.modes, warnings);
  request::ShakeRequest shake = shake_at(at[k], v, mdf.nu);
  shake.request.look.clear();
  for (int u : look) shake.request.look.push_back(u - 1);
  const solve::ResponseResult result = solve::compute_response(mdf, shake.request);
  solve::check_finite(result, "case " + std::to_string(k + 1) + " at velocity " + format_double("%.6g", v));
  std::vector<double> rms;
  if (rms_kind(at[k]) == "psd")
    for (const solve::PsdCurve& c : result.psd) rms.push_back(c.rms);
  else
    for (const solve::PeriodicCurve& c : result.periodic) rms.push_back(c.rms);
  return rms;
}

}  // namespace dynalist::cli
