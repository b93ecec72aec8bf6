// The Segment 4 pages of the listing (Appendix C, "*** SYSTEM RESPONSE ***"): forces, the
// frequency response tables, PSD / sine tables with RMS and median power frequency, and the
// periodic input and response. Formats only; every number comes from solve::ResponseResult.
#pragma once
#include <string>
#include <vector>

#include "dynalist/deck/fixed_inputs.hpp"
#include "dynalist/report/listing.hpp"
#include "dynalist/solve/response.hpp"

namespace dynalist::report {

struct Segment4Listing {
  const solve::ResponseRequest* request = nullptr;
  const std::vector<deck::WheelsetForceCard>* wheelsets = nullptr;  // may be null / empty
  int ntime = 0;  // NTIME: waveform points given (0 = Fourier coefficients given)
  const solve::ResponseResult* result = nullptr;
};

void print_segment4(Listing& out, const Segment4Listing& what);

// "DISPL", "VELOC", "ACCEL" for KIND 0, 1, 2.
std::string response_kind_word(int kind);
// A listing number in 1PEw.d, or ".0" right-justified for an exact zero (as the printout shows).
std::string s4_number(double value, int w, int d);

}  // namespace dynalist::report
