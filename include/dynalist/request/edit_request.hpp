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
// The checks of edit_request without the components' modes (--check, where the modes are not
// solved): against the names and number of the components, and, given `modes_on_file` (the
// number of modes each has on the C.D.F.), the mode numbers against those counts. Returns the
// request, whose keep lists say how many modes each component keeps.
EditRequest check_edit(const deck::GroupValues& editt, const std::vector<solve::ComponentData>& cdf,
                       const std::vector<int>* modes_on_file = nullptr);

}  // namespace dynalist::request
