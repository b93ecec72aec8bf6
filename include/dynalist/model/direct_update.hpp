// Pieces of the IGEN=0 builder that other builders may reuse: the ISYM* upper-triangle
// mirroring and namelist UPDATE (Section 3.7) applied to a component's matrices.
#pragma once
#include <string>

#include "dynalist/core/error.hpp"
#include "dynalist/deck/group_values.hpp"
#include "dynalist/model/component.hpp"

namespace dynalist::model {

// ISYMM / ISYMC / ISYMK = 1: the matrix is symmetric and only its upper triangle is read.
struct SymmetryFlags {
  bool mass = false, damping = false, stiffness = false;
};
SymmetryFlags read_symmetry_flags(const deck::GroupValues& compo, Diagnostics& diags);

// Copies the upper triangle of `m` over the lower one. Lower-triangle terms the group gave for
// `name` are ignored (as in 1976) with a warning at their card.
void mirror_upper(Mat& m, const deck::GroupValues& group, const std::string& name, const std::string& flag,
                  Diagnostics& diags);

// Applies the AMASS, DAMP, STIFF and PHI terms of namelist UPDATE to `c` (sizes already set),
// recording every changed term in c.updates. A symmetric matrix's update is mirrored.
// Throws InputError for a term outside the matrix or a non-finite value.
void apply_update(ComponentModel& c, const deck::GroupValues& update, const SymmetryFlags& sym, Diagnostics& diags);

}  // namespace dynalist::model
