// Segment 4 frequency response: modal superposition against the direct sparse solve and a dense
// test-side solve of the assembled system; static correction of a truncated mode set.
#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <numeric>

#include "dynalist/core/error.hpp"
#include "dynalist/solve/response.hpp"

namespace dynalist::solve {
namespace {

constexpr double kTwoPi = 2 * std::numbers::pi;

SpMat sparse(const Mat& d) { return d.sparseView(); }

// A non-symmetric 4 p-coordinate system with one constraint (p4 = p1 - p2, so 3 independent q),
// observed at 3 u-coordinates. Modes are computed here, test-side, from the dense state space.
struct TestSystem {
  Mat m, c, k, phi, beta;
  ModalData mdf;

  explicit TestSystem(int keep_pairs = -1, bool rigid = false) {
    m = Mat::Zero(4, 4);
    m.diagonal() << 2.0, 1.5, 1.0, 0.8;
    m(0, 1) = m(1, 0) = 0.1;
    k.resize(4, 4);
    k << 900, -300, 0, 50,  //
        -300, 700, -200, 0,  //
        0, -150, 500, -100,  // asymmetric (creep-like) terms: k(2,1) != k(1,2)
        80, 0, -100, 400;
    if (rigid) k.setZero();
    c.resize(4, 4);
    c << 3, -1, 0, 0,  //
        -1, 2.5, -0.5, 0.3, //
        0, -0.5, 2, -0.2,   //
        0, 0.4, -0.2, 1.5;
    beta = Mat::Zero(4, 3);
    beta(0, 0) = beta(1, 1) = beta(2, 2) = 1;
    beta(3, 0) = 1;
    beta(3, 1) = -1;
    phi = Mat::Zero(3, 4);
    phi(0, 0) = 1;
    phi(1, 1) = 0.5;
    phi(1, 3) = 0.5;
    phi(2, 2) = 1;
    phi(2, 3) = -0.25;

    const Mat mq = beta.transpose() * m * beta, cq = beta.transpose() * c * beta, kq = beta.transpose() * k * beta;
    const Mat pb = phi * beta;  // u = pb q
    const int n = 3;
    Mat e = Mat::Identity(2 * n, 2 * n), a = Mat::Zero(2 * n, 2 * n);
    e.bottomRightCorner(n, n) = mq;
    a.topRightCorner(n, n) = Mat::Identity(n, n);
    a.bottomLeftCorner(n, n) = -kq;
    a.bottomRightCorner(n, n) = -cq;
    const Mat d = e.fullPivLu().solve(a);
    Eigen::ComplexEigenSolver<CMat> es(d.cast<cplx>());
    EXPECT_EQ(es.info(), Eigen::Success);
    CMat x = es.eigenvectors();
    CVec lam = es.eigenvalues();
    std::vector<int> order(2 * n);
    std::iota(order.begin(), order.end(), 0);
    std::sort(order.begin(), order.end(), [&](int i, int j) { return std::abs(lam(i)) < std::abs(lam(j)); });
    const CMat xinv = x.fullPivLu().inverse();
    Mat load = Mat::Zero(2 * n, 3);
    load.bottomRows(n) = pb.transpose();
    const CMat pall = xinv * e.fullPivLu().solve(load).cast<cplx>();
    const CMat psi_all = pb.cast<cplx>() * x.topRows(n);
    const int nkeep = keep_pairs < 0 ? 2 * n : 2 * keep_pairs;
    mdf.nu = 3;
    mdf.eigenvalues.resize(nkeep);
    mdf.u_vectors.resize(3, nkeep);
    mdf.force_projection.resize(nkeep, 3);
    for (int j = 0; j < nkeep; ++j) {
      mdf.eigenvalues(j) = lam(order[j]);
      mdf.u_vectors.col(j) = psi_all.col(order[j]);
      mdf.force_projection.row(j) = pall.row(order[j]);
    }
    mdf.truncated = nkeep < 2 * n;
    mdf.system = true;
    mdf.phi = sparse(phi);
    mdf.beta = sparse(beta);
    mdf.mass = sparse(m);
    mdf.damping = sparse(c);
    mdf.stiffness = sparse(k);
    all_eigenvalues = lam;
    for (int j = 0; j < 2 * n; ++j) sorted_eigenvalues.push_back(lam(order[j]));
  }
  CVec all_eigenvalues;
  std::vector<cplx> sorted_eigenvalues;

