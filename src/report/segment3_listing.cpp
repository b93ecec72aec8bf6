// Segment 3 printout in the Appendix C layout.
#include "dynalist/report/segment3_listing.hpp"

#include "dynalist/core/format.hpp"
#include "dynalist/report/fortran_format.hpp"
#include "dynalist/report/modes_listing.hpp"

namespace dynalist::report {

void print_system_summary(Listing& out, const SystemSummary& s) {
  out.blank(2);
  out.heading("THE FOLLOWING INFORMATION IS FOR THE FINAL SYSTEM");
  out.blank();
  out.line(" THE STRUCTURE IS TO BE CONSTRUCTED OF " + std::to_string(s.names.size()) + " COMPONENTS.");
  out.line(" THE NAMES ASSOCIATED WITH EACH COMPONENT ARE AS FOLLOWS.");
  out.blank();
  out.line(" COMPONENT NUMBER    COMPONENT NAME");
  for (std::size_t i = 0; i < s.names.size(); ++i)
    out.line(fmt_i(static_cast<long>(i + 1), 9) + std::string(15, ' ') +
             pad_left(model::component_name(s.names[i]), 6));
  out.blank();
  out.line(" THE NUMBER OF ROWS OF G IS " + std::to_string(s.nrowg));
  out.blank();
  out.line(" THE TOTAL NUMBER OF SYSTEM U-COORDINATES IS " + std::to_string(s.nu));
  out.blank();
  out.line(" THE DEPENDENT SYSTEM P-COORDINATES ARE");
  out.blank();
  std::string row;
  for (std::size_t k = 0; k < s.kdep.size(); ++k) {
    row += fmt_i(s.kdep[k] + 1, 5);
    if ((k + 1) % 20 == 0) {
      out.line(row);
      row.clear();
    }
  }
  if (!row.empty()) out.line(row);
  out.blank();
  out.line(" THE EIGENVALUES ARE LISTED AS A GROUP, IN INCREASING");
  out.line(" ORDER OF MAGNITUDE, AFTER THE EIGENVECTOR PRINTOUTS.");
  out.line(" THE FREQUENCY AND DAMPING RATIO OF EACH EIGENVALUE IS");
  out.line(" ALSO PROVIDED.");
  out.blank();
  out.line(" IN ADDITION, FOR EACH EIGENVALUE, THE THREE MOST PRINCIPAL");
  out.line(" U-SYSTEM EIGENVECTOR COMPONENTS ARE LISTED IN TERMS OF");
  out.line(" THEIR RESPECTIVE U-COORDINATE NUMBERS. THE ORDER IN WHICH");
  out.line(" THEY ARE LISTED IS THAT OF DECREASING COMPONENT AMPLITUDE.");
  out.blank();
  out.line(" THE MODAL DATA FILE TO GENERATE SYSTEM RESPONSE IS ON TAPE " + std::to_string(s.mdf_tape));
}

void print_constraint_matrix(Listing& out, const Mat& g, const PrintFlags& flags) {
  if (flags.imatx != 0 || g.rows() == 0) return;
  out.matrix_by_rows("THE CONSTRAINT MATRIX (G) LISTED BY ROWS.", g);
}

void print_constraint_matrix(Listing& out, const SpMat& g, const PrintFlags& flags) {
  if (flags.imatx != 0 || g.rows() == 0) return;
  out.matrix_by_rows("THE CONSTRAINT MATRIX (G) LISTED BY ROWS.", g);
}

void print_segment3_sparse(Listing& out, const SystemSummary& s, const SpMat& g, const SparseSystemSizes& sizes,
                           const LeastDampedTable& table, const PrintFlags& flags) {
  print_system_summary(out, s);
  print_constraint_matrix(out, g, flags);
  out.heading("THE SPARSE SYSTEM (--SYSTEM-METHOD SPARSE): NO DENSE EIGEN SOLVE");
  out.line(" THE NUMBER OF SYSTEM P-COORDINATES (NCTOTS) IS " + std::to_string(sizes.nctots));
  out.line(" THE NUMBER OF SYSTEM U-COORDINATES (NUNCOT) IS " + std::to_string(sizes.nuncot));
  out.line(" THE NUMBER OF CONSTRAINT ROWS (NROWG) IS " + std::to_string(sizes.nrowg));
  out.line(" THE NUMBER OF DEGREES OF FREEDOM (NCTOTS - NROWG) IS " + std::to_string(sizes.dof));
  out.line(" NON-ZEROS OF THE REDUCED K, C, M ARE " + std::to_string(sizes.nnz_k) + ", " + std::to_string(sizes.nnz_c) +
           ", " + std::to_string(sizes.nnz_m));
  out.blank();
  out.line(" THE MODAL DATA FILE HOLDS THE ASSEMBLED SYSTEM AND NO MODES:");
  out.line(" SEGMENT 4 SOLVES IT DIRECTLY AT EVERY FREQUENCY.");
  if (!table.modes || !table.u_vectors || sizes.least_damped_requested == 0) return;
  out.blank();
  out.line(" THE " + std::to_string(sizes.least_damped_requested) +
           " LEAST-DAMPED EIGENVALUES WERE ASKED FOR (SPARSE SHIFT-INVERT SOLVER).");
  solve::EigenResult eigen;
  eigen.modes.eigenvalues = table.modes->eigenvalues;
  ModesListing ml;
  ml.subject = "LEAST-DAMPED SYSTEM";
  ml.eigen = &eigen;
  ml.u_vectors = table.u_vectors;
  ml.rows = TableRows::per_pair;
  print_eigenvalue_table(out, ml);
}

namespace {

// Not in the 1976 printout: which modes the M.D.F. keeps as near-defective blocks (none for the
// sample problems, so their listings are unchanged).
void print_near_defective_blocks(Listing& out, const std::vector<solve::ModalBlock>& blocks) {
  if (blocks.empty()) return;
  out.blank();
  out.line(" NEARLY DEFECTIVE MODES, KEPT AS ONE BLOCK EACH FOR THE MODAL RESPONSE (DOCS/THEORY.MD):");
  for (const solve::ModalBlock& b : blocks) {
    out.line("   MODES " + one_based_list(b.modes) + "  (LARGEST EIGENVALUE CONDITION " +
             format_double("%.3E", b.condition) + ")");
  }
}

}  // namespace

void print_segment3(Listing& out, const SystemSummary& s, const Mat& g, const solve::EigenResult& eigen,
                    const solve::ModalData& modal, const PrintFlags& flags) {
  print_system_summary(out, s);
  print_constraint_matrix(out, g, flags);
  ModesListing ml;
  ml.subject = "SYSTEM";
  ml.eigen = &eigen;
  ml.u_vectors = &modal.u_vectors;
  ml.rows = TableRows::per_pair;
  print_modes(out, ml, flags);
  print_near_defective_blocks(out, modal.blocks);
}

}  // namespace dynalist::report
