// The deck as the speed sweep sees it (`dynalist sweep`): the wheelset velocity it varies, the
// velocity range it defaults to, and the physical parameters of the records it takes
// eigenvalue sensitivities with respect to.
#pragma once
#include <string>
#include <vector>

#include "dynalist/deck/deck.hpp"

namespace dynalist::request {

// Every wheelset element velocity (COMGEN wheelset cards, TRAIN wheelset card) set to v.
void set_wheelset_velocity(std::vector<deck::Case>& cases, double v);
// True when the deck has at least one wheelset element (otherwise speed changes nothing).
bool has_wheelsets(const std::vector<deck::Case>& cases);

struct VelocityRange {
  double from = 0, to = 0;
};
// The range given, or, when both ends are 0, 0.1x to 2x the deck's first wheelset velocity.
// Throws InputError naming the deck when it has no wheelset velocity to default from.
VelocityRange sweep_range(const deck::Deck& deck, VelocityRange given);

// A physical parameter of the deck records that sensitivities are taken with respect to.
struct DeckParameter {
  std::string name;   // e.g. "case 2 spring 1 stiffness", "case 1 node 2 mass Izz", "case 1 truck_mass"
  int case_index = 0;  // 0-based into Deck::cases
  enum class Kind { spring_stiffness, spring_damping, nodal_mass, train } kind = Kind::spring_stiffness;
  int record = 0;  // spring / nodal-mass card index, or TRAIN parameter index
  int field = 0;   // nodal mass component 0..5
  double value = 0;
};
// Every non-zero COMGEN spring stiffness/damping, nodal mass and TRAIN parameter (not the wheelset).
std::vector<DeckParameter> deck_parameters(const std::vector<deck::Case>& cases);
double& parameter_ref(std::vector<deck::Case>& cases, const DeckParameter& p);

}  // namespace dynalist::request
