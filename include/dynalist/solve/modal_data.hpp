// What the modal data file (M.D.F., TAPE12) holds: all Segment 4 needs (formulation.md,
// manual Figure 3), for a single component (Segment 1) or a synthesised system (Segment 3).
#pragma once
#include <string>
#include <vector>

#include "dynalist/core/linalg.hpp"

namespace dynalist::solve {

struct ModalData {
  bool system = false;          // KONV: false = one component from Segment 1
  std::string title;            // deck title of the run that made it
  std::vector<double> component_names;  // PRENAM order (one entry for a component)
  int nu = 0;                   // NUNCOT
  CVec eigenvalues;             // NCOLT
  CMat u_vectors;               // NUNCOT x NCOLT  (Psi_u, unscaled)
  CMat force_projection;        // NCOLT x NUNCOT  (P): modal force = P * F_u
  bool truncated = false;       // some component kept fewer than all its modes

  // The assembled (uncoupled) system and its displacement-level constraint elimination,
  // for the static correction and the direct (sparse) response method:
  //   u = phi p,  p = beta q,   (beta^T (K + i W C - W^2 M) beta) q = beta^T phi^T F_u
  SpMat phi;        // NUNCOT x NCTOTS
  SpMat beta;       // NCTOTS x NINDEP
  SpMat mass, damping, stiffness;  // NCTOTS x NCTOTS
};

}  // namespace dynalist::solve
