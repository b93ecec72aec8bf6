// What the modal data file (M.D.F., TAPE12) holds: all Segment 4 needs
// (docs/theory.md, manual Figure 3), for a single component (Segment 1) or a
// synthesised system (Segment 3).
#pragma once
#include <string>
#include <vector>

#include "dynalist/core/linalg.hpp"

namespace dynalist::solve {

// A cluster of nearly defective modes kept as one block for the modal response
// (docs/theory.md "Near-defective clusters"). Their separate terms Psi_k P_k /
// (iW - lambda_k) are each as large as the eigenvalue condition number and
// cancel; the block term U (iW I - B)^-1 Y F_u replaces them.
struct ModalBlock {
  std::vector<int> modes;  // 0-based mode indices (ascending) whose terms the block replaces
  CMat matrix;             // m x m (B): the dynamic matrix restricted to the cluster's
                           // invariant subspace
  CMat u_basis;            // NUNCOT x m (U): a well-conditioned basis of that subspace, in
                           // u
  CMat projection;         // m x NUNCOT (Y): modal force of the block = Y * F_u
  double condition = 0;    // the largest eigenvalue condition number among its modes
};

struct ModalData {
  bool system = false;                  // KONV: false = one component from Segment 1
  std::string title;                    // deck title of the run that made it
  std::vector<double> component_names;  // PRENAM order (one entry for a component)
  int nu = 0;                           // NUNCOT
  CVec eigenvalues;                     // NCOLT
  CMat u_vectors;                       // NUNCOT x NCOLT  (Psi_u, unscaled)
  CMat force_projection;                // NCOLT x NUNCOT  (P): modal force = P * F_u
  bool truncated = false;               // some component kept fewer than all its modes
  std::vector<ModalBlock> blocks;       // near-defective clusters (M.D.F. version 2 on)

  // The assembled (uncoupled) system and its displacement-level constraint
  // elimination, for the static correction and the direct (sparse) response
  // method:
  //   u = phi p,  p = beta q,   (beta^T (K + i W C - W^2 M) beta) q = beta^T
  //   phi^T F_u
  SpMat phi;                       // NUNCOT x NCTOTS
  SpMat beta;                      // NCTOTS x NINDEP
  SpMat mass, damping, stiffness;  // NCTOTS x NCTOTS
};

}  // namespace dynalist::solve
