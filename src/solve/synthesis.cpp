// Segment 3 assembly (docs/theory.md): per component z = [p_c ; p_c' ; eta], projected with
// L = blockdiag(I, X_r); constraints G u = 0 eliminate the KDEP coordinates (z = B w) and
// W^T removes the constraint forces, W^T S = 0. With no modes this is Direct Sub-Systems.
//
// Two ways to form E_s = W^T E_z B, F_s = W^T F_z B, to_u = U B and g_s = W^T g_z, the same
// numbers to rounding (docs/theory.md, "Synthesis"): small systems by dense products (their
// summation order fixes the sample listings' last digits), large ones block-wise, with E_z,
// F_z, U, g_z, B and W^T sparse, in real arithmetic when no component has modes, so the cost
// is O(nnz) plus the dense outputs.
#include <Eigen/LU>
#include <algorithm>
#include <type_traits>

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

// The projected components and where the eliminated coordinates sit in z.
struct Stacked {
  detail::Layout lay;
  std::vector<ComponentBlocks> blocks;
  std::vector<int> z_offset;
  int nz = 0;
  bool real = false, truncated = false;
  std::vector<int> zd, zdv;  // z positions of p_d and p_d' (KDEP order)
  std::vector<int> kept;     // every other z position, ascending: the w coordinates
};

Stacked stack(const std::vector<ComponentData>& cdf, const SynthesisInput& in) {
  Stacked s;
  s.lay = detail::layout_of(cdf, in);
  int total_modes = 0;
  for (int ci : in.components) {
    const ComponentData& cd = cdf[static_cast<std::size_t>(ci)];
    s.blocks.push_back(project(cd));
    s.z_offset.push_back(s.nz);
    const int m = static_cast<int>(s.blocks.back().e.rows()) - 2 * cd.model.ncon;
    s.nz += static_cast<int>(s.blocks.back().e.rows());
    total_modes += m;
    if (m < 2 * cd.model.nfree) s.truncated = true;
  }
  s.real = total_modes == 0;

  const std::size_t ncomp = in.components.size();
  const int nrowg = static_cast<int>(in.kdep.size());
  s.zd.resize(static_cast<std::size_t>(nrowg));
  s.zdv.resize(static_cast<std::size_t>(nrowg));
  std::vector<char> dependent(static_cast<std::size_t>(s.nz), 0);
  for (int k = 0; k < nrowg; ++k) {
    const int p = in.kdep[static_cast<std::size_t>(k)];
    std::size_t a = 0;
    while (a + 1 < ncomp && s.lay.p_offset[a + 1] <= p) ++a;
    const int local = p - s.lay.p_offset[a];
    const int nc = cdf[static_cast<std::size_t>(in.components[a])].model.ncon;
    s.zd[static_cast<std::size_t>(k)] = s.z_offset[a] + local;
    s.zdv[static_cast<std::size_t>(k)] = s.z_offset[a] + nc + local;
    dependent[static_cast<std::size_t>(s.zd[static_cast<std::size_t>(k)])] = 1;
    dependent[static_cast<std::size_t>(s.zdv[static_cast<std::size_t>(k)])] = 1;
  }
  for (int i = 0; i < s.nz; ++i)
    if (!dependent[static_cast<std::size_t>(i)]) s.kept.push_back(i);
  return s;
}

// ---- dense products (small systems) ----

void combine_dense(const Stacked& st, const SynthesisInput& in, SystemModel& sys) {
  const auto& lay = st.lay;
  const int nz = st.nz, nw = static_cast<int>(st.kept.size());
  const auto& kept = st.kept;
  const auto& zd = st.zd;
  const auto& zdv = st.zdv;
  CMat ez = CMat::Zero(nz, nz), fz = CMat::Zero(nz, nz), force_z = CMat::Zero(nz, lay.nu);
  CMat disp = CMat::Zero(lay.nu, nz), vel = CMat::Zero(lay.nu, nz);
  for (std::size_t a = 0; a < st.blocks.size(); ++a) {
    const auto& b = st.blocks[a];
    const auto k = b.e.rows();
    const auto nu = b.disp.rows();
    ez.block(st.z_offset[a], st.z_offset[a], k, k) = b.e;
    fz.block(st.z_offset[a], st.z_offset[a], k, k) = b.f;
    force_z.block(st.z_offset[a], lay.u_offset[a], k, nu) = b.force;
    disp.block(lay.u_offset[a], st.z_offset[a], nu, k) = b.disp;
    vel.block(lay.u_offset[a], st.z_offset[a], nu, k) = b.vel;
  }

  const int nrowg = static_cast<int>(zd.size());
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

  // A real system's imaginary parts are exact zeros: its real parts are the system.
  const auto put = [&](SystemMatrix& m, CMat value) {
    if (sys.real)
      m.re = value.real();
    else
      m.cx = std::move(value);
  };
  put(sys.E, wt * ez * b);
  put(sys.F, wt * fz * b);
  put(sys.to_u, disp * b);
  put(sys.force_to_state, wt * force_z);
}

// ---- block-wise products (large systems) ----

