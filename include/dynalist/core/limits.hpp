// Guards against absurd requests. These are not the 1976 program limits (Section 2.6),
// which --strict-limits enforces separately; they exist so a small deck can never ask
// for gigabytes. --max-size raises them.
#pragma once
#include <cstddef>

namespace dynalist {

struct SizeLimits {
  long max_subscript = 1'000'000;      // any array subscript
  long max_array_elements = 4'000'000; // elements held by one namelist array
  long max_dimension = 100'000;        // NU, NCON+NFREE, NCOMP, NROWG, NLOOK, NAXLE, NNOD ...
  long max_frequencies = 1'000'000;    // NFREQ
  long max_fourier_terms = 100'000;    // NFOUR
  long max_time_points = 1'000'000;    // NTIME
  // The deck file itself: room for the largest array at 64 characters a value (256 MB by
  // default), so that a deck named /dev/zero or a disk image is refused, not read into memory.
  long max_deck_bytes() const { return 64 * max_array_elements; }
};

// The 1976 limits of Section 2.6, used by --strict-limits and as the declared
// leading dimensions for legacy sequential fill.
struct LegacyLimits {
  static constexpr int nodes = 100;
  static constexpr int component_dof = 25;
  static constexpr int component_u = 50;
  static constexpr int cdf_components = 10;
  static constexpr int ncomp = 10;
  static constexpr int nrowg = 25;
  static constexpr int system_p = 50;
  static constexpr int system_u = 100;
  static constexpr int ncolt = 50;
  static constexpr int naxle = 100;
  static constexpr int nlook = 100;
  static constexpr int npsd = 50;
  static constexpr int nsine = 50;
  static constexpr int nfreq = 250;
  static constexpr int nfreq_times_ncolt = 7500;
  static constexpr int nfour = 100;
  static constexpr int ntime = 100;
};

}  // namespace dynalist
