// Segment 1 printout: the component as Appendix C lists it.
#include "dynalist/report/segment1_listing.hpp"

#include "dynalist/report/comgen_listing.hpp"
#include "dynalist/report/fortran_format.hpp"
#include "dynalist/report/json_modes.hpp"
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

void print_segment1(Listing& out, const Segment1Printout& what, const PrintFlags& flags) {
  const model::ComponentModel& m = *what.component;
  out.blank();
  out.line(" " + what.title);
  if (what.comgen_cards && what.comgen) print_comgen(out, *what.comgen_cards, *what.comgen, flags);
  if (what.train_cards) print_train(out, *what.train_cards, m, flags);
  print_component_summary(out, m);
  if (what.modes) {
    ModesListing modes;
    modes.subject = "COMPONENT";
    modes.eigen = &what.modes->eigen;
    modes.u_vectors = &what.modes->u_vectors;
    modes.p_vectors = &what.modes->p_vectors;
    // Segment 2 selects component modes by eigenvalue number, so every eigenvalue gets its row.
    modes.rows = TableRows::per_eigenvalue;
    print_modes(out, modes, flags);
  }
  print_cdf_tape(out, what.latest_tape);
  print_component_matrices(out, m, flags);
  print_updates(out, m);
}

JsonObject segment1_json(const Segment1Printout& what) {
  const model::ComponentModel& m = *what.component;
  JsonObject object;
  if (what.modes) object = modes_json(what.modes->eigen, what.modes->u_vectors, &what.modes->p_vectors);
  nlohmann::json& j = object.tree;
  j.update({{"ntype", 1},
                      {"segment", 1},
                      {"component", model::component_name(m.name)},
                      {"nu", m.nu},
                      {"ncon", m.ncon},
                      {"nfree", m.nfree},
                      {"cdf_tape", what.latest_tape}});
  if (what.modes)
    j["mdf_tape"] = 12;
  else
    j["eigenproblem"] = "bypassed";
  return object;
}

}  // namespace dynalist::report