template <class T>
using Sparse = Eigen::SparseMatrix<T>;
template <class T>
using Dense = Eigen::Matrix<T, Eigen::Dynamic, Eigen::Dynamic>;
template <class T>
using Triplets = std::vector<Eigen::Triplet<T>>;

// A component block in the arithmetic of the system (real parts when the system is real: its
// imaginary parts are exact zeros then).
template <class T>
T entry(const CMat& m, Eigen::Index i, Eigen::Index j) {
  if constexpr (std::is_same_v<T, double>)
    return m(i, j).real();
  else
    return m(i, j);
}

template <class T>
void add_block(Triplets<T>& t, const CMat& block, int r0, int c0) {
  for (Eigen::Index j = 0; j < block.cols(); ++j)
    for (Eigen::Index i = 0; i < block.rows(); ++i)
      if (const T v = entry<T>(block, i, j); v != T(0))
        t.emplace_back(r0 + static_cast<int>(i), c0 + static_cast<int>(j), v);
}

template <class T>
Sparse<T> from_triplets(Eigen::Index rows, Eigen::Index cols, const Triplets<T>& t) {
  Sparse<T> m(rows, cols);
  m.setFromTriplets(t.begin(), t.end());
  m.makeCompressed();
  return m;
}

// m, dense, into the part of `to` of its arithmetic.
template <class T>
void put_dense(SystemMatrix& to, const Sparse<T>& m) {
  Dense<T>& d = [&]() -> Dense<T>& {
    if constexpr (std::is_same_v<T, double>)
      return to.re;
    else
      return to.cx;
  }();
  d = Dense<T>::Zero(m.rows(), m.cols());
  for (Eigen::Index j = 0; j < m.outerSize(); ++j)
    for (typename Sparse<T>::InnerIterator it(m, j); it; ++it) d(it.row(), j) = it.value();
}

// The columns `cols` of a sparse matrix, dense (rows x cols.size()).
template <class T>
Dense<T> dense_columns(const Sparse<T>& m, const std::vector<int>& cols) {
  Dense<T> d = Dense<T>::Zero(m.rows(), static_cast<Eigen::Index>(cols.size()));
  for (std::size_t c = 0; c < cols.size(); ++c)
    for (typename Sparse<T>::InnerIterator it(m, cols[c]); it; ++it) d(it.row(), static_cast<Eigen::Index>(c)) = it.value();
  return d;
}

// X = -A^-1 R for the columns of R (sparse) that hold non-zeros; each found column j of X is
// handed to put(j, x) (the zero columns of R give zero columns of X).
template <class T, class Put>
void solve_touched(const Eigen::FullPivLU<Dense<T>>& lu, const Sparse<T>& r, Put put) {
  constexpr Eigen::Index kBlock = 64;  // columns per dense right-hand side
  std::vector<int> touched;
  for (Eigen::Index j = 0; j < r.outerSize(); ++j)
    if (r.col(j).nonZeros() > 0) touched.push_back(static_cast<int>(j));
  for (std::size_t first = 0; first < touched.size(); first += kBlock) {
    const std::vector<int> cols(touched.begin() + static_cast<std::ptrdiff_t>(first),
                                touched.begin() + static_cast<std::ptrdiff_t>(std::min(first + kBlock, touched.size())));
    const Dense<T> x = -lu.solve(dense_columns(r, cols));
    for (std::size_t c = 0; c < cols.size(); ++c) put(cols[c], x.col(static_cast<Eigen::Index>(c)));
  }
}

template <class T>
Eigen::FullPivLU<Dense<T>> checked_lu(const Dense<T>& a, const char* message) {
  Eigen::FullPivLU<Dense<T>> lu(a);
  lu.setThreshold(1e-10);
  if (!lu.isInvertible()) throw NumericalError("system", message);
  return lu;
}

