// Segment 3 printout (Appendix C): the final-system summary, G by rows (unless IMATX=1) and the
// system modes through the shared modes printer titled "SYSTEM".
#pragma once
#include <string>
#include <vector>

#include "dynalist/report/listing.hpp"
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
// Summary, G, then eigenvectors, trace, orthogonality and the per-pair eigenvalue table.
void print_segment3(Listing& out, const SystemSummary& s, const Mat& g, const solve::SystemModes& modes,
                    const PrintFlags& flags);

}  // namespace dynalist::report
