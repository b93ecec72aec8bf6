// Machine-readable modes (nlohmann::json), in the order and scaling the listing prints them.
#pragma once
#include <vector>

#include <nlohmann/json.hpp>

#include "dynalist/core/linalg.hpp"
#include "dynalist/report/json_text.hpp"
#include "dynalist/report/modes_listing.hpp"
#include "dynalist/solve/eigen.hpp"

namespace dynalist::report {

// {"eigenvalues": [[re, im], ...], "trace": [re, im], "diagonalizes": bool, "off_diagonal": x (the
//  exact measure of chi^T E D psi), "condition": x, "u_eigenvectors": [[[re, im], ...] per mode] (largest u-component 1 +
//  0i), "modes": [{"number", "eigenvalue", "magnitude", "frequency_hz", "damping_ratio",
//             "principal_u" (1-based)}], and "p_eigenvectors" when p_vectors is given.
// The mode vectors are text members (json_text.hpp), written from u_vectors and p_vectors, which
// must outlive the object's writing.
JsonObject modes_json(const solve::EigenResult& eigen, const CMat& u_vectors, const CMat* p_vectors = nullptr);
// The same with the modes' summary given (summarize_modes of the eigenvalues and u_vectors).
JsonObject modes_json(const solve::EigenResult& eigen, const CMat& u_vectors, const CMat* p_vectors,
                      const std::vector<ModeSummary>& summary);

}  // namespace dynalist::report
