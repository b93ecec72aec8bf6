// Segment 3 printout in the Appendix C layout.
#include "dynalist/report/segment3_listing.hpp"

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
    out.line(fmt_i(static_cast<long>(i + 1), 9) + std::string(15, ' ') + pad_left(model::component_name(s.names[i]), 6));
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
  out.line(" ORDER OF MAGNITUDE, AFTER THE EIGENVECTOR PRIORITIES.");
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

void print_segment3(Listing& out, const SystemSummary& s, const Mat& g, const solve::SystemModes& modes,
                    const PrintFlags& flags) {
  print_system_summary(out, s);
  print_constraint_matrix(out, g, flags);
  ModesListing ml;
  ml.subject = "SYSTEM";
  ml.eigen = &modes.eigen;
  ml.u_vectors = &modes.u_vectors;
  ml.rows = TableRows::per_pair;
  print_modes(out, ml, flags);
}

}  // namespace dynalist::report
