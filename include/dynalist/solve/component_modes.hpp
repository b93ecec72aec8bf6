// Segment 1: complex modes of one component, free partition only (docs/theory.md).
#pragma once
#include <string>
#include <vector>

#include "dynalist/model/component.hpp"
#include "dynalist/solve/eigen.hpp"

namespace dynalist::solve {

struct ComponentModes {
  EigenResult eigen;  // state space of the free partition: x_f = [p_f ; p_f'], E_ff = diag(I, M_ff)
  CMat p_vectors;     // n x m  displacement part over all p (constrained rows zero), unscaled
  CMat u_vectors;     // nu x m  PHI * p_vectors, unscaled
};

// Throws NumericalError("component 1.00", ...) for a singular free mass partition etc.
// Requires nfree > 0.
ComponentModes solve_component(const model::ComponentModel& component, const EigenOptions& options = {});

// A component as stored on the C.D.F.: its model and the modes kept (Segment 2 may truncate).
struct ComponentData {
  model::ComponentModel model;
  ModalBasis modes;               // state vectors over the free partition (2*nfree rows)
  std::vector<int> mode_numbers;  // Segment 1 numbers (1-based) of the kept modes
  int modes_computed = 0;         // how many modes Segment 1 found (2*nfree, or 0 when bypassed)
};

}  // namespace dynalist::solve
