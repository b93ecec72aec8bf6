// Segment 4: response of the system on the M.D.F. to forces applied at u-coordinates
// (Appendix A, formulation.md).
#pragma once
#include <optional>
#include <string>
#include <vector>

#include "dynalist/core/linalg.hpp"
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

// Throws NumericalError for a singular direct solve; warns (in result) for a singular
// static-correction stiffness and skips the correction.
ResponseResult compute_response(const ModalData& mdf, const ResponseRequest& request);

}  // namespace dynalist::solve
