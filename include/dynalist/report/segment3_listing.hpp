// Segment 3 printout (Appendix C): the final-system summary, G by rows (unless IMATX=1) and the
// system modes through the shared modes printer titled "SYSTEM".
#pragma once
#include <string>
#include <vector>

#include "dynalist/report/listing.hpp"
#include "dynalist/solve/least_damped.hpp"
#include "dynalist/solve/synthesis.hpp"

namespace dynalist::report {

struct SystemSummary {
  std::vector<double> names;  // PRENAM order
  int nrowg = 0;
  int nu = 0;                 // NUNCOT
  std::vector<int> kdep;      // 0-based
  int mdf_tape = 12;
};

// From "THE FOLLOWING INFORMATION IS FOR THE FINAL SYSTEM" to "... IS ON TAPE 12".
void print_system_summary(Listing& out, const SystemSummary& s);
// "THE CONSTRAINT MATRIX (G) LISTED BY ROWS." (nothing when IMATX=1 or NROWG=0).
void print_constraint_matrix(Listing& out, const Mat& g, const PrintFlags& flags);
// The same text from a sparse G, one dense row at a time (memory O(NUNCOT + nnz)).
void print_constraint_matrix(Listing& out, const SpMat& g, const PrintFlags& flags);

// ---- the sparse system path (--system-method sparse) ----
struct SparseSystemSizes {
  int nctots = 0, nuncot = 0, nrowg = 0, dof = 0;  // dof = NINDEP = NCTOTS - NROWG
  long nnz_k = 0, nnz_c = 0, nnz_m = 0;            // of beta^T K beta, beta^T C beta, beta^T M beta
  int least_damped_requested = 0;
};
// The modes found, with their u-vectors (PHI beta q, NUNCOT x count).
struct LeastDampedTable {
  const solve::LeastDampedModes* modes = nullptr;  // null: none asked for
  const CMat* u_vectors = nullptr;
};
// Summary (as the dense path), G, the sparse system sizes (no timings: listings are repeatable)
// and "*** LEAST-DAMPED SYSTEM EIGENVALUES ***" in the dense eigenvalue table's layout.
void print_segment3_sparse(Listing& out, const SystemSummary& s, const SpMat& g, const SparseSystemSizes& sizes,
                           const LeastDampedTable& table, const PrintFlags& flags);
// Summary, G, then eigenvectors, trace, orthogonality and the per-pair eigenvalue table.
// The eigen summary and modes are eigen's; the u-vectors and near-defective blocks the M.D.F. content's.
void print_segment3(Listing& out, const SystemSummary& s, const Mat& g, const solve::EigenResult& eigen,
                    const solve::ModalData& modal, const PrintFlags& flags);

}  // namespace dynalist::report
