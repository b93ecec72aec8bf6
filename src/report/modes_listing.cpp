// Eigenvectors, orthogonality check and eigenvalue table, laid out as Appendix C prints them.
#include "dynalist/report/modes_listing.hpp"

#include <cmath>
#include <numbers>

#include "dynalist/report/fortran_format.hpp"
#include "dynalist/solve/mode_order.hpp"

namespace dynalist::report {
namespace {

std::string trim(const std::string& s) {
  auto p = s.find_first_not_of(' ');
  return p == std::string::npos ? std::string() : s.substr(p);
}

// A conjugate partner within rounding: real systems give exact pairs, a synthesised (complex)
// dynamic matrix gives pairs equal to about 1e-12.
bool conjugate_pair(cplx first, cplx second) {
  return first.imag() < 0 && std::abs(second - std::conj(first)) <= 1e-8 * std::abs(first);
}

void print_vector_table(Listing& out, const std::string& title, const CVec& v) {
  out.blank();
  out.line(" " + title);
  out.line(" COORDINATE NUMBER" + pad_left("REAL PART", 15) + pad_left("IMAG PART", 15) +
           pad_left("RELATIVE AMPLITUDE", 20) + pad_left("PHASE (DEG)", 13));
  for (Eigen::Index i = 0; i < v.size(); ++i) out.line(vector_row(static_cast<int>(i + 1), v(i)));
}

}  // namespace

long phase_degrees(cplx value) {
  if (value == cplx(0, 0)) return 0;
  long deg = std::lround(std::atan2(value.imag(), value.real()) * 180.0 / std::numbers::pi);
  return deg == -180 ? 180 : deg;
}

std::vector<ModeSummary> summarize_modes(const CVec& eigenvalues, const CMat& u_vectors) {
  std::vector<ModeSummary> out;
  for (Eigen::Index k = 0; k < eigenvalues.size(); ++k) {
    ModeSummary s;
    s.number = static_cast<int>(k + 1);
    s.eigenvalue = eigenvalues(k);
    s.magnitude = std::abs(s.eigenvalue);
    s.frequency_hz = std::abs(s.eigenvalue.imag()) / (2 * std::numbers::pi);
    s.damping_ratio = s.magnitude > 0 ? -s.eigenvalue.real() / s.magnitude : 0.0;
    if (k < u_vectors.cols()) {
      CVec u = u_vectors.col(k);
      solve::scale_to_unit_max(u);
      for (int i : solve::principal_indices(u, 3)) s.principal_u.push_back(i + 1);
    }
    out.push_back(std::move(s));
  }
  return out;
}

ScaledMode scaled_mode(const CMat& u_vectors, const CMat* p_vectors, Eigen::Index k) {
  ScaledMode s;
  s.u = u_vectors.col(k);
  cplx factor = solve::scale_to_unit_max(s.u);
  if (p_vectors) s.p = p_vectors->col(k) * factor;
  return s;
}

std::vector<std::vector<int>> table_groups(const CVec& eigenvalues, TableRows rows) {
  std::vector<std::vector<int>> groups;
  for (int k = 0; k < static_cast<int>(eigenvalues.size()); ++k) {
    if (rows == TableRows::per_pair && k + 1 < eigenvalues.size() && conjugate_pair(eigenvalues(k), eigenvalues(k + 1))) {
      groups.push_back({k, k + 1});
      ++k;
    } else {
      groups.push_back({k});
    }
  }
  return groups;
}

// 1PE12.5: the OCR's "(-0.18704E-01, -0.36709E-00)" for eigenvalue 1 = (-0.81578, -4.3675) keeps
// the 1P exponents (E-01, E+00), and eigenvalue 31 reads (-1.12901E+02, -3.13128E+02).
std::string complex_1pe(cplx v) {
  return "(" + trim(fmt_1pe(v.real(), 12, 5)) + ", " + trim(fmt_1pe(v.imag(), 12, 5)) + ")";
}

std::string eigenvalue_line(int number, cplx lambda) {
  return " EIGENVALUE NO. " + std::to_string(number) + " = " + complex_1pe(lambda);
}

std::string principal_line(const std::vector<int>& principal) {
  std::string s = " PRINCIPAL U-COORDINATES =";
  for (std::size_t i = 0; i < principal.size(); ++i) s += (i ? ", " : " ") + std::to_string(principal[i]);
  return s;
}

std::string vector_row(int coordinate, cplx value) {
  return fmt_i(coordinate, 10) + std::string(8, ' ') + pad_left(fmt_1pe(value.real(), 13, 5), 15) +
         pad_left(fmt_1pe(value.imag(), 13, 5), 15) + pad_left(fmt_f_fraction(std::abs(value), 5), 20) +
         pad_left(fmt_i(phase_degrees(value), 5), 13);
}

std::string trace_line(cplx trace) {
  // The trace of a real system's dynamic matrix is real; the imaginary rounding noise of a
  // synthesised complex matrix prints as the exact 0. it stands for.
  auto part = [](double v) { return v == 0.0 ? std::string("0.") : trim(fmt_1pe(v, 17, 9)); };
  double im = std::abs(trace.imag()) <= 1e-10 * std::abs(trace.real()) ? 0.0 : trace.imag();
  return " TRACE OF MATRIX = (" + part(trace.real()) + ", " + part(im) + ")";
}

void print_eigenvectors(Listing& out, const ModesListing& modes, const PrintFlags& flags) {
  if (flags.inovec == 1 || !modes.eigen || !modes.u_vectors) return;
  const CVec& values = modes.eigen->modes.eigenvalues;
  out.blank();
  out.line(" *** " + modes.subject + " EIGENVECTORS ***");
  const Eigen::Index step = flags.ialt == 1 ? 2 : 1;
  for (Eigen::Index k = 0; k < values.size(); k += step) {
    ScaledMode s = scaled_mode(*modes.u_vectors, modes.p_vectors, k);
    std::vector<int> principal;
    for (int i : solve::principal_indices(s.u, 3)) principal.push_back(i + 1);
    out.blank();
    out.line(principal_line(principal));
    out.blank();
    out.line(eigenvalue_line(static_cast<int>(k + 1), values(k)));
    if (modes.p_vectors) print_vector_table(out, "P-SYSTEM (DYNAMIC) EIGENVECTORS", s.p);
    print_vector_table(out, "U-SYSTEM (PHYSICAL) EIGENVECTORS", s.u);
  }
}

void print_orthogonality(Listing& out, const ModesListing& modes, const PrintFlags& flags) {
  if (!modes.eigen) return;
  out.blank();
  out.line(trace_line(modes.eigen->trace));
  if (modes.eigen->diagonalizes) {
    out.line(" THE EIGENVECTORS DIAGONALIZE THE DYNAMIC MATRIX");
    return;
  }
  out.line(" THE EIGENVECTORS DO NOT DIAGONALIZE THE DYNAMIC MATRIX");
  if (flags.inovec != 1)
    out.complex_matrix_by_rows("THE PARTIALLY DIAGONALIZED DYNAMIC MATRIX LISTED BY ROWS.", modes.eigen->diagonalized);
}

void print_eigenvalue_table(Listing& out, const ModesListing& modes) {
  if (!modes.eigen) return;
  const CVec& values = modes.eigen->modes.eigenvalues;
  const CMat none;  // a reference to either, not a copy of the u-vectors
  std::vector<ModeSummary> summary = summarize_modes(values, modes.u_vectors ? *modes.u_vectors : none);
  out.blank();
  out.line(" *** " + modes.subject + " EIGENVALUES ***");
  out.blank();
  out.line(" COMPLEX MODE" + pad_left("REAL PART", 14) + pad_left("IMAG PART", 14) + pad_left("MAGNITUDE", 14) +
           pad_left("FREQUENCY (CPS)", 17) + pad_left("DAMPING RATIO", 15) + "  PRINCIPAL U-COORDINATES");
  int row = 0;
  for (const auto& group : table_groups(values, modes.rows)) {
    const ModeSummary& s = summary[static_cast<std::size_t>(group.front())];
    std::string line = fmt_i(++row, 8) + std::string(5, ' ') + pad_left(fmt_1pe(s.eigenvalue.real(), 12, 5), 14) +
                       pad_left(fmt_1pe(s.eigenvalue.imag(), 12, 5), 14) + pad_left(fmt_1pe(s.magnitude, 11, 4), 14) +
                       pad_left(fmt_f(s.frequency_hz, 10, 3), 17) + pad_left(fmt_f_fraction(s.damping_ratio, 3), 15) + "  ";
    for (int p : s.principal_u) line += fmt_i(p, 4);
    out.line(line);
  }
}

void print_modes(Listing& out, const ModesListing& modes, const PrintFlags& flags) {
  print_eigenvectors(out, modes, flags);
  print_orthogonality(out, modes, flags);
  print_eigenvalue_table(out, modes);
}

}  // namespace dynalist::report