  // Dense truth: u_look = phi beta (Kq + iW Cq - W^2 Mq)^-1 beta^T phi^T F, times (iW)^KIND.
  CVec dense(const ResponseRequest& rq, double omega) const {
    const Mat pb = phi * beta;
    const CMat aq = (beta.transpose() * (k.cast<cplx>() + cplx(0, omega) * c.cast<cplx>() - omega * omega * m.cast<cplx>()) *
                     beta);
    CVec fu = CVec::Zero(3);
    const CVec f = force_vector(rq.forces, omega);
    for (std::size_t j = 0; j < rq.forces.u.size(); ++j) fu(rq.forces.u[j]) += f(static_cast<Eigen::Index>(j));
    const CVec u = pb.cast<cplx>() * aq.fullPivLu().solve(pb.transpose().cast<cplx>() * fu);
    CVec out(static_cast<Eigen::Index>(rq.look.size()));
    for (std::size_t i = 0; i < rq.look.size(); ++i)
      out(static_cast<Eigen::Index>(i)) = u(rq.look[i]) * std::pow(cplx(0, omega), rq.kind);
    return out;
  }
};

ResponseRequest base_request() {
  ResponseRequest rq;
  rq.forces.u = {0, 2};
  rq.forces.forc0 = Vec::Zero(2);
  rq.forces.forc1 = Vec::Zero(2);
  rq.forces.forc2 = Vec::Zero(2);
  rq.forces.phas0 = Vec::Zero(2);
  rq.forces.phas1 = Vec::Zero(2);
  rq.look = {0, 1, 2};
  rq.omin = 0.1;
  rq.omax = 100;
  rq.nfreq = 60;
  return rq;
}

double max_rel_error(const ResponseResult& r, const TestSystem& s, const ResponseRequest& rq) {
  double worst = 0;
  const Vec f = frequency_grid(rq.omin, rq.omax, rq.nfreq);
  for (Eigen::Index k = 0; k < f.size(); ++k) {
    const CVec truth = s.dense(rq, kTwoPi * f(k));
    for (std::size_t i = 0; i < rq.look.size(); ++i) {
      const cplx got = r.frequency[i].response(k);
      worst = std::max(worst, std::abs(got - truth(static_cast<Eigen::Index>(i))) / truth.cwiseAbs().maxCoeff());
    }
  }
  return worst;
}

// The last guard names the first non-finite quantity and its coordinate (1-based).
TEST(CheckFinite, NamesTheQuantityAndCoordinate) {
  auto message = [](const ResponseResult& r) -> std::string {
    try {
      check_finite(r, "case 4");
    } catch (const NumericalError& e) {
      return e.formatted();
    }
    return "finite";
  };
  ResponseResult r;
  r.frequency.push_back({2, Vec::Ones(3), CVec::Ones(3)});
  PeriodicCurve wave;
  wave.series.a = Vec::Ones(2);
  wave.series.b = Vec::Zero(2);
  wave.value = Vec::Zero(101);
  r.input_wave = wave;
  PeriodicCurve out = wave;
  out.u = 9;
  r.periodic.push_back(out);
  EXPECT_EQ(message(r), "finite");
  r.periodic[0].value(50) = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(message(r), "case 4: error: the periodic response at coordinate 10 is not finite");
  r.input_wave->rms = std::numeric_limits<double>::infinity();
  EXPECT_EQ(message(r), "case 4: error: the periodic input waveform is not finite");
  r.frequency[0].response(1) = cplx(0, std::numeric_limits<double>::infinity());
  EXPECT_EQ(message(r), "case 4: error: the frequency response at coordinate 3 is not finite");
  r = ResponseResult{};
  r.psd.push_back({0, Vec::Ones(2), Vec::Ones(2), Vec::Ones(2)});
  EXPECT_EQ(message(r), "finite");
  r.psd[0].rms = std::numeric_limits<double>::infinity();
  EXPECT_EQ(message(r), "case 4: error: the PSD response at coordinate 1 is not finite");
  r.psd[0].input(0) = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(message(r), "case 4: error: the input PSD is not finite");
  r = ResponseResult{};
  r.sine.push_back({1, Vec::Ones(2), Vec::Ones(2), Vec::Constant(2, std::numeric_limits<double>::infinity())});
  EXPECT_EQ(message(r), "case 4: error: the sine response at coordinate 2 is not finite");
}

TEST(FrequencyGrid, LogSpacedFromOminToOmax) {
  const Vec f = frequency_grid(0.1, 100, 150);
  ASSERT_EQ(f.size(), 151);
  EXPECT_DOUBLE_EQ(f(0), 0.1);
  EXPECT_DOUBLE_EQ(f(150), 100);
  EXPECT_NEAR(f(1) / f(0), std::pow(10.0, 3.0 / 150), 1e-14);  // 1.0471, Appendix C
  EXPECT_NEAR(f(1), 0.1047128548, 1e-9);
}

TEST(Forces, AppendixAFormAndWheelsetForce) {
  ForceDistribution fd;
  fd.u = {0};
  fd.forc0 = Vec::Constant(1, 2.0);
  fd.forc1 = Vec::Constant(1, 0.5);
  fd.forc2 = Vec::Constant(1, 0.1);
  fd.phas0 = Vec::Constant(1, 0.25);
  fd.phas1 = Vec::Constant(1, 0.01);
  const double w = 7.0;
  const cplx expect = (2.0 + cplx(0, w) * 0.5 - w * w * 0.1) * std::exp(cplx(0, -(std::numbers::pi / 2 + w * 0.01)));
  EXPECT_NEAR(std::abs(force_vector(fd, w)(0) - expect), 0, 1e-13);
  // Appendix C: gauge 5, radius 1.3333333, cone .05, creep 1.5E6 -> 2.813E+05.
  EXPECT_NEAR(wheelset_force(5.0, 1.33333333, 0.05, 1.5e6), 2.8125e5, 1.0);
  EXPECT_DOUBLE_EQ(phase_lag_degrees(cplx(0, -1)), 90.0);
  EXPECT_DOUBLE_EQ(phase_lag_degrees(cplx(-1, 0)), 180.0);  // (-180, 180]
  EXPECT_DOUBLE_EQ(phase_lag_degrees(cplx(-1, -0.0)), 180.0);
}

// Every force term and KIND: untruncated modal == direct KLU == dense truth.
TEST(FrequencyResponse, ModalEqualsDirectForEveryForceTypeAndKind) {
  TestSystem sys;
  for (int term = 0; term < 5; ++term) {
    for (int kind = 0; kind <= 2; ++kind) {
      ResponseRequest rq = base_request();
      rq.kind = kind;
      Vec* v[] = {&rq.forces.forc0, &rq.forces.forc1, &rq.forces.forc2, &rq.forces.phas0, &rq.forces.phas1};
      rq.forces.forc0 << 1.0, 0.0;
      if (term < 3) (*v[term]) << 0.7, -1.3;
      else (*v[term]) << 0.3, 0.021;  // phase lag in cycles / seconds on top of FORC0
      if (term >= 3) rq.forces.forc0 << 1.0, 2.0;
      const ResponseResult modal = compute_response(sys.mdf, rq);
      rq.method = ResponseMethod::direct;
      const ResponseResult direct = compute_response(sys.mdf, rq);
      SCOPED_TRACE("term " + std::to_string(term) + " kind " + std::to_string(kind));
      EXPECT_FALSE(modal.static_correction_applied);
      EXPECT_LT(max_rel_error(modal, sys, rq), 1e-8);
      EXPECT_LT(max_rel_error(direct, sys, rq), 1e-10);
    }
  }
}

TEST(FrequencyResponse, OnlyLookRowsInOrder) {
  TestSystem sys;
  ResponseRequest rq = base_request();
  rq.forces.forc0 << 1.0, 1.0;
  rq.look = {2, 0};
  const ResponseResult r = compute_response(sys.mdf, rq);
  ASSERT_EQ(r.frequency.size(), 2u);
  EXPECT_EQ(r.frequency[0].u, 2);
  EXPECT_EQ(r.frequency[1].u, 0);
  EXPECT_LT(max_rel_error(r, sys, rq), 1e-8);
}

TEST(StaticCorrection, ExactAtZeroFrequencyAndBetterBelowTruncatedModes) {
  TestSystem full;
  TestSystem cut(2);  // keep the lowest two of three pairs
  ASSERT_TRUE(cut.mdf.truncated);
  ResponseRequest rq = base_request();
  rq.forces.forc0 << 1.0, -0.5;
  const double f_cut = std::abs(full.sorted_eigenvalues[4]) / kTwoPi;  // first truncated mode
  rq.omin = 1e-9;  // the remaining error is O(W / |lambda_truncated|)
  rq.omax = 0.5 * f_cut;
  rq.nfreq = 40;
  const ResponseResult corrected = compute_response(cut.mdf, rq);
  EXPECT_TRUE(corrected.static_correction_applied);
  rq.static_correction = false;
  const ResponseResult plain = compute_response(cut.mdf, rq);
  EXPECT_FALSE(plain.static_correction_applied);
  const Vec f = frequency_grid(rq.omin, rq.omax, rq.nfreq);
  int better = 0;
  for (Eigen::Index k = 0; k < f.size(); ++k) {
    const CVec truth = full.dense(rq, kTwoPi * f(k));
    double ec = 0, ep = 0;
    for (int i = 0; i < 3; ++i) {
      ec = std::max(ec, std::abs(corrected.frequency[i].response(k) - truth(i)) / std::abs(truth(i)));
      ep = std::max(ep, std::abs(plain.frequency[i].response(k) - truth(i)) / std::abs(truth(i)));
    }
    if (k == 0) {
      EXPECT_LT(ec, 1e-11);  // exact as W -> 0
      EXPECT_GT(ep, 1e-4);  // the truncation error it removes
    }
    better += ec < ep;
  }
  EXPECT_EQ(better, f.size());
}

TEST(StaticCorrection, SingularStiffnessWarnsAndSkips) {
  TestSystem cut(2, /*rigid=*/true);
  ResponseRequest rq = base_request();
  rq.forces.forc0 << 1.0, 0.0;
  const ResponseResult r = compute_response(cut.mdf, rq);
  EXPECT_FALSE(r.static_correction_applied);
  ASSERT_FALSE(r.warnings.empty());
  EXPECT_NE(r.warnings[0].find("static correction not applied"), std::string::npos);
}

TEST(DirectMethod, SingularDynamicStiffnessThrows) {
  TestSystem sys(-1, /*rigid=*/true);
  ResponseRequest rq = base_request();
  rq.forces.forc0 << 1.0, 0.0;
  rq.method = ResponseMethod::direct;
  rq.nfreq = 0;
  rq.nfour = 3;
  rq.period = 1;
  rq.a0_over_2 = 1.0;  // the static term needs K^-1: singular -> reported, not computed
  const ResponseResult r = compute_response(sys.mdf, rq);
  ASSERT_FALSE(r.warnings.empty());
  EXPECT_NE(r.warnings.back().find("rigid-body"), std::string::npos);
  ModalData empty = sys.mdf;
  empty.mass = SpMat();
  rq.nfour = 0;
  rq.nfreq = 4;
  EXPECT_THROW(compute_response(empty, rq), NumericalError);
}

// The request stage locates input errors at their card; what still reaches the solver is a
// caller's mistake, a numerical error against the system.
TEST(Request, CoordinatesOutsideTheSystemAreNumericalErrors) {
  TestSystem sys;
  ResponseRequest rq = base_request();
  rq.look = {3};
  EXPECT_THROW(compute_response(sys.mdf, rq), NumericalError);
}

}  // namespace
}  // namespace dynalist::solve
