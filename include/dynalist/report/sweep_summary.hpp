// The summary `dynalist sweep` prints on standard output: the range, the system method, the
// critical speed (or its absence) and the sensitivity table, velocities with their unit. Format
// only.
#pragma once
#include <string>
#include <vector>

#include "dynalist/solve/sweep.hpp"

namespace dynalist::report {

// The velocity unit of a deck in `length_unit`: "ft/s", "m/s", "in/s", or "length units/s".
std::string velocity_unit(const std::string& length_unit);

struct SensitivityRow {
  std::string parameter;  // "case 2 spring 4 stiffness"
  double value = 0;       // the parameter's value in the deck
  double relative = 0;    // d Re(lambda)/dp * p
};

struct SweepSummary {
  std::string title;
  double from = 0, to = 0;
  int steps = 0;
  int modes = 0;              // tracked system modes
  std::string velocity_unit;  // velocity_unit(...)
  bool sparse = false;        // --system-method sparse: `modes` are the least-damped ones at each speed
  solve::CriticalSpeed critical;
  std::vector<SensitivityRow> sensitivities;  // largest |relative| first; the first 20 are printed
};

// The whole summary, upper case as the listing (units too: "CRITICAL SPEED 632.85 FT/S").
std::string sweep_summary(const SweepSummary& s);

// Its line naming the system method, without the newline: "SYSTEM METHOD DENSE: EVERY SYSTEM
// MODE AT EACH SPEED" or "SYSTEM METHOD SPARSE: THE 10 LEAST-DAMPED MODES AT EACH SPEED" (the
// plots carry it under their headings).
std::string system_method_line(const SweepSummary& s);

// The sensitivity table: a header line and one line per row, each column aligned (numbers right,
// names left), indented by three spaces.
std::string sensitivity_table(const std::vector<SensitivityRow>& rows);

}  // namespace dynalist::report
