// Hand-made Segment 4 results for the plot tests: a 1-DOF oscillator under a unit force.
#pragma once
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <numbers>
#include <string>

#include "dynalist/plot/plots.hpp"
#include "dynalist/solve/response.hpp"

namespace dynalist::plot::testing {

// m = 1, natural frequency fn Hz, damping ratio zeta; H = (iW)^kind / (k - W^2 + i c W).
inline cplx oscillator(double f_hz, double fn, double zeta, int kind) {
  const double w = 2 * std::numbers::pi * f_hz, wn = 2 * std::numbers::pi * fn;
  const cplx iw(0, w);
  return std::pow(iw, kind) / cplx(wn * wn - w * w, 2 * zeta * wn * w);
}

// Frequency, PSD, sine and periodic curves at each 0-based coordinate in `u0s`
// (coordinate k gets natural frequency 2 + k Hz).
inline solve::ResponseResult oscillator_result(const std::vector<int>& u0s, int kind = 0, int n = 150) {
  solve::ResponseResult r;
  const double period = 0.2;
  solve::PeriodicCurve in;
  in.time.resize(101);
  in.value.resize(101);
  for (int i = 0; i <= 100; ++i) {
    const double t = period * i / 100.0;
    in.time[i] = t;
    in.value[i] = std::sin(2 * std::numbers::pi * t / period) + 0.3 * std::sin(6 * std::numbers::pi * t / period);
  }
  r.input_wave = in;
  for (int u : u0s) {
    const double fn = 2.0 + u;
    solve::FrequencyCurve fc;
    fc.u = u;
    fc.freq_hz = Vec(n + 1);
    fc.response = CVec(n + 1);
    solve::PsdCurve pc;
    pc.u = u;
    pc.freq_hz = fc.freq_hz;
    pc.input = Vec(n + 1);
    pc.response = Vec(n + 1);
    solve::SineCurve sc;
    sc.u = u;
    sc.input = Vec(n + 1);
    sc.response = Vec(n + 1);
    for (int k = 0; k <= n; ++k) {
      const double f = 0.1 * std::pow(1000.0, double(k) / n);
      const cplx h = oscillator(f, fn, 0.05, kind);
      fc.freq_hz[k] = f;
      fc.response[k] = h;
      pc.input[k] = 1e-3;
      pc.response[k] = std::norm(h) * 1e-3;
      sc.input[k] = 0.5 * f * f;
      sc.response[k] = std::abs(h) * sc.input[k];
    }
    pc.freq_hz = fc.freq_hz;
    sc.freq_hz = fc.freq_hz;
    pc.rms = 1e-3; pc.input_rms = 0.3; pc.median_hz = fn; pc.input_median_hz = 50;
    solve::PeriodicCurve per;
    per.u = u;
    per.time = in.time;
    per.value = Vec(101);
    for (int i = 0; i <= 100; ++i) {
      const double t = in.time[i];
      const cplx h1 = oscillator(1 / period, fn, 0.05, kind), h3 = oscillator(3 / period, fn, 0.05, kind);
      // Response of sin(W t) is |H| sin(W t + arg H).
      per.value[i] = std::abs(h1) * std::sin(2 * std::numbers::pi * t / period + std::arg(h1)) +
                     0.3 * std::abs(h3) * std::sin(6 * std::numbers::pi * t / period + std::arg(h3));
    }
    Eigen::Index imax = 0, imin = 0;
    per.max = per.value.maxCoeff(&imax);
    per.min = per.value.minCoeff(&imin);
    per.t_max = per.time[imax];
    per.t_min = per.time[imin];
    per.rms = std::sqrt(per.value.head(100).squaredNorm() / 100.0);
    r.frequency.push_back(fc);
    r.psd.push_back(pc);
    r.sine.push_back(sc);
    r.periodic.push_back(per);
  }
  return r;
}

// The oscillator's frequency and PSD pages of coordinates 1 and 2 as PDF bytes (through a
// temporary file named after `name`, removed again).
inline std::string oscillator_pdf(const std::string& title, const std::string& name) {
  namespace fs = std::filesystem;
  const fs::path path = fs::temp_directory_path() / ("dynalist_" + name + ".pdf");
  fs::remove(path);
  PlotJob job;
  job.title = title;
  job.case_label = "case 1 (Segment 4)";
  job.case_number = 1;
  job.look = {1, 2};
  job.nplot = {1, 1};
  auto sink = PlotSink::open(path.string());
  if (render_response(oscillator_result({0, 1}), job, *sink) <= 0) return {};
  sink->close();
  std::ifstream in(path, std::ios::binary);
  std::string bytes{std::istreambuf_iterator<char>(in), {}};
  fs::remove(path);
  return bytes;
}

}  // namespace dynalist::plot::testing
