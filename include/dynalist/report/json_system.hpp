// Machine-readable Segment 3 result.
#pragma once
#include <nlohmann/json.hpp>

#include "dynalist/report/segment3_listing.hpp"

namespace dynalist::report {

// modes_json(...) plus {"segment": 3, "components": ["2.00", ...], "nrowg", "nu", "ncolt",
// "dependent_p" (1-based), "truncated", "complex_modes": [{"number", "eigenvalue", "magnitude",
// "frequency_hz", "damping_ratio", "principal_u" (1-based)}]} with one complex mode per
// conjugate pair, as the eigenvalue table prints them.
nlohmann::json system_json(const SystemSummary& s, const solve::SystemModes& modes);

}  // namespace dynalist::report
