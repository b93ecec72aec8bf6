// Segment 2 printout: what the edit did to the component data file.
#pragma once
#include <vector>

#include "dynalist/report/listing.hpp"
#include "dynalist/solve/component_modes.hpp"

namespace dynalist::report {

// "COMPONENT 2.00 HAS BEEN DELETED FROM THE COMPONENT DATA FILE"
void print_deletion(Listing& out, double name);
// Per component of the edited file: its name, how many modes it retains and their Segment 1
// numbers.
void print_mode_edit(Listing& out, const std::vector<solve::ComponentData>& edited);

}  // namespace dynalist::report
