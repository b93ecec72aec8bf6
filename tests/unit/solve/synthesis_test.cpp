// Segment 3 against independent truth: a hand-assembled constrained system (beta^T M beta ...),
// the Appendix C eigenvalue table of Sample Problem 1, trace invariants and the direct
// frequency response.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>

#include <Eigen/Eigenvalues>
#include <Eigen/LU>

#include "dynalist/core/error.hpp"
#include "dynalist/solve/mode_order.hpp"
#include "dynalist/solve/synthesis.hpp"
#include "unit/solve/sp1_models.hpp"

namespace dynalist::solve {
namespace {

using model::ComponentModel;
using namespace sp1;

// ---- Independent reference: displacement-level elimination, second-order form ----
struct Reference {
  Mat phi, beta, m, c, k;
  CVec eigenvalues;  // sorted by the project order
};

Reference reference(const std::vector<ComponentModel>& comps, const Mat& g, const std::vector<int>& kdep) {
  int nu = 0, np = 0;
  for (const auto& c : comps) nu += c.nu, np += c.n();
  Reference r;
  r.phi = Mat::Zero(nu, np);
  r.m = r.c = r.k = Mat::Zero(np, np);
  int u0 = 0, p0 = 0;
  for (const auto& c : comps) {
    r.phi.block(u0, p0, c.nu, c.n()) = c.phi;
    r.m.block(p0, p0, c.n(), c.n()) = c.mass;
    r.c.block(p0, p0, c.n(), c.n()) = c.damping;
    r.k.block(p0, p0, c.n(), c.n()) = c.stiffness;
    u0 += c.nu, p0 += c.n();
  }
  // Null space of G PHI through the dependent columns.
  const Mat a = g * r.phi;
  std::vector<int> indep;
  for (int p = 0; p < np; ++p)
    if (std::find(kdep.begin(), kdep.end(), p) == kdep.end()) indep.push_back(p);
  Mat ad(a.rows(), static_cast<Eigen::Index>(kdep.size())), aq(a.rows(), static_cast<Eigen::Index>(indep.size()));
  for (std::size_t j = 0; j < kdep.size(); ++j) ad.col(static_cast<Eigen::Index>(j)) = a.col(kdep[j]);
  for (std::size_t j = 0; j < indep.size(); ++j) aq.col(static_cast<Eigen::Index>(j)) = a.col(indep[j]);
  const Mat rd = -ad.inverse() * aq;
  r.beta = Mat::Zero(np, static_cast<Eigen::Index>(indep.size()));
  for (std::size_t j = 0; j < indep.size(); ++j) r.beta(indep[j], static_cast<Eigen::Index>(j)) = 1;
  for (std::size_t j = 0; j < kdep.size(); ++j) r.beta.row(kdep[j]) = rd.row(static_cast<Eigen::Index>(j));
  const Mat mh = r.beta.transpose() * r.m * r.beta, ch = r.beta.transpose() * r.c * r.beta,
            kh = r.beta.transpose() * r.k * r.beta;
  const Eigen::Index q = mh.rows();
  Mat d = Mat::Zero(2 * q, 2 * q);
  d.topRightCorner(q, q).setIdentity();
  d.bottomLeftCorner(q, q) = -mh.lu().solve(kh);
  d.bottomRightCorner(q, q) = -mh.lu().solve(ch);
  Eigen::EigenSolver<Mat> es(d, false);
  EXPECT_EQ(es.info(), Eigen::Success);
  const std::vector<int> order = mode_order(es.eigenvalues());
  r.eigenvalues.resize(es.eigenvalues().size());
  for (std::size_t k = 0; k < order.size(); ++k) r.eigenvalues(static_cast<Eigen::Index>(k)) = es.eigenvalues()(order[k]);
  return r;
}

// Worst relative distance from each eigenvalue of a to its nearest unused one in b
// (order-free: equal-magnitude pairs may be listed in either order).
double max_relative_gap(const CVec& a, const CVec& b) {
  EXPECT_EQ(a.size(), b.size());
  std::vector<char> used(static_cast<std::size_t>(b.size()), 0);
  double worst = 0;
  for (Eigen::Index i = 0; i < a.size(); ++i) {
    Eigen::Index best = -1;
    double gap = 1e300;
    for (Eigen::Index j = 0; j < b.size(); ++j)
      if (!used[static_cast<std::size_t>(j)] && std::abs(a[i] - b[j]) < gap) gap = std::abs(a[i] - b[j]), best = j;
    if (best < 0) return 1e300;
    used[static_cast<std::size_t>(best)] = 1;
    worst = std::max(worst, gap / std::abs(b[best]));
  }
  return worst;
}

cplx trace_of(const SystemModel& s) { return s.E.complex().lu().solve(s.F.complex()).trace(); }

// ---- (d) Direct Sub-Systems on Sample Problem 1 against Appendix C ----
TEST(Synthesis, SampleProblem1DirectSubSystemsMatchesAppendixC) {
  const std::vector<ComponentData> cdf = {without_modes(carbody()), without_modes(truck(8))};
  const SynthesisInput in = sp1_syn();
  ASSERT_TRUE(check_synthesis(cdf, in).empty());
  const SystemModel sys = synthesize(cdf, in);
  EXPECT_EQ(sys.nu, 23);
  EXPECT_EQ(sys.np, 20);
  EXPECT_EQ(sys.ncolt, 32);
  EXPECT_TRUE(sys.real);
  EXPECT_FALSE(sys.truncated);
  const SystemModes modes = solve_system(sys);
  const CVec& lam = modes.eigen.modes.eigenvalues;
  ASSERT_EQ(lam.size(), 32);

  // Appendix C table: per complex mode (pair) magnitude, frequency (Hz), damping ratio.
  const double magnitude[] = {4.443, 6.898, 22.537, 23.490, 32.37, 82.75, 82.79, 86.12,
                              86.48, 88.28, 172.55, 172.55, 320.12, 320.12, 332.86, 332.86};
  const double frequency[] = {0.695, 1.065, 3.470, 3.655, 5.137, 12.517, 12.552, 10.903,
                              10.929, 14.047, 1.172, 1.171, 45.495, 45.495, 49.836, 49.836};
  const double ratio[] = {.184, .243, .253, .210, .074, .311, .304, .606, .608, .023, .999, .999, .450, .450, .339, .339};
  // One table row per complex mode: the negative-imaginary members, in printed order; each
  // has its conjugate among the eigenvalues. (Rows 13/14 are the two trucks at equal magnitude,
  // so the members of a pair need not be adjacent.)
  std::vector<cplx> rows;
  for (Eigen::Index i = 0; i < lam.size(); ++i)
    if (lam[i].imag() < 0) rows.push_back(lam[i]);
  ASSERT_EQ(rows.size(), 16u);
  for (const cplx l : rows) {
    double gap = 1e300;
    for (Eigen::Index i = 0; i < lam.size(); ++i) gap = std::min(gap, std::abs(lam[i] - std::conj(l)));
    EXPECT_LT(gap, 1e-9 * std::abs(l));
  }
  for (int k = 0; k < 16; ++k) {
    const cplx l = rows[static_cast<std::size_t>(k)];
    EXPECT_NEAR(std::abs(l), magnitude[k], 6e-4 * magnitude[k]) << "mode " << k + 1;
    EXPECT_NEAR(std::abs(l.imag()) / (2 * std::numbers::pi), frequency[k], 6e-4 * frequency[k] + 1e-3)
        << "mode " << k + 1;
    EXPECT_NEAR(-l.real() / std::abs(l), ratio[k], 1.5e-3) << "mode " << k + 1;
  }
  EXPECT_NEAR(lam[30].real(), -1.12901e2, 1e-3);
  EXPECT_NEAR(lam[30].imag(), -3.13128e2, 1e-3);
  // Each eigenpair satisfies F psi = lambda E psi and chi^T E psi = I (also after re-pairing).
  const ModalBasis& mb = modes.eigen.modes;
  for (Eigen::Index k = 0; k < lam.size(); ++k) {
    const CVec r = sys.F.complex() * mb.right.col(k) - lam[k] * (sys.E.complex() * mb.right.col(k));
    EXPECT_LT(r.norm(), 1e-9 * std::abs(lam[k]) * (sys.E.complex() * mb.right.col(k)).norm()) << "mode " << k + 1;
  }
  const CMat bio = mb.left.transpose() * sys.E.complex() * mb.right;
  EXPECT_LT((bio - CMat::Identity(32, 32)).cwiseAbs().maxCoeff(), 1e-8);
  // Conjugate partners are adjacent (one table row per complex mode): rows 13/14 are two
  // equal-magnitude pairs (the two trucks).
  for (int k = 0; k < 32; k += 2) EXPECT_LT(std::abs(lam[k + 1] - std::conj(lam[k])), 1e-8 * std::abs(lam[k])) << k;
  // (c) trace = sum of eigenvalues = the printed trace.
  const cplx tr = trace_of(sys);
  EXPECT_NEAR(tr.real(), -2.063962860e3, 5e-6);
  EXPECT_NEAR(std::abs(lam.sum() - tr), 0.0, 1e-9 * std::abs(tr));
  EXPECT_NEAR(std::abs(modes.eigen.trace - tr), 0.0, 1e-9 * std::abs(tr));

  // Principal u-coordinates of mode 1: 10 16 14 (Appendix C, legible). u14 and u16 are tied by
  // constraint 3 (u16 = u14), so only the set of the last two is determined.
  CVec u1 = modes.u_vectors.col(0);
  const auto pr = principal_indices(u1, 3);
  ASSERT_EQ(pr.size(), 3u);
  EXPECT_EQ(pr[0] + 1, 10);
  EXPECT_EQ(std::min(pr[1], pr[2]) + 1, 14);
  EXPECT_EQ(std::max(pr[1], pr[2]) + 1, 16);
  EXPECT_NEAR(std::abs(u1[13] - u1[15]), 0.0, 1e-12);
  // Mode 31: principal u-coordinates 22, 19, 23 (legible).
  const auto pr31 = principal_indices(CVec(modes.u_vectors.col(30)), 3);
  EXPECT_EQ(pr31, (std::vector<int>{21, 18, 22}));
  // Eigenvector 1 scaled at u10: u2 = (-3.07790E-03, 1.02469E-03) printed; we reach it to 1e-4
  // relative (the deck's rounded data, e.g. r0 = 1.33333333, limit the agreement).
  scale_to_unit_max(u1);
  EXPECT_NEAR(u1[1].real(), -3.07790e-3, 2e-4 * 3.0779e-3);
  EXPECT_NEAR(u1[1].imag(), 1.02469e-3, 3e-4 * 1.02469e-3);

  // The same system by displacement-level elimination (second method).
  const Reference ref = reference({truck(8), carbody(), truck(8)}, in.g, in.kdep);
  EXPECT_LT(max_relative_gap(lam, ref.eigenvalues), 1e-10);
  EXPECT_LT((Mat(modes.modal.beta) - ref.beta).norm(), 1e-12 * ref.beta.norm());
  EXPECT_LT((Mat(modes.modal.phi) - ref.phi).norm(), 1e-14);
  EXPECT_LT((Mat(modes.modal.stiffness) - ref.k).norm(), 1e-12 * ref.k.norm());
}

// ---- (a) every component mode kept == Direct Sub-Systems ----
TEST(Synthesis, AllTruckModesKeptEqualsDirectSubSystems) {
  const std::vector<ComponentData> dss = {without_modes(carbody()), without_modes(truck(8))};
  const std::vector<ComponentData> modal = {without_modes(carbody()), with_all_modes(truck(2))};
  const SynthesisInput in = sp1_syn();
  ASSERT_TRUE(check_synthesis(modal, in).empty());
  const SystemModel sm = synthesize(modal, in);
  EXPECT_FALSE(sm.real);
  EXPECT_FALSE(sm.truncated);
  EXPECT_EQ(sm.ncolt, 2 * (2 + 4 + 2 - 4) + 12 + 12);
  const CVec a = solve_system(sm).eigen.modes.eigenvalues;
  const CVec b = solve_system(synthesize(dss, in)).eigen.modes.eigenvalues;
  EXPECT_LT(max_relative_gap(a, b), 1e-10);
  const cplx tr = trace_of(sm);
  EXPECT_NEAR(std::abs(a.sum() - tr), 0.0, 1e-9 * std::abs(tr));
  EXPECT_NEAR(tr.real(), -2.063962860e3, 5e-6);
}

// ---- (b) Sample Problem 3: 8 of 12 truck modes ----
TEST(Synthesis, SampleProblem3TruncationKeepsLowModes) {
  std::vector<ComponentData> cdf = {without_modes(carbody()), with_all_modes(truck(2))};
  ASSERT_TRUE(check_mode_selection(cdf, {{}, {1, 2, 3, 4, 5, 6, 7, 8}}).empty());
  const auto warnings = keep_modes(cdf, {{}, {1, 2, 3, 4, 5, 6, 7, 8}});
  const SynthesisInput in = sp1_syn();
  const SystemModel sys = synthesize(cdf, in);
  EXPECT_EQ(sys.ncolt, 24);
  EXPECT_TRUE(sys.truncated);
  const SystemModes modes = solve_system(sys);
  const CVec exact = solve_system(synthesize({without_modes(carbody()), without_modes(truck(8))}, in))
                         .eigen.modes.eigenvalues;
  const CVec& lam = modes.eigen.modes.eigenvalues;
  ASSERT_EQ(lam.size(), 24);
  // The four lowest complex modes (below 4 Hz) are the body modes: within 1 %.
  for (int k = 0; k < 8; ++k) EXPECT_LT(std::abs(lam[k] - exact[k]) / std::abs(exact[k]), 1e-2) << "mode " << k + 1;
  EXPECT_TRUE(modes.modal.truncated);
  // Trace invariant holds for the truncated (complex) system as well.
  const cplx tr = trace_of(sys);
  EXPECT_NEAR(std::abs(lam.sum() - tr), 0.0, 1e-9 * std::abs(tr));
  (void)warnings;
}

// ---- A non-symmetric example: modal synthesis == DSS == hand reference; response ----
ComponentModel random_component(double name, int nc, int nf, int nu, unsigned seed) {
  std::mt19937 gen(seed);
  std::uniform_real_distribution<double> d(-1, 1);
  const int n = nc + nf;
  auto rnd = [&](int r, int c) {
    Mat m(r, c);
    for (int i = 0; i < r; ++i)
      for (int j = 0; j < c; ++j) m(i, j) = d(gen);
    return m;
  };
  ComponentModel c;
  c.name = name;
  c.nu = nu;
  c.ncon = nc;
  c.nfree = nf;
  const Mat a = rnd(n, n);
  c.mass = a * a.transpose() + n * Mat::Identity(n, n);
  const Mat b = rnd(n, n);
  c.stiffness = 10.0 * (b * b.transpose() + n * Mat::Identity(n, n)) + 2.0 * rnd(n, n);  // non-symmetric
  c.damping = 0.3 * Mat::Identity(n, n) + 0.1 * rnd(n, n);
  c.phi = rnd(nu, n);
  return c;
}

// Three components; constraint 1 ties a FREE-category u of component A to a constrained p of B,
// constraint 2 ties B to C.
struct Chain {
  std::vector<ComponentModel> models;
  SynthesisInput in;
};
Chain chain() {
  Chain ch;
  ComponentModel a = random_component(1.0, 1, 3, 4, 11), b = random_component(2.0, 2, 2, 3, 12),
                 c = random_component(3.0, 1, 2, 3, 13);
  // u4 of A depends only on A's free p (column 0 is A's only constrained p).
  a.phi.row(3).setZero();
  a.phi(3, 2) = 1.0;
  // B's u1 is its constrained p1; C's u1 its constrained p1.
  b.phi.row(0).setZero();
  b.phi(0, 0) = 1.0;
  c.phi.row(0).setZero();
  c.phi(0, 0) = 1.0;
  ch.models = {a, b, c};
  ch.in.components = {0, 1, 2};
  ch.in.g = Mat::Zero(2, 10);
  ch.in.g(0, 3) = 1, ch.in.g(0, 4) = -1;  // u4 (A, free) = u5 (B p1)
  ch.in.g(1, 5) = 1, ch.in.g(1, 7) = -1;  // u6 (B) = u8 (C p1)
  ch.in.kdep = {4, 8};                    // B's p1 (system p5), C's p1 (system p9)
  return ch;
}

TEST(Synthesis, NonSymmetricChainMatchesHandAssembledReference) {
  const Chain ch = chain();
  std::vector<ComponentData> modal, dss;
  for (const auto& m : ch.models) {
    modal.push_back(with_all_modes(m));
    ComponentModel all_con = m;
    all_con.ncon = m.n();
    all_con.nfree = 0;
    dss.push_back(without_modes(all_con));
  }
  ASSERT_TRUE(check_synthesis(modal, ch.in).empty());
  ASSERT_TRUE(check_synthesis(dss, ch.in).empty());
  const SystemModel sm = synthesize(modal, ch.in), sd = synthesize(dss, ch.in);
  EXPECT_EQ(sm.ncolt, 2 * (1 + 2 + 1 - 2) + 6 + 4 + 4);
  EXPECT_EQ(sd.ncolt, 2 * (4 + 4 + 3 - 2));
  const SystemModes mm = solve_system(sm), md = solve_system(sd);
  const Reference ref = reference(ch.models, ch.in.g, ch.in.kdep);
  EXPECT_LT(max_relative_gap(mm.eigen.modes.eigenvalues, ref.eigenvalues), 1e-10);
  EXPECT_LT(max_relative_gap(md.eigen.modes.eigenvalues, ref.eigenvalues), 1e-10);
  EXPECT_TRUE(mm.eigen.diagonalizes);

  // Every system mode satisfies the constraints G u = 0.
  EXPECT_LT((ch.in.g * mm.u_vectors).norm(), 1e-10 * mm.u_vectors.norm());

  // Modal response sum_k Psi_k (P_k F) / (iW - lambda_k) == direct solve of the reference.
  const int nu = 10;
  CVec force(nu);
  for (int i = 0; i < nu; ++i) force[i] = cplx(std::cos(i + 1.0), std::sin(0.5 * i));
  for (const SystemModes* s : {&mm, &md}) {
    for (double w : {0.37, 1.9, 6.0}) {
      const cplx iw(0, w);
      CVec modal_u = CVec::Zero(nu);
      for (Eigen::Index k = 0; k < s->modal.eigenvalues.size(); ++k)
        modal_u += s->modal.u_vectors.col(k) * ((s->modal.force_projection.row(k) * force)(0) /
                                                (iw - s->modal.eigenvalues[k]));
      const Mat& bt = ref.beta;
      const CMat dyn = (bt.transpose() * (ref.k - w * w * ref.m) * bt).cast<cplx>() +
                       iw * (bt.transpose() * ref.c * bt).cast<cplx>();
      const CVec q = dyn.lu().solve((bt.transpose() * ref.phi.transpose()).cast<cplx>() * force);
      const CVec direct = (ref.phi * bt).cast<cplx>() * q;
      EXPECT_LT((modal_u - direct).norm(), 1e-8 * direct.norm()) << "W = " << w;
    }
  }
}

TEST(Synthesis, ComponentModalDataGivesTheComponentResponse) {
  const ComponentModel c = random_component(4.0, 2, 3, 4, 21);
  const ComponentModes cm = solve_component(c);
  const ModalData md = component_modal_data(c, cm);
  EXPECT_FALSE(md.system);
  EXPECT_EQ(md.beta.rows(), 5);
  EXPECT_EQ(md.beta.cols(), 3);
  CVec force(4);
  force << 1.0, cplx(0, 1), -0.5, 2.0;
  const double w = 1.3;
  CVec modal_u = CVec::Zero(4);
  for (Eigen::Index k = 0; k < md.eigenvalues.size(); ++k)
    modal_u += md.u_vectors.col(k) * ((md.force_projection.row(k) * force)(0) / (cplx(0, w) - md.eigenvalues[k]));
  // Constrained p held at zero: the free partition alone.
  const Mat kf = c.stiffness.bottomRightCorner(3, 3), mf = c.mass.bottomRightCorner(3, 3),
            cf = c.damping.bottomRightCorner(3, 3), phif = c.phi.rightCols(3);
  const CMat dyn = (kf - w * w * mf).cast<cplx>() + cplx(0, w) * cf.cast<cplx>();
  const CVec direct = phif.cast<cplx>() * dyn.lu().solve(phif.transpose().cast<cplx>() * force);
  EXPECT_LT((modal_u - direct).norm(), 1e-9 * direct.norm());
}

// ---- (f) rule violations ----
TEST(SynthesisCheck, ReportsKdepCountDuplicatesFreeAndRange) {
  const std::vector<ComponentData> cdf = {without_modes(carbody()), with_all_modes(truck(2))};
  SynthesisInput in = sp1_syn();
  in.kdep = {0, 1, 12};
  auto p = check_synthesis(cdf, in);
  ASSERT_EQ(p.size(), 1u);
  EXPECT_NE(p[0].message.find("KDEP names 3 dependent p-coordinates but NROWG = 4"), std::string::npos) << p[0].message;

  in.kdep = {0, 1, 12, 0};
  p = check_synthesis(cdf, in);
  ASSERT_EQ(p.size(), 1u);
  EXPECT_EQ(p[0].message, "KDEP(4) = 1 repeats KDEP(1)");

  in.kdep = {0, 1, 12, 14};  // system p15 = p3 of the second truck: free
  p = check_synthesis(cdf, in);
  ASSERT_EQ(p.size(), 1u);
  EXPECT_EQ(p[0].p_coords, std::vector<int>{14});
  EXPECT_NE(p[0].message.find("KDEP(4) = 15 is free coordinate p3 of component 2.00 (assembled component 3)"),
            std::string::npos)
      << p[0].message;

  in.kdep = {0, 1, 12, 20};
  p = check_synthesis(cdf, in);
  ASSERT_EQ(p.size(), 1u);
  EXPECT_EQ(p[0].message, "KDEP(4) = 21 is not a system p-coordinate (1 to 20)");

  in = sp1_syn();
  in.g.conservativeResize(4, 25);
  in.g.rightCols(2).setZero();
  in.g(2, 24) = 1.0;
  p = check_synthesis(cdf, in);
  ASSERT_EQ(p.size(), 1u);
  EXPECT_EQ(p[0].message, "G(3,25) is beyond the 23 system u-coordinates (NUNCOT)");
  EXPECT_EQ(p[0].rows, std::vector<int>{2});
}

TEST(SynthesisCheck, SingularDependentBlockNamesRowsAndRank) {
  const std::vector<ComponentData> cdf = {without_modes(carbody()), without_modes(truck(8))};
  SynthesisInput in = sp1_syn();
  in.g.row(3) = in.g.row(2) * 2.0;  // row 4 repeats row 3
  auto p = check_synthesis(cdf, in);
  ASSERT_EQ(p.size(), 1u);
  EXPECT_EQ(p[0].message.rfind("the dependent p-coordinates 1 2 13 14 cannot be solved from constraint rows "
                               "1 2 3 4: (G PHI)_d is singular (rank 3 of 4)",
                               0),
            0u)
      << p[0].message;
  ASSERT_EQ(p[0].rows.size(), 1u);
  EXPECT_TRUE(p[0].rows[0] == 2 || p[0].rows[0] == 3);
  EXPECT_THROW(synthesize(cdf, in), NumericalError);

  // Dependent coordinates that the constraints do not reach (p3, p4 of the first truck).
  in = sp1_syn();
  in.kdep = {0, 1, 2, 13};
  p = check_synthesis(cdf, in);
  ASSERT_EQ(p.size(), 1u);
  EXPECT_NE(p[0].message.find("(rank 3 of 4)"), std::string::npos) << p[0].message;
}

TEST(SynthesisCheck, UnknownComponentIndex) {
  const std::vector<ComponentData> cdf = {without_modes(carbody())};
  SynthesisInput in;
  in.components = {0, 3};
  in.g = Mat::Zero(0, 0);
  const auto p = check_synthesis(cdf, in);
  ASSERT_EQ(p.size(), 1u);
  EXPECT_EQ(p[0].message, "assembled component 2 is not on the component data file");
}

TEST(Synthesis, NoConstraintsIsBlockDiagonal) {
  const std::vector<ComponentData> cdf = {without_modes(carbody()), without_modes(truck(8))};
  SynthesisInput in;
  in.components = {0};
  in.g = Mat::Zero(0, 7);
  const SystemModel s = synthesize(cdf, in);
  EXPECT_EQ(s.ncolt, 8);
  // Unconstrained: the state matrix is [[0, I], [-M^-1 K, -M^-1 C]], so trace = -trace(M^-1 C).
  const ComponentModel car = carbody();
  const double expected = -car.mass.lu().solve(car.damping).trace();
  EXPECT_NEAR(trace_of(s).real(), expected, 1e-10 * std::abs(expected));
  EXPECT_TRUE(s.real);
}

}  // namespace
}  // namespace dynalist::solve
