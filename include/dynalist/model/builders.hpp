// Component builders: namelist COMPO (+UPDATE) and the fixed-format cards -> matrices.
// They validate the model and throw InputError naming the card; warnings go to diags.
#pragma once
#include <array>
#include <optional>
#include <string>
#include <vector>

#include "dynalist/core/error.hpp"
#include "dynalist/core/limits.hpp"
#include "dynalist/deck/deck.hpp"
#include "dynalist/deck/fixed_inputs.hpp"
#include "dynalist/deck/group_values.hpp"
#include "dynalist/model/component.hpp"

namespace dynalist::model {

// COMNAM as the 1976 program holds and prints it, F6.2: -99.99 to 999.99 with at most two
// decimals (the listing prints, and the C.D.F. lookup, SYN's PRENAM and EDITT's DELETE compare,
// names to those two decimals). Throws InputError at COMNAM for a name outside that range (it
// would print as asterisks), one with more decimals (it would print as, and be taken for, its
// rounding) and a non-finite one.
double read_component_name(const deck::GroupValues& compo);

// The same rule for any value that names a component (COMNAM, SYN's PRENAM(i), EDITT's DELETE):
// throws InputError at `loc`, with the value given as `what` ("PRENAM(2) = 1e+300"), for a value
// outside F6.2 (a non-finite one too) or with more than two decimals.
void check_component_name(double name, const SourceLoc& loc, const std::string& what);

// IGEN=0: AMASS, DAMP, STIFF, PHI from COMPO; ISYMM/ISYMC/ISYMK mirror the upper triangle;
// NEWDAT=1 applies UPDATE (recorded in ComponentModel::updates). NU, NCON, NFREE and
// NCON+NFREE are held to limits.max_dimension (the --max-size guard). A free mass term out of
// scale for the eigen solution (mass_scale_problem) is an input error at its card.
ComponentModel build_direct(const deck::GroupValues& compo, const deck::GroupValues* update, Diagnostics& diags,
                            const SizeLimits& limits = {});

// The component eigenproblem's first-order matrix is E = diag(I, M_ff) (docs/theory.md), solved by a
// full-pivot LU that treats a pivot as zero below 2 NFREE eps times the largest one (Eigen's rank
// rule). A free mass term >= 1 / (2 NFREE eps) therefore makes the unit block look singular, and a
// decoupled diagonal term <= 2 NFREE eps x max(1, largest term) looks like zero: E is then reported
// singular although M_ff is not. This finds such a term (1-based p indices), so the user is told
// which one, and why, instead.
struct MassScaleProblem {
  long row = 0, col = 0;  // 1-based p-coordinates of the AMASS term
  double value = 0;
  bool too_large = false;
  double limit = 0;  // the magnitude it crosses
};
std::optional<MassScaleProblem> mass_scale_problem(const ComponentModel& c);
std::string mass_scale_message(const MassScaleProblem& p);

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

// A Segment 1 case (NTYPE=1) -> its component: build_direct (IGEN=0, NU/NCON/NFREE held to
// limits), build_comgen (1) or build_train (2, 3), then the mass-scale check for generated
// matrices (an InputError at the COMPO group). The deck reader has checked IGEN and read the
// COMGEN or TRAIN cards it asks for. Used by Segment 1 and by the speed sweep alike.
struct CaseComponent {
  ComponentModel model;
  std::optional<ComgenResult> comgen;  // IGEN=1: what COMGEN derived, for its printout
};
CaseComponent build_component(const deck::Case& c, Diagnostics& diags, const SizeLimits& limits = {});

// Wheelset element (docs/theory.md): adds creep damping and asymmetric creep stiffness to the
// 2x2 (y, theta-z) block at one node. Shared by COMGEN and TRAIN.
struct WheelsetTerms {
  double c_yy = 0, c_psipsi = 0, k_ypsi = 0, k_psiy = 0;
};
WheelsetTerms wheelset_terms(double gauge, double radius, double cone_angle, double creep, double velocity);

}  // namespace dynalist::model
