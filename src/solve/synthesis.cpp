// Segment 3 assembly (docs/theory.md): per component z = [p_c ; p_c' ; eta], projected with
// L = blockdiag(I, X_r); constraints G u = 0 eliminate the KDEP coordinates (z = B w) and
// W^T removes the constraint forces, W^T S = 0. With no modes this is Direct Sub-Systems.
#include <Eigen/LU>

#include "dynalist/core/error.hpp"
#include "dynalist/solve/synthesis.hpp"
#include "synthesis_internal.hpp"

namespace dynalist::solve {

namespace {

// One assembled component in z-coordinates.
struct ComponentBlocks {
  CMat e, f;       // (2nc+m) square
  CMat force;      // (2nc+m) x nu : g_z = force * f_u
  CMat disp, vel;  // nu x (2nc+m): u and u' from z
};

ComponentBlocks project(const ComponentData& cd) {
  const auto& c = cd.model;
  const int nc = c.ncon, nf = c.nfree, n = c.n();
  const int m = nf > 0 ? static_cast<int>(cd.modes.eigenvalues.size()) : 0;
  if (m > 0 && (cd.modes.right.rows() != 2 * nf || cd.modes.left.rows() != 2 * nf || cd.modes.right.cols() != m ||
                cd.modes.left.cols() != m))
    throw NumericalError("component " + model::component_name(c.name),
                         "the modes on the component data file do not match its free coordinates");

  // x = [p ; p'] reordered to y = [p_c ; p_c' ; p_f ; p_f'].
  std::vector<int> x_of_y(static_cast<std::size_t>(2 * n));
  for (int i = 0; i < nc; ++i) {
    x_of_y[static_cast<std::size_t>(i)] = i;
    x_of_y[static_cast<std::size_t>(nc + i)] = n + i;
  }
  for (int i = 0; i < nf; ++i) {
    x_of_y[static_cast<std::size_t>(2 * nc + i)] = nc + i;
    x_of_y[static_cast<std::size_t>(2 * nc + nf + i)] = n + nc + i;
  }
  Mat ex = Mat::Zero(2 * n, 2 * n), fx = Mat::Zero(2 * n, 2 * n), gx = Mat::Zero(2 * n, c.nu);
  ex.topLeftCorner(n, n).setIdentity();
  ex.bottomRightCorner(n, n) = c.mass;
  fx.topRightCorner(n, n).setIdentity();
  fx.bottomLeftCorner(n, n) = -c.stiffness;
  fx.bottomRightCorner(n, n) = -c.damping;
  gx.bottomRows(n) = c.phi.transpose();
  Mat ey(2 * n, 2 * n), fy(2 * n, 2 * n), gy(2 * n, c.nu);
  for (int i = 0; i < 2 * n; ++i) {
    const int xi = x_of_y[static_cast<std::size_t>(i)];
    gy.row(i) = gx.row(xi);
    for (int j = 0; j < 2 * n; ++j) {
      ey(i, j) = ex(xi, x_of_y[static_cast<std::size_t>(j)]);
      fy(i, j) = fx(xi, x_of_y[static_cast<std::size_t>(j)]);
    }
  }
  const int nz = 2 * nc + m;
  CMat t = CMat::Zero(2 * n, nz), l = CMat::Zero(2 * n, nz);
  t.topLeftCorner(2 * nc, 2 * nc).setIdentity();
  l.topLeftCorner(2 * nc, 2 * nc).setIdentity();
  if (m > 0) {
    t.bottomRightCorner(2 * nf, m) = cd.modes.right;
    l.bottomRightCorner(2 * nf, m) = cd.modes.left;
  }
  ComponentBlocks b;
  b.e = l.transpose() * ey.cast<cplx>() * t;
  b.f = l.transpose() * fy.cast<cplx>() * t;
  b.force = l.transpose() * gy.cast<cplx>();
  b.disp = CMat::Zero(c.nu, nz);
  b.vel = CMat::Zero(c.nu, nz);
  b.disp.leftCols(nc) = c.phi.leftCols(nc).cast<cplx>();
  b.vel.middleCols(nc, nc) = c.phi.leftCols(nc).cast<cplx>();
  if (m > 0) {
    const CMat phif = c.phi.rightCols(nf).cast<cplx>();
    b.disp.rightCols(m) = phif * cd.modes.right.topRows(nf);
    b.vel.rightCols(m) = phif * cd.modes.right.bottomRows(nf);
  }
  return b;
}

}  // namespace

SystemModel synthesize(const std::vector<ComponentData>& cdf, const SynthesisInput& in) {
  if (const auto problems = check_synthesis(cdf, in); !problems.empty())
    throw NumericalError("system", problems.front().message);

  const detail::Layout lay = detail::layout_of(cdf, in);
  const std::size_t ncomp = in.components.size();
  std::vector<ComponentBlocks> blocks;
  std::vector<int> z_offset;
  int nz = 0, total_modes = 0;
  bool truncated = false;
  for (int ci : in.components) {
    const ComponentData& cd = cdf[static_cast<std::size_t>(ci)];
    blocks.push_back(project(cd));
    z_offset.push_back(nz);
    const int m = static_cast<int>(blocks.back().e.rows()) - 2 * cd.model.ncon;
    nz += static_cast<int>(blocks.back().e.rows());
    total_modes += m;
    if (m < 2 * cd.model.nfree) truncated = true;
  }

  // Uncoupled system in z.
  CMat ez = CMat::Zero(nz, nz), fz = CMat::Zero(nz, nz), force_z = CMat::Zero(nz, lay.nu);
  CMat disp = CMat::Zero(lay.nu, nz), vel = CMat::Zero(lay.nu, nz);
  for (std::size_t a = 0; a < ncomp; ++a) {
    const auto& b = blocks[a];
    const auto k = b.e.rows();
    const auto nu = b.disp.rows();
    ez.block(z_offset[a], z_offset[a], k, k) = b.e;
    fz.block(z_offset[a], z_offset[a], k, k) = b.f;
    force_z.block(z_offset[a], lay.u_offset[a], k, nu) = b.force;
    disp.block(lay.u_offset[a], z_offset[a], nu, k) = b.disp;
    vel.block(lay.u_offset[a], z_offset[a], nu, k) = b.vel;
  }

  // z positions of p_d and p_d' (KDEP order); everything else is w.
  const int nrowg = static_cast<int>(in.kdep.size());
  std::vector<int> zd(static_cast<std::size_t>(nrowg)), zdv(static_cast<std::size_t>(nrowg));
  std::vector<char> dependent(static_cast<std::size_t>(nz), 0);
  for (int k = 0; k < nrowg; ++k) {
    const int p = in.kdep[static_cast<std::size_t>(k)];
    std::size_t a = 0;
    while (a + 1 < ncomp && lay.p_offset[a + 1] <= p) ++a;
    const int local = p - lay.p_offset[a];
    const int nc = cdf[static_cast<std::size_t>(in.components[a])].model.ncon;
    zd[static_cast<std::size_t>(k)] = z_offset[a] + local;
    zdv[static_cast<std::size_t>(k)] = z_offset[a] + nc + local;
    dependent[static_cast<std::size_t>(zd[static_cast<std::size_t>(k)])] = 1;
    dependent[static_cast<std::size_t>(zdv[static_cast<std::size_t>(k)])] = 1;
  }
  std::vector<int> kept;
  for (int i = 0; i < nz; ++i)
    if (!dependent[static_cast<std::size_t>(i)]) kept.push_back(i);
  const int nw = static_cast<int>(kept.size());

  const CMat g = detail::constraint_g(in, lay.nu).cast<cplx>();
  CMat b = CMat::Zero(nz, nw), wt = CMat::Zero(nw, nz);
  for (int j = 0; j < nw; ++j) {
    b(kept[static_cast<std::size_t>(j)], j) = 1.0;
    wt(j, kept[static_cast<std::size_t>(j)]) = 1.0;
  }
  if (nrowg > 0) {
    const CMat c1 = g * disp, c2 = g * vel;  // displacement and velocity constraints on z
    CMat ad(nrowg, nrowg), c1w(nrowg, nw), c2w(nrowg, nw);
    for (int k = 0; k < nrowg; ++k) ad.col(k) = c1.col(zd[static_cast<std::size_t>(k)]);
    for (int j = 0; j < nw; ++j) {
      c1w.col(j) = c1.col(kept[static_cast<std::size_t>(j)]);
      c2w.col(j) = c2.col(kept[static_cast<std::size_t>(j)]);
    }
    Eigen::FullPivLU<CMat> lu(ad);
    lu.setThreshold(1e-10);
    if (!lu.isInvertible()) throw NumericalError("system", "(G PHI)_d is singular");
    const CMat rd = -lu.solve(c1w), rdv = -lu.solve(c2w);
    for (int k = 0; k < nrowg; ++k) {
      b.row(zd[static_cast<std::size_t>(k)]) = rd.row(k);
      b.row(zdv[static_cast<std::size_t>(k)]) = rdv.row(k);
    }
    // Constraint forces S mu (only momentum rows); W^T = E_keep - S_keep S_d^-1 E_pd'.
    const CMat s = force_z * g.transpose();
    CMat sd(nrowg, nrowg), skeep(nw, nrowg);
    for (int k = 0; k < nrowg; ++k) sd.row(k) = s.row(zdv[static_cast<std::size_t>(k)]);
    for (int j = 0; j < nw; ++j) skeep.row(j) = s.row(kept[static_cast<std::size_t>(j)]);
    Eigen::FullPivLU<CMat> lus(sd.transpose());
    lus.setThreshold(1e-10);
    if (!lus.isInvertible()) throw NumericalError("system", "the constraint forces cannot be eliminated");
    const CMat coef = lus.solve(skeep.transpose()).transpose();  // S_keep S_d^-1
    for (int k = 0; k < nrowg; ++k) wt.col(zdv[static_cast<std::size_t>(k)]) -= coef.col(k);
  }

  SystemModel sys;
  sys.nu = lay.nu;
  sys.np = lay.np;
  sys.ncolt = nw;
  sys.u_offset = lay.u_offset;
  sys.p_offset = lay.p_offset;
  sys.E = wt * ez * b;
  sys.F = wt * fz * b;
  sys.to_u = disp * b;
  sys.force_to_state = wt * force_z;
  sys.real = total_modes == 0;
  if (sys.real) {  // exact zeros, so solve_real sees the same numbers
    sys.E = sys.E.real().cast<cplx>();
    sys.F = sys.F.real().cast<cplx>();
    sys.to_u = sys.to_u.real().cast<cplx>();
    sys.force_to_state = sys.force_to_state.real().cast<cplx>();
  }
  sys.truncated = truncated;

  // Assembled uncoupled matrices and the displacement-level elimination p = beta q, in O(nnz).
  sys.assembled = detail::assemble_checked(cdf, in);
  sys.assembled.truncated = truncated;
  return sys;
}

}  // namespace dynalist::solve
