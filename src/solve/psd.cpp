// PSD / sine-amplitude input interpolation and spectrum statistics (RMS, median power frequency).
#include <algorithm>
#include <cmath>
#include <vector>

#include "dynalist/core/error.hpp"
#include "dynalist/solve/response.hpp"

namespace dynalist::solve {

double loglog_interpolate(const Vec& cycles, const Vec& amplitude, double f) {
  const Eigen::Index n = cycles.size();
  if (n < 2 || amplitude.size() != n) throw NumericalError("input spectrum", "needs at least two (CYCLS, AMP) points");
  Eigen::Index i = 0;  // segment [i, i+1] holding f (end segments extended)
  while (i + 2 < n && f > cycles(i + 1)) ++i;
  const double f0 = cycles(i), f1 = cycles(i + 1), a0 = amplitude(i), a1 = amplitude(i + 1);
  if (!(f0 > 0) || !(f1 > f0)) throw NumericalError("input spectrum", "CYCLS must be positive and increasing");
  if (a0 > 0 && a1 > 0 && f > 0) {
    const double slope = std::log(a1 / a0) / std::log(f1 / f0);
    return a0 * std::exp(slope * std::log(f / f0));
  }
  return a0 + (a1 - a0) * (f - f0) / (f1 - f0);
}

SpectrumStatistics spectrum_statistics(const Vec& freq, const Vec& spectrum, double flim) {
  SpectrumStatistics st;
  const Eigen::Index n = freq.size();
  if (n < 2 || spectrum.size() != n) return st;
  const double fend = (flim <= 0 || flim >= freq(n - 1)) ? freq(n - 1) : flim;
  // Points of the integration: the grid up to fend, plus fend itself (interpolated).
  std::vector<double> f, s;
  for (Eigen::Index k = 0; k < n && freq(k) <= fend; ++k) {
    f.push_back(freq(k));
    s.push_back(spectrum(k));
  }
  if (f.back() < fend) {
    const Eigen::Index k = static_cast<Eigen::Index>(f.size());  // freq(k-1) < fend < freq(k)
    const double t = (fend - freq(k - 1)) / (freq(k) - freq(k - 1));
    f.push_back(fend);
    s.push_back(spectrum(k - 1) + t * (spectrum(k) - spectrum(k - 1)));
  }
  std::vector<double> cum(f.size(), 0.0);
  for (std::size_t k = 1; k < f.size(); ++k) cum[k] = cum[k - 1] + 0.5 * (s[k] + s[k - 1]) * (f[k] - f[k - 1]);
  const double total = cum.back();
  st.rms = std::sqrt(std::max(total, 0.0));
  st.median_hz = f.front();
  if (total > 0) {
    const double half = 0.5 * total;
    for (std::size_t k = 1; k < f.size(); ++k) {
      if (cum[k] >= half) {
        const double d = cum[k] - cum[k - 1];
        st.median_hz = d > 0 ? f[k - 1] + (half - cum[k - 1]) / d * (f[k] - f[k - 1]) : f[k];
        break;
      }
    }
  }
  return st;
}

}  // namespace dynalist::solve
