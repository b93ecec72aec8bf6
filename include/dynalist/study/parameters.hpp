// The deck values a parameter study can vary, by name: the speed sweep's sensitivity parameters
// ("case 2 spring 1 stiffness", "case 1 node 2 mass Izz", "case 1 truck_mass"), the wheelset card
// fields ("case 2 wheelset 1 cone", and of the force cards after SHAKE, "case 4 wheelset 1 cone")
// and the real namelist elements of a case
// ("case 3 COMPO STIFF(1,2)"). A '*' in place of a number selects every match. No physics here.
#pragma once
#include <string>
#include <vector>

#include "dynalist/core/location.hpp"
#include "dynalist/deck/deck.hpp"
#include "dynalist/request/sweep_parameters.hpp"

namespace dynalist::study {

struct Parameter {
  std::string name;
  double value = 0;  // the deck's value
  enum class Kind { record, wheelset, namelist } kind = Kind::record;
  request::DeckParameter record;  // Kind::record: a sensitivity parameter of the sweep
  int case_index = 0;             // 0-based into the deck's cases
  int wheelset = 0;               // Kind::wheelset: 0-based COMGEN wheelset card (0 for TRAIN) or
                                  // wheelset card after SHAKE (a Segment 4 case)
  int field = 0;                  // Kind::wheelset: 0 gauge, 1 radius, 2 cone, 3 creep
  std::string group, variable;    // Kind::namelist: "COMPO", "STIFF"
  long i = 1, j = 1;              // Kind::namelist: 1-based subscripts
};

// Every parameter the deck has, case by case: the sensitivity parameters, the wheelset card
// fields, then every real namelist element the case assigns (group by group, in subscript order).
std::vector<Parameter> deck_parameters(const std::vector<deck::Case>& cases);

// What `name` selects: the one parameter of that name, every parameter a '*' name matches ('*'
// stands for a whole number), or a real namelist element the case could assign but does not.
// Throws InputError at `where` listing the deck's parameters when nothing matches.
std::vector<Parameter> resolve(const std::vector<deck::Case>& cases, const std::string& name, const SourceLoc& where);

// Sets the parameter's deck value.
void apply(std::vector<deck::Case>& cases, const Parameter& p, double value);

// True when `name` is `pattern` with each '*' replaced by a whole number (one or more digits).
bool matches(const std::string& pattern, const std::string& name);

}  // namespace dynalist::study
