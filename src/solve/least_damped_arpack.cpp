// The largest-magnitude eigenvalues of an operator given by its action, by ARPACK-NG's
// implicitly restarted Arnoldi iteration in complex arithmetic (znaupd / zneupd, reverse
// communication, standard problem: the caller's operator already is the shift-invert one).
// ARPACK locks converged Ritz values and deflates them from the restarts, which keeps a
// cluster larger than the basis converging; when the restarts run out it still returns the
// values that converged, and the result says how many.
// ARPACK keeps its iteration state in Fortran SAVE variables between the reverse-communication
// calls, so it is not reentrant: one iteration runs at a time in the process (a lock held from
// the first znaupd to zneupd), and a parallel sweep's points take turns for that part.
#include <arpack/arpack.hpp>

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <complex>
#include <mutex>
#include <vector>

#include "dynalist/core/error.hpp"
#include "least_damped_krylov.hpp"

namespace dynalist::solve::detail {
namespace {

std::mutex arpack_mutex;  // see the file comment

// An operator too small for ARPACK's complex driver (which needs nev + 2 <= ncv <= n): its whole
// matrix from its action on the unit vectors and a dense eigen solve, every value converged.
KrylovResult dense_largest(const std::function<void(const CVec&, CVec&)>& op, Eigen::Index dim, int wanted,
                           const std::string& subject) {
  CMat s(dim, dim);
  CVec e = CVec::Zero(dim), y;
  for (Eigen::Index j = 0; j < dim; ++j) {
    e(j) = 1;
    op(e, y);
    if (!y.allFinite()) throw NumericalError(subject, "Krylov iteration: the operator returned a non-finite vector");
    s.col(j) = y;
    e(j) = 0;
  }
  const Eigen::ComplexEigenSolver<CMat> es(s);
  if (es.info() != Eigen::Success) throw NumericalError(subject, "the small shift-invert eigenproblem did not converge");
  std::vector<Eigen::Index> order(static_cast<std::size_t>(dim));
  for (Eigen::Index i = 0; i < dim; ++i) order[static_cast<std::size_t>(i)] = i;
  std::stable_sort(order.begin(), order.end(), [&](Eigen::Index a, Eigen::Index b) {
    return std::abs(es.eigenvalues()(a)) > std::abs(es.eigenvalues()(b));
  });
  const Eigen::Index k = std::min<Eigen::Index>(std::max(wanted, 1), dim);
  KrylovResult out;
  out.values.resize(k);
  out.vectors.resize(dim, k);
  for (Eigen::Index i = 0; i < k; ++i) {
    const Eigen::Index j = order[static_cast<std::size_t>(i)];
    out.values(i) = es.eigenvalues()(j);
    out.vectors.col(i) = es.eigenvectors().col(j).normalized();
  }
  out.operator_applications = static_cast<int>(dim);
  out.converged = static_cast<int>(k);
  return out;
}

}  // namespace

KrylovResult arnoldi_largest(const std::function<void(const CVec&, CVec&)>& op, const CVec& start,
                             const KrylovOptions& options, const std::string& subject) {
  const auto dim = static_cast<a_int>(start.size());
  if (dim < 2) throw NumericalError(subject, "Krylov iteration needs an operator of dimension 2 or more");
  // ARPACK's complex driver: nev + 2 <= ncv <= n (zneupd refuses ncv = nev + 1).
  if (options.wanted + 2 > dim) return dense_largest(op, dim, options.wanted, subject);
  const a_int ncv = std::min<a_int>(std::max<a_int>(options.basis, options.wanted + 2), dim);
  const a_int nev = std::clamp<a_int>(options.wanted, 1, ncv - 2);
  const double start_norm = start.norm();
  if (!(start_norm > 0) || !std::isfinite(start_norm))
    throw NumericalError(subject, "Krylov iteration: the start vector is zero or not finite");

  CVec resid = start / start_norm;
  CMat v(dim, ncv);
  std::vector<cplx> workd(static_cast<std::size_t>(3 * dim));
  const a_int lworkl = 3 * ncv * ncv + 5 * ncv;
  std::vector<cplx> workl(static_cast<std::size_t>(lworkl));
  std::vector<double> rwork(static_cast<std::size_t>(ncv));
  a_int iparam[11] = {1, 0, options.max_restarts, 1, 0, 0, 1, 0, 0, 0, 0};  // exact shifts, mode 1
  a_int ipntr[14] = {};
  a_int ido = 0, info = 1;  // info = 1: resid holds the start vector
  const double tol = options.tolerance;

  KrylovResult out;
  CVec x(dim), y(dim);
  const std::lock_guard<std::mutex> lock(arpack_mutex);
  for (;;) {
    arpack::naupd(ido, arpack::bmat::identity, dim, arpack::which::largest_magnitude, nev, tol, resid.data(), ncv,
                  v.data(), dim, iparam, ipntr, workd.data(), workl.data(), lworkl, rwork.data(), info);
    if (ido != -1 && ido != 1) break;
    const auto in = static_cast<std::size_t>(ipntr[0] - 1), to = static_cast<std::size_t>(ipntr[1] - 1);
    x = Eigen::Map<const CVec>(workd.data() + in, dim);
    op(x, y);
    ++out.operator_applications;
    if (!y.allFinite()) throw NumericalError(subject, "Krylov iteration: the operator returned a non-finite vector");
    Eigen::Map<CVec>(workd.data() + to, dim) = y;
  }
  if (info < 0 || (info != 0 && info != 1))
    throw NumericalError(subject, "ARPACK znaupd failed (info " + std::to_string(info) + ")");
  out.restarts = static_cast<int>(iparam[2]);
  const a_int nconv = iparam[4];
  out.converged = static_cast<int>(nconv);
  if (nconv == 0) return out;

  std::vector<a_int> select(static_cast<std::size_t>(ncv), 0);
  CVec d(nev + 1);
  CMat z(dim, nev);
  std::vector<cplx> workev(static_cast<std::size_t>(2 * ncv));
  a_int info_e = 0;
  arpack::neupd(1, arpack::howmny::ritz_vectors, select.data(), d.data(), z.data(), dim, cplx(0, 0), workev.data(),
                arpack::bmat::identity, dim, arpack::which::largest_magnitude, nev, tol, resid.data(), ncv, v.data(),
                dim, iparam, ipntr, workd.data(), workl.data(), lworkl, rwork.data(), info_e);
  if (info_e != 0) throw NumericalError(subject, "ARPACK zneupd failed (info " + std::to_string(info_e) + ")");
  // The converged values, by decreasing |theta|; vectors normalised.
  std::vector<Eigen::Index> order(static_cast<std::size_t>(nconv));
  for (Eigen::Index i = 0; i < nconv; ++i) order[static_cast<std::size_t>(i)] = i;
  std::stable_sort(order.begin(), order.end(), [&](Eigen::Index a, Eigen::Index b) { return std::abs(d(a)) > std::abs(d(b)); });
  out.values.resize(nconv);
  out.vectors.resize(dim, nconv);
  for (Eigen::Index i = 0; i < nconv; ++i) {
    const Eigen::Index j = order[static_cast<std::size_t>(i)];
    out.values(i) = d(j);
    out.vectors.col(i) = z.col(j) / z.col(j).norm();
  }
  return out;
}

}  // namespace dynalist::solve::detail
