// Segment 2 printout: deletion notice or the modes each component keeps.
#include "dynalist/report/segment2_listing.hpp"

#include "dynalist/report/fortran_format.hpp"

namespace dynalist::report {

void print_deletion(Listing& out, double name) {
  out.blank();
  out.line(" COMPONENT " + model::component_name(name) + " HAS BEEN DELETED FROM THE COMPONENT DATA FILE");
}

void print_mode_edit(Listing& out, const std::vector<solve::ComponentData>& edited) {
  out.heading("THE FOLLOWING INFORMATION IS FOR THE EDITED COMPONENT DATA FILE");
  out.blank();
  for (const auto& c : edited) {
    const auto kept = c.mode_numbers.size();
    out.line(" COMPONENT " + model::component_name(c.model.name) + " RETAINS " + std::to_string(kept) +
             (kept == 1 ? " MODE." : " MODES.") +
             (kept ? " THE MODES RETAINED ARE" : ""));
    std::string row;
    for (std::size_t k = 0; k < kept; ++k) {
      row += fmt_i(c.mode_numbers[k], 5);
      if ((k + 1) % 20 == 0) {
        out.line(row);
        row.clear();
      }
    }
    if (!row.empty()) out.line(row);
    out.blank();
  }
}

}  // namespace dynalist::report
