// Segment 1: the component eigenproblem over the free partition (constrained p held at zero).
#include "dynalist/solve/component_modes.hpp"

#include <Eigen/LU>

#include "dynalist/core/error.hpp"

namespace dynalist::solve {

ComponentModes solve_component(const model::ComponentModel& c, const EigenOptions& options) {
  const std::string subject = "component " + model::component_name(c.name);
  const Eigen::Index n = c.n(), nf = c.nfree, nc = c.ncon;
  if (nf <= 0) throw NumericalError(subject, "the component has no free p-coordinates: no eigenproblem to solve");
  if (nc < 0 || c.mass.rows() != n || c.mass.cols() != n || c.damping.rows() != n || c.damping.cols() != n ||
      c.stiffness.rows() != n || c.stiffness.cols() != n || c.phi.cols() != n || c.phi.rows() != c.nu)
    throw NumericalError(subject, "the component matrices do not match NU, NCON and NFREE");

  const Mat m_ff = c.mass.bottomRightCorner(nf, nf);
  const Mat c_ff = c.damping.bottomRightCorner(nf, nf);
  const Mat k_ff = c.stiffness.bottomRightCorner(nf, nf);
  Eigen::FullPivLU<Mat> mass_lu(m_ff);
  if (!mass_lu.isInvertible()) throw NumericalError(subject, "singular mass matrix of the free partition");

  // First-order form over x_f = [p_f ; p_f']: E = diag(I, M_ff), F = [[0, I], [-K_ff, -C_ff]].
  Mat E = Mat::Zero(2 * nf, 2 * nf), F = Mat::Zero(2 * nf, 2 * nf);
  E.topLeftCorner(nf, nf).setIdentity();
  E.bottomRightCorner(nf, nf) = m_ff;
  F.topRightCorner(nf, nf).setIdentity();
  F.bottomLeftCorner(nf, nf) = -k_ff;
  F.bottomRightCorner(nf, nf) = -c_ff;

  ComponentModes out;
  out.eigen = solve_real(E, F, subject, options);
  const Eigen::Index m = out.eigen.modes.eigenvalues.size();
  out.p_vectors = CMat::Zero(n, m);
  out.p_vectors.bottomRows(nf) = out.eigen.modes.right.topRows(nf);
  out.u_vectors = c.phi.cast<cplx>() * out.p_vectors;
  return out;
}

}  // namespace dynalist::solve
