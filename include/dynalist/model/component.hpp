// A component's equations of motion  M p'' + C p' + K p = PHI^T f_u,  u = PHI p.
#pragma once
#include <string>
#include <vector>

#include "dynalist/core/linalg.hpp"

namespace dynalist::model {

// A matrix term replaced by namelist UPDATE (Section 3.7); the listing marks it.
struct UpdatedTerm {
  char matrix = 'M';  // 'M' AMASS, 'C' DAMP, 'K' STIFF, 'P' PHI
  int row = 0, col = 0;  // 1-based
  double old_value = 0, new_value = 0;
};

struct ComponentModel {
  double name = 0.0;  // COMNAM, an F6.2 "name" such as 1.00
  int nu = 0;         // u-coordinates
  int ncon = 0;       // p-coordinates constrained in the component eigenproblem (first)
  int nfree = 0;      // free p-coordinates (last)
  Mat mass, damping, stiffness;  // n x n, n = ncon + nfree (may be non-symmetric)
  Mat phi;                       // nu x n
  std::vector<UpdatedTerm> updates;

  int n() const { return ncon + nfree; }
};

// "1.00": how component names print (F6.2, trimmed).
std::string component_name(double name);
// Two names are the same component when they agree to the printed two decimals.
bool same_name(double a, double b);

}  // namespace dynalist::model
