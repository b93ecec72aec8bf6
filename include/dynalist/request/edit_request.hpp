// EDITT namelist values -> a Segment 2 edit (manual Sections 2.2, 3.3): delete one component by
// name, or keep listed modes per component. Every error is an InputError at the offending
// NMODE2(i) / MODES(k,i) / DELETE element.
#pragma once
#include <vector>

#include "dynalist/core/error.hpp"
#include "dynalist/deck/group_values.hpp"
#include "dynalist/solve/synthesis.hpp"

namespace dynalist::request {

struct EditRequest {
  bool delete_component = false;  // DELETE given (non-zero)
  double delete_name = 0.0;
  std::vector<std::vector<int>> keep;  // per C.D.F. component, 1-based mode numbers (when not deleting)
};

// cdf: the latest C.D.F. the edit applies to. Warnings (ignored entries) go to diags.
EditRequest edit_request(const deck::GroupValues& editt, const std::vector<solve::ComponentData>& cdf,
                         Diagnostics& diags);
// The checks of edit_request that need the components' names and number only, not their modes
// (--check, where the modes are not solved): everything but the mode numbers against the modes.
void check_edit(const deck::GroupValues& editt, const std::vector<solve::ComponentData>& cdf);

}  // namespace dynalist::request
