// Near-defective clusters of system modes, kept as blocks for the modal
// response (docs/theory.md "Near-defective clusters"). Two modes about to
// coalesce have nearly parallel eigenvectors: each modal term is as large as
// the eigenvalue condition number and the sum cancels, losing that many digits.
// The cluster's invariant subspace is well conditioned when the cluster is
// separated from the rest of the spectrum; its block U (iW I - B)^-1 Y is then
// accurate to rounding.
#pragma once
#include <vector>

#include "dynalist/solve/eigen.hpp"
#include "dynalist/solve/modal_data.hpp"

namespace dynalist::solve {

struct ModalBlockOptions {
  // A mode whose eigenvalue condition number exceeds this seeds a cluster: the modal sum of the
  // other modes then loses no more than about 1e-11 of the response to cancellation.
  double condition_threshold = 1e5;
  // Modes closer than this (relative to the larger |lambda|) are linked; a cluster is every mode
  // linked, directly or in a chain, to a seed. It must take in the seeds' non-normal
  // neighbourhood: on a 10-car train 1e-2 left modes of condition 1e3-1e4 outside and the modal
  // response 4e-8 off the direct one; 3e-2 gives 1e-9 (the direct solves' own agreement).
  double cluster_radius = 3e-2;
};

// Eigenvalue condition numbers ||E^T chi_k|| ||psi_k|| / |chi_k^T E psi_k| (1
// for a normal D), by one product with E: the second method beside EigenResult::conditions.
Vec eigenvalue_conditions(const CMat& E, const ModalBasis& basis);

// The blocks for E x' = F x with the modes of `eigen` (its condition numbers and, for a real system
// the LAPACK backend solved, its Schur form: nothing of O(n^3) is computed twice); to_u maps the
// state to u and force_to_state maps F_u to the state forcing. A cluster whose refined subspace
// fails its checks (trace of the block against the sum of its eigenvalues, the backward errors of
// F V = E V B and Z F = B Z E) is left as separate modes and named in `warnings`.
std::vector<ModalBlock> near_defective_blocks(const CMat& E, const CMat& F, const EigenResult& eigen, const CMat& to_u,
                                              const CMat& force_to_state, std::vector<std::string>& warnings,
                                              const ModalBlockOptions& options = {});
// The same for a real system, in real arithmetic throughout (the same blocks as its complex form).
std::vector<ModalBlock> near_defective_blocks(const Mat& E, const Mat& F, const EigenResult& eigen, const Mat& to_u,
                                              const Mat& force_to_state, std::vector<std::string>& warnings,
                                              const ModalBlockOptions& options = {});
// The same, taking eigen.schur (empty afterwards) and reordering it in place when nothing else
// holds it, instead of a copy of its T and Q: one n x n pair less at the stage's peak.
std::vector<ModalBlock> take_near_defective_blocks(const Mat& E, const Mat& F, EigenResult& eigen, const Mat& to_u,
                                                   const Mat& force_to_state, std::vector<std::string>& warnings,
                                                   const ModalBlockOptions& options = {});

}  // namespace dynalist::solve
