// PSD response of a 1-DOF oscillator under white noise: RMS against a test-side trapezoid on
// the same grid and against the closed form; log-log input interpolation; median frequency.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <string>
#include <string_view>
#include <vector>

#include "dynalist/core/progress.hpp"
#include "dynalist/solve/response.hpp"

namespace dynalist::solve {
namespace {

constexpr double kPi = std::numbers::pi;

// 1-DOF oscillator m x'' + c x' + k x = F at u1: H(iW) = r/(iW - l1) - r/(iW - l2), r = 1/(m(l1 - l2)).
ModalData one_dof(double m, double c, double k) {
  ModalData d;
  d.nu = 1;
  const cplx disc = std::sqrt(cplx(c * c - 4 * m * k, 0));
  const cplx l1 = (-c - disc) / (2 * m), l2 = (-c + disc) / (2 * m), r = 1.0 / (m * (l1 - l2));
  d.eigenvalues.resize(2);
  d.eigenvalues << l1, l2;
  d.u_vectors = CMat::Ones(1, 2);
  d.force_projection.resize(2, 1);
  d.force_projection << r, -r;
  return d;
}

// A unit force at u1 seen at u1, over OMIN..OMAX in NFREQ intervals (no frequencies: nfreq 0).
ResponseRequest unit_force_request(double omin = 0, double omax = 0, int nfreq = 0) {
  ResponseRequest rq;
  rq.forces.u = {0};
  rq.forces.forc0 = Vec::Ones(1);
  rq.look = {0};
  rq.omin = omin;
  rq.omax = omax;
  rq.nfreq = nfreq;
  return rq;
}

TEST(Psd, LogLogInterpolationIsAPowerLaw) {
  Vec cy(3), amp(3);
  cy << 0.1, 1.0, 100.0;
  amp << 1e-2, 1e-4, 1e-4;
  EXPECT_NEAR(loglog_interpolate(cy, amp, 0.1), 1e-2, 1e-17);
  EXPECT_NEAR(loglog_interpolate(cy, amp, std::sqrt(0.1)), 1e-3, 1e-15);  // slope -2 on log-log
  EXPECT_NEAR(loglog_interpolate(cy, amp, 10.0), 1e-4, 1e-18);
}

TEST(Psd, WhiteNoiseMedianOfFlatSpectrumIsMidpoint) {
  Vec f(4), s = Vec::Constant(4, 2.0);
  f << 1, 2, 5, 9;
  const SpectrumStatistics st = spectrum_statistics(f, s, 0);
  EXPECT_NEAR(st.rms, std::sqrt(16.0), 1e-14);
  EXPECT_NEAR(st.median_hz, 5.0, 1e-14);
  const SpectrumStatistics lim = spectrum_statistics(f, s, 6.0);  // FLIM inside a grid interval
  EXPECT_NEAR(lim.rms, std::sqrt(10.0), 1e-14);
  EXPECT_NEAR(lim.median_hz, 3.5, 1e-14);
}

TEST(Psd, OneDofWhiteNoiseRms) {
  const double m = 1.5, k = 6.0e4, zeta = 0.05, wn = std::sqrt(k / m), c = 2 * zeta * m * wn, s0 = 2.0e-3;
  ResponseRequest rq = unit_force_request(1e-3, 1e4, 20000);
  rq.psd = true;
  rq.cycles = Vec(2);
  rq.cycles << 1e-4, 1e5;
  rq.amplitude = Vec::Constant(2, s0);  // one-sided, force^2 per Hz
  const ResponseResult r = compute_response(one_dof(m, c, k), rq);
  ASSERT_EQ(r.psd.size(), 1u);
  const PsdCurve& p = r.psd[0];
  // Test-side trapezoid of |H|^2 S0 on the same grid (H from the closed form, not the modes).
  const Vec f = frequency_grid(rq.omin, rq.omax, rq.nfreq);
  double sum = 0;
  auto su = [&](double hz) {
    const double w = 2 * kPi * hz;
    return s0 / (std::pow(k - m * w * w, 2) + std::pow(c * w, 2));
  };
  for (Eigen::Index i = 1; i < f.size(); ++i) sum += 0.5 * (su(f(i)) + su(f(i - 1))) * (f(i) - f(i - 1));
  EXPECT_NEAR(p.rms, std::sqrt(sum), 1e-10 * std::sqrt(sum));
  // Closed form, S0 per Hz integrated over Hz 0..inf: sigma^2 = S0 / (4 k c)
  // (= S0 pi / (2 zeta wn^3 m^2) / (4 pi) with the two-sided per-rad/s convention).
  const double closed = std::sqrt(s0 / (4 * k * c));
  EXPECT_NEAR(p.rms, closed, 1e-5 * closed);  // measured 9.5e-7 (grid tails and trapezoid)
  EXPECT_NEAR(p.input_rms, std::sqrt(s0 * (rq.omax - rq.omin)), 1e-9);
  EXPECT_NEAR(p.input_median_hz, 0.5 * (rq.omin + rq.omax), 1e-6);
  // A lightly damped oscillator's response power sits at its natural frequency.
  EXPECT_NEAR(p.median_hz, wn / (2 * kPi), 0.02 * wn / (2 * kPi));
}

TEST(Sine, AmplitudeIsTransferTimesInput) {
  const double m = 1, k = 100, c = 0.4;
  ResponseRequest rq = unit_force_request(0.1, 10, 20);
  rq.sine = true;
  rq.cycles = Vec(2);
  rq.cycles << 0.1, 10;
  rq.amplitude = Vec(2);
  rq.amplitude << 1.0, 100.0;  // A(f) = 10 f
  const ResponseResult r = compute_response(one_dof(m, c, k), rq);
  ASSERT_EQ(r.sine.size(), 1u);
  for (Eigen::Index i = 0; i < r.sine[0].freq_hz.size(); ++i) {
    const double hz = r.sine[0].freq_hz(i), w = 2 * kPi * hz;
    const double expect = 10 * hz / std::hypot(k - m * w * w, c * w);
    EXPECT_NEAR(r.sine[0].response(i), expect, 1e-11 * expect);
  }
}

TEST(Periodic, RigidBodyModeWithStaticTermIsReported) {
  ModalData d = one_dof(1.0, 0.5, 0.0);  // k = 0: a zero eigenvalue
  ResponseRequest rq = unit_force_request();
  rq.nfour = 2;
  rq.period = 1;
  rq.a0_over_2 = 1;
  rq.a = Vec::Ones(2);
  const ResponseResult r = compute_response(d, rq);
  ASSERT_EQ(r.periodic.size(), 1u);
  EXPECT_EQ(r.periodic[0].series.a0_over_2, 0.0);
  ASSERT_EQ(r.warnings.size(), 1u);
  EXPECT_NE(r.warnings[0].find("rigid-body"), std::string::npos);
  EXPECT_TRUE(std::isfinite(r.periodic[0].max));
}

// Progress of a response: each frequency of the grid and each harmonic once, in order; the result
// is the same as without a progress sink.
class RecordedProgress final : public core::Progress {
 public:
  void stage(std::string_view text) override { stages.emplace_back(text); }
  void step(std::string_view what, long done, long total, std::string_view) override {
    steps.push_back(std::string(what) + " " + std::to_string(done) + "/" + std::to_string(total));
  }
  std::vector<std::string> stages, steps;
};

TEST(ResponseProgress, EveryFrequencyAndHarmonicIsReportedOnce) {
  ResponseRequest rq = unit_force_request(1.0, 100.0, 4);  // 5 grid points
  rq.nfour = 3;
  rq.period = 0.5;
  rq.a = Vec::Ones(3);
  rq.b = Vec::Zero(3);
  const ModalData d = one_dof(2.0, 30.0, 8.0e4);
  RecordedProgress progress;
  const ResponseResult with = compute_response(d, rq, progress);
  const ResponseResult without = compute_response(d, rq);
  const std::vector<std::string> expected = {"frequency 1/5", "frequency 2/5", "frequency 3/5", "frequency 4/5",
                                             "frequency 5/5", "harmonic 1/3",  "harmonic 2/3",  "harmonic 3/3"};
  EXPECT_EQ(progress.steps, expected);
  EXPECT_TRUE(progress.stages.empty());
  ASSERT_EQ(with.frequency.size(), 1u);
  EXPECT_EQ(with.frequency[0].response, without.frequency[0].response);
  ASSERT_EQ(with.periodic.size(), 1u);
  EXPECT_EQ(with.periodic[0].rms, without.periodic[0].rms);
}

}  // namespace
}  // namespace dynalist::solve