template <class T>
void combine_blockwise(const Stacked& st, const SynthesisInput& in, SystemModel& sys) {
  const auto& lay = st.lay;
  const int nz = st.nz, nw = static_cast<int>(st.kept.size()), nrowg = static_cast<int>(st.zd.size());
  Triplets<T> te, tf, tg, tdisp, tvel;
  for (std::size_t a = 0; a < st.blocks.size(); ++a) {
    const auto& b = st.blocks[a];
    add_block(te, b.e, st.z_offset[a], st.z_offset[a]);
    add_block(tf, b.f, st.z_offset[a], st.z_offset[a]);
    add_block(tg, b.force, st.z_offset[a], lay.u_offset[a]);
    add_block(tdisp, b.disp, lay.u_offset[a], st.z_offset[a]);
    add_block(tvel, b.vel, lay.u_offset[a], st.z_offset[a]);
  }
  const Sparse<T> ez = from_triplets(nz, nz, te), fz = from_triplets(nz, nz, tf);
  const Sparse<T> force_z = from_triplets(nz, lay.nu, tg);
  const Sparse<T> disp = from_triplets(lay.nu, nz, tdisp), vel = from_triplets(lay.nu, nz, tvel);

  // w position of each z position (-1 for the eliminated ones).
  std::vector<int> w_of_z(static_cast<std::size_t>(nz), -1);
  for (int j = 0; j < nw; ++j) w_of_z[static_cast<std::size_t>(st.kept[static_cast<std::size_t>(j)])] = j;
  Triplets<T> tb, twt;
  for (int j = 0; j < nw; ++j) {
    tb.emplace_back(st.kept[static_cast<std::size_t>(j)], j, T(1));
    twt.emplace_back(j, st.kept[static_cast<std::size_t>(j)], T(1));
  }
  if (nrowg > 0) {
    const Sparse<T> g = constraint_matrix(in, lay.nu).template cast<T>();
    // Displacement and velocity constraints on z; B's KDEP rows are -(G U)_d^-1 (G U)_w.
    const Sparse<T> c1 = (g * disp).pruned(), c2 = (g * vel).pruned();
    const auto lu = checked_lu<T>(dense_columns(c1, st.zd), "(G PHI)_d is singular");
    auto kept_columns = [&](const Sparse<T>& c) {
      Triplets<T> t;
      for (int j = 0; j < nw; ++j)
        for (typename Sparse<T>::InnerIterator it(c, st.kept[static_cast<std::size_t>(j)]); it; ++it)
          t.emplace_back(static_cast<int>(it.row()), j, it.value());
      return from_triplets(nrowg, nw, t);
    };
    auto rows_to = [&](const std::vector<int>& z_rows) {
      return [&tb, rows = &z_rows](int j, const auto& x) {
        for (Eigen::Index k = 0; k < x.size(); ++k)
          if (x(k) != T(0)) tb.emplace_back((*rows)[static_cast<std::size_t>(k)], j, x(k));
      };
    };
    solve_touched<T>(lu, kept_columns(c1), rows_to(st.zd));
    solve_touched<T>(lu, kept_columns(c2), rows_to(st.zdv));

    // Constraint forces S mu (only momentum rows); W^T = E_keep - S_keep S_d^-1 E_pd', with
    // (S_keep S_d^-1)^T = S_d^-T S_keep^T solved for the kept rows S touches.
    const Sparse<T> s = (force_z * Sparse<T>(g.transpose())).pruned();
    const Sparse<T> st_rows = Sparse<T>(s.transpose());  // column z = row z of S
    const auto lus = checked_lu<T>(dense_columns(st_rows, st.zdv), "the constraint forces cannot be eliminated");
    Triplets<T> tk;
    for (int j = 0; j < nw; ++j)
      for (typename Sparse<T>::InnerIterator it(st_rows, st.kept[static_cast<std::size_t>(j)]); it; ++it)
        tk.emplace_back(static_cast<int>(it.row()), j, it.value());
    solve_touched<T>(lus, from_triplets(nrowg, nw, tk), [&](int j, const auto& x) {
      for (Eigen::Index k = 0; k < x.size(); ++k)  // x = -(S_keep S_d^-1) row j
        if (x(k) != T(0)) twt.emplace_back(j, st.zdv[static_cast<std::size_t>(k)], x(k));
    });
  }
  const Sparse<T> b = from_triplets(nz, nw, tb), wt = from_triplets(nw, nz, twt);
  put_dense<T>(sys.E, Sparse<T>(wt * Sparse<T>(ez * b)));
  put_dense<T>(sys.F, Sparse<T>(wt * Sparse<T>(fz * b)));
  put_dense<T>(sys.to_u, Sparse<T>(disp * b));
  put_dense<T>(sys.force_to_state, Sparse<T>(wt * force_z));
}

}  // namespace

CMat SystemMatrix::complex() const { return cx.size() > 0 || re.size() == 0 ? cx : CMat(re.cast<cplx>()); }

CSpMat SystemMatrix::sparse() const {
  if (cx.size() > 0 || re.size() == 0) return cx.sparseView();
  return SpMat(re.sparseView()).cast<cplx>();
}

SystemModel detail::synthesize_with(const std::vector<ComponentData>& cdf, const SynthesisInput& in, Products products) {
  if (const auto problems = check_synthesis(cdf, in); !problems.empty())
    throw NumericalError("system", problems.front().message);

  const Stacked st = stack(cdf, in);
  SystemModel sys;
  sys.nu = st.lay.nu;
  sys.np = st.lay.np;
  sys.ncolt = static_cast<int>(st.kept.size());
  sys.u_offset = st.lay.u_offset;
  sys.p_offset = st.lay.p_offset;
  sys.real = st.real;
  sys.truncated = st.truncated;
  if (products == Products::automatic) products = st.nz < kBlockwiseFrom ? Products::dense : Products::blockwise;
  if (products == Products::dense)
    combine_dense(st, in, sys);
  else if (sys.real)
    combine_blockwise<double>(st, in, sys);
  else
    combine_blockwise<cplx>(st, in, sys);

  // Assembled uncoupled matrices and the displacement-level elimination p = beta q, in O(nnz).
  sys.assembled = detail::assemble_checked(cdf, in);
  sys.assembled.truncated = st.truncated;
  return sys;
}

SystemModel synthesize(const std::vector<ComponentData>& cdf, const SynthesisInput& in) {
  return detail::synthesize_with(cdf, in, detail::Products::automatic);
}

}  // namespace dynalist::solve
