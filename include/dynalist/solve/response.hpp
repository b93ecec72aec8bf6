// Segment 4: response of the system on the M.D.F. to forces applied at u-coordinates
// (Appendix A, docs/theory.md).
#pragma once
#include <optional>
#include <string>
#include <vector>

#include "dynalist/core/linalg.hpp"
#include "dynalist/core/progress.hpp"
#include "dynalist/solve/modal_data.hpp"

namespace dynalist::solve {

// F_j(iW) = (FORC0 + iW FORC1 + (iW)^2 FORC2) exp(-i(2 pi PHAS0 + W PHAS1)) G(iW)
struct ForceDistribution {
  std::vector<int> u;  // 0-based system u-coordinates (LAXLE)
  Vec forc0, forc1, forc2, phas0, phas1;
};

enum class ResponseMethod { modal, direct };

struct ResponseRequest {
  ForceDistribution forces;
  std::vector<int> look;  // 0-based u-coordinates
  int kind = 0;           // 0 displacement, 1 velocity, 2 acceleration
  bool static_correction = true;  // KONVS (applied only when the M.D.F. is truncated)
  ResponseMethod method = ResponseMethod::modal;
  // Frequency response (NFREQ > 0)
  double omin = 0, omax = 0;  // Hz
  int nfreq = 0;
  // PSD (NPSD >= 2) or sine amplitude (NSINE >= 2): CYCLS/AMP
  Vec cycles, amplitude;
  bool psd = false, sine = false;
  double flim = 0;  // 0 = OMAX
  // Periodic (NFOUR > 0)
  int nfour = 0;
  double period = 0;
  Vec wave_time, wave;  // NTIME >= 2
  double a0_over_2 = 0; Vec a, b;  // when NTIME = 0
};

struct FrequencyCurve {
  int u = 0;
  Vec freq_hz;
  CVec response;  // includes (iW)^KIND; amplitude |.|, phase lag -arg
};
struct PsdCurve {
  int u = 0;
  Vec freq_hz, input, response;
  double rms = 0, input_rms = 0, median_hz = 0, input_median_hz = 0;
};
struct SineCurve {
  int u = 0;
  Vec freq_hz, input, response;
};
struct FourierSeries {
  double a0_over_2 = 0;
  Vec a, b;  // n = 1..NFOUR
};
struct PeriodicCurve {
  int u = -1;  // -1 = the input waveform itself
  FourierSeries series;
  Vec time, value;  // one period at T/100 steps (101 points)
  double max = 0, t_max = 0, min = 0, t_min = 0, rms = 0;
};

struct ResponseResult {
  std::vector<FrequencyCurve> frequency;
  std::vector<PsdCurve> psd;
  std::vector<SineCurve> sine;
  std::optional<PeriodicCurve> input_wave;
  std::vector<PeriodicCurve> periodic;
  bool static_correction_applied = false;
  std::vector<std::string> warnings;
};

// Frequency grid f_k = OMIN (OMAX/OMIN)^(k/NFREQ), k = 0..NFREQ.
Vec frequency_grid(double omin, double omax, int nfreq);

// ---- forces (Appendix A) ----
// F_j(iW) for every LAXLE entry j (W in rad/s), G = 1.
CVec force_vector(const ForceDistribution& forces, double omega);
// Wheelset card generation: FORC0 = 2 f lambda L0 / r0 with L0 = gauge/2.
double wheelset_force(double gauge, double radius, double cone_angle, double creep);
// Printed phase: the phase lag -arg(U) in degrees, in (-180, 180].
double phase_lag_degrees(cplx value);

// ---- PSD and sine amplitude (psd.cpp) ----
// Straight-line interpolation on log-log axes between (cycles, amplitude); a segment with a
// non-positive amplitude is interpolated linearly. Outside the table the end segment is extended.
double loglog_interpolate(const Vec& cycles, const Vec& amplitude, double f);
struct SpectrumStatistics {
  double rms = 0;        // sqrt of the trapezoidal integral of S over f (Hz) from f(0) to flim
  double median_hz = 0;  // where the cumulative integral reaches half its total
};
// freq ascending; flim <= 0 or beyond the last point = the last point; S linearly
// interpolated at flim inside a grid interval.
SpectrumStatistics spectrum_statistics(const Vec& freq, const Vec& spectrum, double flim);

// ---- periodic input (fourier.cpp) ----
// Exact Fourier coefficients of the piecewise-linear waveform through (time, wave) on
// [time(0), time(end)] = [0, period]: g(t) = a0/2 + sum_n a_n cos(n w0 t) + b_n sin(n w0 t).
// Equal consecutive times make a jump.
FourierSeries fourier_of_waveform(const Vec& time, const Vec& wave, double period, int nfour);
// The series at t.
double evaluate_series(const FourierSeries& series, double period, double t);
// Samples one period at T/100 (101 points), max/min (first occurrence) with their times and
// RMS about equilibrium sqrt(sum (a_n^2 + b_n^2) / 2).
PeriodicCurve sample_series(const FourierSeries& series, double period, int u);
// Response series of one output whose transfer at harmonic n is h(n) (n = 0..N, h(0) static).
FourierSeries respond(const FourierSeries& input, const CVec& transfer);

// A sparse-path M.D.F. (Segment 3 --system-method sparse): the assembled system and no modes
// (NCOLT = 0). Modal superposition is impossible on it; the direct method is used.
bool holds_assembled_only(const ModalData& mdf);
// The method compute_response uses: direct for holds_assembled_only, else the requested one.
ResponseMethod effective_method(const ModalData& mdf, ResponseMethod requested);

// Throws NumericalError for a singular direct solve (at the lowest failing frequency, whatever
// the thread count); warns (in result) for a singular static-correction stiffness and skips the
// correction. Reports each frequency of the grid and each harmonic to progress. The frequencies
// and harmonics are spread over `threads` workers (core::parallel_for), each solving whole
// frequencies: the result is the same bits for any thread count.
ResponseResult compute_response(const ModalData& mdf, const ResponseRequest& request,
                                core::Progress& progress = core::no_progress(), int threads = 1);

// The last guard before a result is printed: throws NumericalError(subject, "the <quantity> at
// coordinate <u> is not finite") for the first NaN or infinity among the curves, their input
// spectra and waveform, and their statistics (RMS, median, extremes).
void check_finite(const ResponseResult& result, const std::string& subject);

}  // namespace dynalist::solve
