// Fourier coefficients of piecewise-linear waveforms against closed forms; periodic response of
// a 1-DOF oscillator against its analytic steady state; Sample Problem 1's sawtooth (Appendix C).
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "dynalist/solve/response.hpp"

namespace dynalist::solve {
namespace {

constexpr double kPi = std::numbers::pi;

TEST(Fourier, TriangleWaveClosedForm) {
  // g = 0 -> 1 -> 0 over T: a0/2 = 1/2, a_n = -4/(n pi)^2 for odd n, 0 for even, b_n = 0.
  Vec t(3), g(3);
  t << 0, 0.5, 1.0;
  g << 0, 1, 0;
  const FourierSeries s = fourier_of_waveform(t, g, 1.0, 9);
  EXPECT_NEAR(s.a0_over_2, 0.5, 1e-15);
  for (int n = 1; n <= 9; ++n) {
    const double an = (n % 2) ? -4.0 / (n * n * kPi * kPi) : 0.0;
    EXPECT_NEAR(s.a(n - 1), an, 1e-14) << n;
    EXPECT_NEAR(s.b(n - 1), 0.0, 1e-14) << n;
  }
}

TEST(Fourier, SquareWaveWithJumpsClosedForm) {
  // +1 on (0, T/2), -1 on (T/2, T): b_n = 4/(n pi) for odd n, a_n = 0, a0/2 = 0.
  Vec t(4), g(4);
  t << 0, 1.0, 1.0, 2.0;
  g << 1, 1, -1, -1;
  const FourierSeries s = fourier_of_waveform(t, g, 2.0, 7);
  EXPECT_NEAR(s.a0_over_2, 0.0, 1e-15);
  for (int n = 1; n <= 7; ++n) {
    EXPECT_NEAR(s.a(n - 1), 0.0, 1e-14) << n;
    EXPECT_NEAR(s.b(n - 1), (n % 2) ? 4.0 / (n * kPi) : 0.0, 1e-14) << n;
  }
}

TEST(Fourier, SampleProblem1SawtoothMatchesAppendixC) {
  Vec t(3), g(3);
  t << 0, 0.1, 0.2;
  g << 0, 0.02, 0;
  const PeriodicCurve c = sample_series(fourier_of_waveform(t, g, 0.2, 25), 0.2, -1);
  EXPECT_NEAR(c.series.a0_over_2, 1.0e-2, 1e-15);
  ASSERT_EQ(c.time.size(), 101);
  EXPECT_NEAR(c.time(100), 0.2, 1e-15);
  // Appendix C values, to the printed 6 digits.
  EXPECT_NEAR(c.rms, 5.77348e-3, 0.5e-8);
  EXPECT_NEAR(c.min, 1.55802e-4, 0.5e-9);
  EXPECT_DOUBLE_EQ(c.t_min, 0.0);
  EXPECT_NEAR(c.max, 1.98442e-2, 0.5e-7);
  EXPECT_NEAR(c.t_max, 0.1, 1e-15);
}

TEST(Fourier, ResponseSeriesOfOneDofOscillatorIsAnalyticSteadyState) {
  // m x'' + c x' + k x = g(t), g = 0.3 + 2 cos(w0 t) - sin(3 w0 t): each harmonic's exact
  // steady-state amplitude and phase, summed, compared with the series at every sample.
  const double m = 2, c = 3, k = 800, T = 0.5, w0 = 2 * kPi / T;
  FourierSeries in;
  in.a0_over_2 = 0.3;
  in.a = Vec::Zero(3);
  in.b = Vec::Zero(3);
  in.a(0) = 2;
  in.b(2) = -1;
  CVec h(4);
  for (int n = 0; n <= 3; ++n) h(n) = 1.0 / (k - m * n * n * w0 * w0 + cplx(0, c * n * w0));
  const PeriodicCurve out = sample_series(respond(in, h), T, 0);
  for (Eigen::Index j = 0; j < out.time.size(); ++j) {
    const double tt = out.time(j);
    auto steady = [&](int n, double amp, double shift) {  // response to amp cos(n w0 t - shift)
      const double w = n * w0, mag = 1.0 / std::hypot(k - m * w * w, c * w), lag = std::atan2(c * w, k - m * w * w);
      return amp * mag * std::cos(w * tt - shift - lag);
    };
    const double x = 0.3 / k + steady(1, 2.0, 0.0) + steady(3, -1.0, kPi / 2);
    EXPECT_NEAR(out.value(j), x, 1e-15);
  }
}

}  // namespace
}  // namespace dynalist::solve
