// SHAKE namelist values + the wheelset force cards -> a Segment 4 response request
// (manual Section 3.3 SHAKE, Section 3.6, Appendix A). Every check is an InputError at the
// element (or card) that is wrong.
#pragma once
#include <optional>
#include <vector>

#include "dynalist/deck/fixed_inputs.hpp"
#include "dynalist/deck/group_values.hpp"
#include "dynalist/solve/response.hpp"

namespace dynalist::request {

struct ShakeRequest {
  solve::ResponseRequest request;  // 0-based coordinates
  std::vector<int> plot;           // NPLOT per LOOK entry (1 = plot)
  // Wheelset cards as read (for the listing); their FORC0/PHAS1 are already in request.forces.
  std::vector<deck::WheelsetForceCard> wheelsets;
  int ntime = 0;                   // NTIME (0 = Fourier coefficients given)
};

// nu = NUNCOT of the system on the M.D.F.
ShakeRequest shake_request(const deck::GroupValues& shake, const std::vector<deck::WheelsetForceCard>& wheelsets,
                           int nu);
// The same checks when the system's size may not be known (--check with a TAPE12 from an earlier
// run): without nu, LAXLE and LOOK are only checked to be at least 1.
void check_shake(const deck::GroupValues& shake, const std::vector<deck::WheelsetForceCard>& wheelsets,
                 std::optional<int> nu);

}  // namespace dynalist::request
