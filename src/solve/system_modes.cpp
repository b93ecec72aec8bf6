// System modes of the synthesised model and the M.D.F. contents
// (docs/theory.md, Segment 3/4): P row k = chi_k^T (force_to_state) / a_k with
// a_k = chi_k^T E psi_k.
#include <cmath>
#include <type_traits>
#include <vector>

#include "dynalist/core/error.hpp"
#include "dynalist/solve/modal_basis.hpp"
#include "dynalist/solve/modal_blocks.hpp"
#include "dynalist/solve/synthesis.hpp"
#include "synthesis_internal.hpp"

namespace dynalist::solve {

namespace {

// Large systems apply E, to_u and force_to_state as sparse matrices (their non-zeros are a
// few per row); small ones keep the dense products, whose summation order the sample listings'
// last digits depend on.
bool sparse_products(Eigen::Index n) { return n >= detail::kBlockwiseFrom; }

void check_normalisation(cplx a, Eigen::Index k, const std::string& subject) {
  if (!(std::abs(a) > 0.0) || !std::isfinite(std::abs(a)))
    throw NumericalError(subject, "mode " + std::to_string(k + 1) + " has a zero left-right normalisation");
}

// a_k = chi_k^T E psi_k, each mode's left-right normalisation (1 when the basis is already
// normalised; guards rounding). E dense (CMat) or sparse (CSpMat: E psi_k one column at a time, so
// that no n x n product is held).
template <class MatE>
CVec normalisations(const ModalBasis& basis, const MatE& e, const std::string& subject) {
  CVec a(basis.left.cols());
  for (Eigen::Index k = 0; k < a.size(); ++k) {
    if constexpr (std::is_same_v<MatE, CSpMat>)
      a(k) = basis.left.col(k).transpose() * CVec(e * basis.right.col(k));
    else
      a(k) = basis.left.col(k).transpose() * e * basis.right.col(k);
    check_normalisation(a(k), k, subject);
  }
  return a;
}

// The same of a packed basis (a large real system: E sparse), each mode's chi_k and psi_k formed
// as complex columns for its own product, so that a_k has the bits of the complex basis's.
CVec packed_normalisations(const ModalBasis& basis, const CSpMat& e, const std::string& subject) {
  const PackedLayout part = packed_layout(basis.eigenvalues);
  CVec a(basis.eigenvalues.size());
  for (Eigen::Index k = 0; k < a.size(); ++k) {
    const CVec chi = packed_vector(basis.packed_left, part, k);
    a(k) = chi.transpose() * CVec(e * packed_vector(basis.packed_right, part, k));
    check_normalisation(a(k), k, subject);
  }
  return a;
}

CVec normalisations(const ModalBasis& basis, const SystemMatrix& e, const std::string& subject) {
  if (basis.packed()) return packed_normalisations(basis, e.sparse(), subject);
  if (sparse_products(basis.left.rows())) return normalisations(basis, e.sparse(), subject);
  return normalisations(basis, e.complex(), subject);
}

// P = chi^T force_to_state with row k divided by a_k: the left vectors alone.
template <class MatG>
CMat modal_projection(const CMat& left, const MatG& force_to_state, const CVec& a) {
  CMat p = left.transpose() * force_to_state;
  for (Eigen::Index k = 0; k < p.rows(); ++k) p.row(k) /= a(k);
  return p;
}

// Mode by mode, a real sparse matrix a times the packed column(s) of a basis with these
// eigenvalues: write(k, pair, re, im)
// with re = a column k and, for a pair (k and its conjugate k + 1), im = a column k+1. Each entry
// is the sum the product with the whole basis forms, and no product of all the columns is held.
template <class A, class Write>
void packed_mode_products(const A& a, const CVec& values, const Mat& packed, Write write) {
  const PackedLayout part = packed_layout(values);
  Vec re(a.rows()), im(a.rows());
  for (Eigen::Index k = 0; k < packed.cols(); ++k) {
    const PackedPart place = part[static_cast<std::size_t>(k)];
    if (place == PackedPart::second) continue;
    re.noalias() = a * packed.col(k);
    if (place == PackedPart::first) im.noalias() = a * packed.col(k + 1);
    write(k, place == PackedPart::first, re, im);
  }
}

// P of a packed basis (a real system): row k of chi^T force_to_state from mode k's products,
// divided by a_k; each complex entry's parts are the sums of the complex product.
CMat packed_projection(const ModalBasis& basis, const SpMat& force_to_state, const CVec& a) {
  CMat p(basis.packed_left.cols(), force_to_state.cols());
  packed_mode_products(force_to_state.transpose(), basis.eigenvalues, basis.packed_left,
                       [&](Eigen::Index k, bool pair, const Vec& re, const Vec& im) {
                         for (Eigen::Index j = 0; j < p.cols(); ++j) {
                           p(k, j) = cplx(re(j), pair ? im(j) : 0.0) / a(k);
                           if (pair) p(k + 1, j) = cplx(re(j), -im(j)) / a(k + 1);
                         }
                       });
  return p;
}

CMat modal_projection(const ModalBasis& basis, const SystemMatrix& force_to_state, const CVec& a) {
  if (basis.packed()) return packed_projection(basis, force_to_state.re.sparseView(), a);
  if (sparse_products(basis.left.rows())) return modal_projection(basis.left, force_to_state.sparse(), a);
  return modal_projection(basis.left, force_to_state.complex(), a);
}

// Psi_u = to_u psi of a packed basis, from each mode's products.
CMat packed_u_vectors(const SpMat& to_u, const ModalBasis& basis) {
  CMat u(to_u.rows(), basis.packed_right.cols());
  packed_mode_products(to_u, basis.eigenvalues, basis.packed_right, [&](Eigen::Index k, bool pair, const Vec& re, const Vec& im) {
    if (!pair) {
      u.col(k) = re.cast<cplx>();
      return;
    }
    u.col(k).real() = re, u.col(k).imag() = im;
    u.col(k + 1).real() = re, u.col(k + 1).imag() = -im;
  });
  return u;
}

// Psi_u = to_u psi (n_u x m).
CMat u_vectors_of(const SystemModel& system, const ModalBasis& basis) {
  if (basis.packed()) return packed_u_vectors(system.to_u.re.sparseView(), basis);
  if (sparse_products(system.ncolt)) return system.to_u.sparse() * basis.right;
  return system.to_u.complex() * basis.right;
}

// Two conjugate pairs of equal magnitude (identical trucks) can come out of the
// tie-break as [a-, b-, b+, a+]; the table prints one row per pair, so each
// member's partner must follow it. A no-op when the order already keeps pairs
// adjacent.
void keep_pairs_adjacent(EigenResult& r) {
  const CVec& lam = r.modes.eigenvalues;
  const Eigen::Index m = lam.size();
  std::vector<char> used(static_cast<std::size_t>(m), 0);
  std::vector<Eigen::Index> order;
  for (Eigen::Index k = 0; k < m; ++k) {
    if (used[static_cast<std::size_t>(k)]) continue;
    used[static_cast<std::size_t>(k)] = 1;
    order.push_back(k);
    if (!(lam[k].imag() < 0)) continue;
    Eigen::Index best = -1;
    double gap = 1e-8 * std::abs(lam[k]);
    for (Eigen::Index j = k + 1; j < m; ++j) {
      const double d = std::abs(lam[j] - std::conj(lam[k]));
      if (!used[static_cast<std::size_t>(j)] && d <= gap) best = j, gap = d;
    }
    if (best >= 0) {
      used[static_cast<std::size_t>(best)] = 1;
      order.push_back(best);
    }
  }
  bool identity = true;
  for (Eigen::Index k = 0; k < m; ++k) identity = identity && order[static_cast<std::size_t>(k)] == k;
  if (identity) return;
  unpack_basis(r.modes);  // a packed basis keeps its pairs adjacent: this is a complex basis's case
  Eigen::PermutationMatrix<Eigen::Dynamic> perm(m);  // column k of the result = old column order[k]
  for (Eigen::Index k = 0; k < m; ++k) perm.indices()[order[static_cast<std::size_t>(k)]] = static_cast<int>(k);
  r.modes.eigenvalues = perm * r.modes.eigenvalues;
  r.modes.right = r.modes.right * perm.inverse();
  r.modes.left = r.modes.left * perm.inverse();
  if (r.diagonalized.rows() == m && r.diagonalized.cols() == m) r.diagonalized = perm * r.diagonalized * perm.inverse();
}

}  // namespace

SystemModes system_modes(const SystemModel& system, const EigenOptions& options) {
  SystemModes out;
  if (system.ncolt == 0) throw NumericalError("system", "the synthesised system has no degrees of freedom (NCOLT = 0)");
  EigenOptions o = options;
  o.keep_schur = true;  // for the near-defective blocks, which would compute it again
  // Packed vectors only where the products with them are sparse: the small systems' dense complex
  // products keep their summation order.
  o.keep_packed = options.keep_packed && sparse_products(system.ncolt);
  out.eigen = system.real ? solve_real(system.E.re, system.F.re, "system", o)
                          : solve_complex(system.E.cx, system.F.cx, "system", o);
  keep_pairs_adjacent(out.eigen);
  out.u_vectors = u_vectors_of(system, out.eigen.modes);
  return out;
}

namespace {

std::vector<ModalBlock> system_blocks(const SystemModel& system, const EigenResult& eigen, std::vector<std::string>& warnings) {
  if (system.real)
    return near_defective_blocks(system.E.re, system.F.re, eigen, system.to_u.re, system.force_to_state.re, warnings);
  return near_defective_blocks(system.E.cx, system.F.cx, eigen, system.to_u.cx, system.force_to_state.cx, warnings);
}

// The M.D.F. content but for the u-vectors, the force projection and the blocks.
ModalData unprojected(const SystemModel& system, const ModalBasis& basis) {
  ModalData md = system.assembled;  // phi, beta, M, C, K, names, truncated
  md.system = true;
  md.nu = system.nu;
  md.truncated = system.truncated;
  md.eigenvalues = basis.eigenvalues;
  return md;
}

}  // namespace

ModalData system_modal_data(const SystemModel& system, const SystemModes& modes, std::vector<std::string>& warnings) {
  const ModalBasis& basis = modes.eigen.modes;
  ModalData md = unprojected(system, basis);
  md.force_projection = modal_projection(basis, system.force_to_state, normalisations(basis, system.E, "system"));
  md.u_vectors = modes.u_vectors;
  md.blocks = system_blocks(system, modes.eigen, warnings);
  return md;
}

ModalData take_modal_data(const SystemModel& system, SystemModes& modes, std::vector<std::string>& warnings) {
  ModalBasis& basis = modes.eigen.modes;
  ModalData md = unprojected(system, basis);
  const CVec a = normalisations(basis, system.E, "system");
  basis.right = CMat();  // past the u-vectors and a, the projection needs chi alone
  basis.packed_right = Mat();
  md.force_projection = modal_projection(basis, system.force_to_state, a);
  md.u_vectors = std::move(modes.u_vectors);
  basis.left = CMat();  // the blocks read the eigenvalues, conditions and Schur form alone
  basis.packed_left = Mat();
  md.blocks = system.real ? take_near_defective_blocks(system.E.re, system.F.re, modes.eigen, system.to_u.re,
                                                       system.force_to_state.re, warnings)
                          : system_blocks(system, modes.eigen, warnings);  // a complex system keeps no Schur form
  return md;
}

SystemModes solve_system(const SystemModel& system, const EigenOptions& options) {
  SystemModes out = system_modes(system, options);
  out.modal = system_modal_data(system, out, out.eigen.warnings);
  out.eigen.schur.reset();  // only the blocks need the Schur form
  return out;
}

ModalData component_modal_data(const model::ComponentModel& component, const ComponentModes& modes) {
  const int nf = component.nfree, n = component.n();
  const std::string subject = "component " + model::component_name(component.name);
  if (nf == 0) throw NumericalError(subject, "a component without free coordinates has no modes for the M.D.F.");
  ModalData md;
  md.system = false;
  md.component_names = {component.name};
  md.nu = component.nu;
  md.truncated = false;
  md.eigenvalues = modes.eigen.modes.eigenvalues;
  md.u_vectors = modes.u_vectors;

  // Free partition: E_ff = diag(I, M_ff), g_f = [0 ; PHI_f^T f_u].
  Mat e = Mat::Zero(2 * nf, 2 * nf);
  e.topLeftCorner(nf, nf).setIdentity();
  e.bottomRightCorner(nf, nf) = component.mass.bottomRightCorner(nf, nf);
  Mat g = Mat::Zero(2 * nf, component.nu);
  g.bottomRows(nf) = component.phi.rightCols(nf).transpose();
  const CMat ec = e.cast<cplx>(), gc = g.cast<cplx>();
  const ModalBasis& basis = modes.eigen.modes;
  md.force_projection = sparse_products(ec.rows())
                            ? modal_projection(basis.left, CSpMat(gc.sparseView()), normalisations(basis, CSpMat(ec.sparseView()), subject))
                            : modal_projection(basis.left, gc, normalisations(basis, ec, subject));

  Mat beta = Mat::Zero(n, nf);
  beta.bottomRows(nf).setIdentity();
  md.phi = component.phi.sparseView();
  md.beta = beta.sparseView();
  md.mass = component.mass.sparseView();
  md.damping = component.damping.sparseView();
  md.stiffness = component.stiffness.sparseView();
  return md;
}

}  // namespace dynalist::solve
