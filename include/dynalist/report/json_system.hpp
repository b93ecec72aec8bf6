// Machine-readable Segment 3 result.
#pragma once
#include <nlohmann/json.hpp>

#include "dynalist/report/json_text.hpp"

#include "dynalist/report/segment3_listing.hpp"

namespace dynalist::report {

// modes_json(...) plus {"segment": 3, "components": ["2.00", ...], "nrowg", "nu", "ncolt",
// "dependent_p" (1-based), "truncated", "complex_modes": [{"number", "eigenvalue", "magnitude",
// "frequency_hz", "damping_ratio", "principal_u" (1-based)}]} with one complex mode per
// conjugate pair, as the eigenvalue table prints them. As print_segment3: the modes are eigen's, the
// u-vectors and blocks the M.D.F. content's.
JsonObject system_json(const SystemSummary& s, const solve::EigenResult& eigen, const solve::ModalData& modal);

// --system-method sparse: {"segment": 3, "system_method": "sparse", "components", "nrowg", "nu",
// "nctots", "dof", "nnz": {"stiffness", "damping", "mass"}, "ncolt": 0 (no modes on the M.D.F.),
// "dependent_p", "truncated": false, "least_damped": [{"number", "eigenvalue", "magnitude",
// "frequency_hz", "damping_ratio", "principal_u", "residual"}]} one entry per eigenvalue.
nlohmann::json sparse_system_json(const SystemSummary& s, const SparseSystemSizes& sizes, const LeastDampedTable& table);

}  // namespace dynalist::report
