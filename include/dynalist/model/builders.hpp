// Component builders: namelist COMPO (+UPDATE) and the fixed-format cards -> matrices.
// They validate the model and throw InputError naming the card; warnings go to diags.
#pragma once
#include <array>
#include <string>
#include <vector>

#include "dynalist/core/error.hpp"
#include "dynalist/deck/fixed_inputs.hpp"
#include "dynalist/deck/group_values.hpp"
#include "dynalist/model/component.hpp"

namespace dynalist::model {

// IGEN=0: AMASS, DAMP, STIFF, PHI from COMPO; ISYMM/ISYMC/ISYMK mirror the upper triangle;
// NEWDAT=1 applies UPDATE (recorded in ComponentModel::updates).
ComponentModel build_direct(const deck::GroupValues& compo, const deck::GroupValues* update, Diagnostics& diags);

// What COMGEN derived, for the Appendix C printout (everything else prints from the cards).
struct SpringFrame {
  int element = 0;
  bool local = false;                 // NR given: local frame from N1, N2, NR
  std::array<double, 3> cosines{};    // direction cosines of the acting axis in global x, y, z
};
struct ComgenResult {
  ComponentModel model;
  std::vector<SpringFrame> spring_frames;  // one per spring-damper card, in card order
  // Nodal DOF vector (6 per node, geometry-card order: x, y, z, th-x, th-y, th-z) = nodal_map * p.
  Mat nodal_map;
};

// IGEN=1: COMGEN adds its elements onto AMASS/DAMP/STIFF given in COMPO.
ComgenResult build_comgen(const deck::GroupValues& compo, const deck::ComgenInput& cards,
                          const deck::GroupValues* update, Diagnostics& diags);

// IGEN=2 (8-DOF truck) / IGEN=3 (14-DOF car); PHI = identity. Ordering in docs/train-models.md.
ComponentModel build_train(const deck::GroupValues& compo, const deck::TrainInput& cards, Diagnostics& diags);

// Wheelset element (formulation.md): adds creep damping and asymmetric creep stiffness to the
// 2x2 (y, theta-z) block at one node. Shared by COMGEN and TRAIN.
struct WheelsetTerms {
  double c_yy = 0, c_psipsi = 0, k_ypsi = 0, k_psiy = 0;
};
WheelsetTerms wheelset_terms(double gauge, double radius, double cone_angle, double creep, double velocity);

}  // namespace dynalist::model
