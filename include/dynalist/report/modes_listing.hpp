// Eigenvector / eigenvalue printout shared by Segment 1 (COMPONENT) and Segment 3 (SYSTEM):
// "*** SYSTEM EIGENVECTORS ***", per mode the principal u-coordinates, the eigenvalue and the
// vector table; then TRACE OF MATRIX, the orthogonality statement and "*** SYSTEM EIGENVALUES ***".
#pragma once
#include <string>
#include <vector>

#include "dynalist/core/linalg.hpp"
#include "dynalist/report/listing.hpp"
#include "dynalist/solve/eigen.hpp"

namespace dynalist::report {

// What the listing (and the JSON) says about one eigenvalue.
struct ModeSummary {
  int number = 0;  // 1-based mode number (the position Segment 2 refers to)
  cplx eigenvalue{0, 0};
  double magnitude = 0;
  double frequency_hz = 0;   // |Im lambda| / 2 pi
  double damping_ratio = 0;  // -Re lambda / |lambda| (0 for lambda = 0)
  std::vector<int> principal_u;  // 1-based, decreasing amplitude of the scaled u-vector
};
std::vector<ModeSummary> summarize_modes(const CVec& eigenvalues, const CMat& u_vectors);

// Mode k's u-vector scaled so its largest component is 1 + 0i; p (if given) by the same factor.
struct ScaledMode {
  CVec u, p;
};
ScaledMode scaled_mode(const CMat& u_vectors, const CMat* p_vectors, Eigen::Index k);

// Eigenvalue-table rows: a conjugate pair (negative-imaginary member first) is one complex mode,
// as in Appendix C (32 eigenvalues, 16 rows); per_eigenvalue prints every eigenvalue.
enum class TableRows { per_pair, per_eigenvalue };

struct ModesListing {
  std::string subject = "COMPONENT";  // "COMPONENT" or "SYSTEM": the title prefix
  const solve::EigenResult* eigen = nullptr;
  const CMat* u_vectors = nullptr;  // nu x m, unscaled
  const CMat* p_vectors = nullptr;  // n x m, Segment 1 prints the p part too (may be null)
  TableRows rows = TableRows::per_pair;
};

// Everything in Appendix C order: eigenvectors (IALT/INOVEC honoured), trace and orthogonality
// check, eigenvalue table.
void print_modes(Listing& out, const ModesListing& modes, const PrintFlags& flags);
void print_eigenvectors(Listing& out, const ModesListing& modes, const PrintFlags& flags);
void print_orthogonality(Listing& out, const ModesListing& modes, const PrintFlags& flags);
void print_eigenvalue_table(Listing& out, const ModesListing& modes);

// Single lines, for reuse and tests.
std::string eigenvalue_line(int number, cplx lambda);           // " EIGENVALUE NO. 31 = (-1.12901E+02, -3.13128E+02)"
std::string principal_line(const std::vector<int>& principal);  // " PRINCIPAL U-COORDINATES = 10, 16, 14"
std::string vector_row(int coordinate, cplx value);             // number, 1PE13.5 re/im, F8.5 amplitude, I5 phase
std::string trace_line(cplx trace);                             // " TRACE OF MATRIX = (-2.063962860E+03, 0.)"
// Phase in whole degrees, (-180, 180], -0 printed as 0.
long phase_degrees(cplx value);
// Groups eigenvalue indices into table rows (pairs when rows == per_pair).
std::vector<std::vector<int>> table_groups(const CVec& eigenvalues, TableRows rows);

}  // namespace dynalist::report
