// Segment 1 printout: the component as Appendix C lists it.
#include "dynalist/report/segment1_listing.hpp"

#include "dynalist/report/fortran_format.hpp"
#include "dynalist/report/modes_listing.hpp"

namespace dynalist::report {
namespace {

const char* matrix_name(char code) {
  switch (code) {
    case 'M': return "AMASS";
    case 'C': return "DAMP";
    case 'K': return "STIFF";
    default: return "PHI";
  }
}

std::string trim(const std::string& s) {
  auto p = s.find_first_not_of(' ');
  return p == std::string::npos ? std::string() : s.substr(p);
}

}  // namespace

void print_component_summary(Listing& out, const model::ComponentModel& c) {
  out.heading("THE FOLLOWING INFORMATION IS FOR COMPONENT " + model::component_name(c.name));
  out.blank();
  out.line(" THE TOTAL NUMBER OF PHYSICAL COORDINATES (NU) = " + std::to_string(c.nu));
  out.line(" THE NUMBER OF CONSTRAINED DYNAMIC DOF (NCON) = " + std::to_string(c.ncon));
  out.line(" THE NUMBER OF UNCONSTRAINED DYNAMIC DOF (NFREE) = " + std::to_string(c.nfree));
  out.line(" THE TOTAL NUMBER OF DYNAMIC DEGREES OF FREEDOM (ND) = " + std::to_string(c.n()));
  if (c.nfree == 0) {
    out.blank();
    out.line(" SOLUTION OF THE COMPONENT EIGENPROBLEM HAS BEEN BYPASSED.");
  }
}

void print_cdf_tape(Listing& out, int tape) {
  out.blank();
  out.line(" THE LATEST VERSION OF THE COMPONENT DATA FILE IS NOW ON TAPE " + std::to_string(tape));
}

void print_component_matrices(Listing& out, const model::ComponentModel& c, const PrintFlags& flags) {
  if (flags.imatx == 1) return;
  out.matrix_by_rows("THE MASS MATRIX (AMASS) LISTED BY ROWS.", c.mass);
  out.matrix_by_rows("THE DAMPING MATRIX (DAMP) LISTED BY ROWS.", c.damping);
  out.matrix_by_rows("THE STIFFNESS MATRIX (STIFF) LISTED BY ROWS.", c.stiffness);
  out.matrix_by_rows("THE MATRIX RELATING THE PHYSICAL COORDINATES TO THE DYNAMIC COORDINATES (MATRIX PHI).", c.phi);
}

void print_updates(Listing& out, const model::ComponentModel& c) {
  if (c.updates.empty()) return;
  out.heading("THE FOLLOWING MATRIX TERMS HAVE BEEN UPDATED.");
  for (const auto& u : c.updates)
    out.line(" " + std::string(matrix_name(u.matrix)) + "(" + std::to_string(u.row) + "," + std::to_string(u.col) +
             ") UPDATED FROM " + trim(fmt_1pe(u.old_value, 10, 3)) + " TO " + trim(fmt_1pe(u.new_value, 10, 3)));
}

void print_segment1(Listing& out, const model::ComponentModel& c, const solve::ComponentModes* modes,
                    const PrintFlags& flags) {
  print_component_summary(out, c);
  print_component_matrices(out, c, flags);
  print_updates(out, c);
  if (!modes) return;
  ModesListing m;
  m.subject = "COMPONENT";
  m.eigen = &modes->eigen;
  m.u_vectors = &modes->u_vectors;
  m.p_vectors = &modes->p_vectors;
  print_modes(out, m, flags);
}

}  // namespace dynalist::report
