// Speed sweep of a system's modes (`dynalist sweep`): the modes at each velocity, tracked across the
// sweep by eigenvector correlation (MAC on the u-vectors, Hungarian assignment) so crossing
// modes keep their identity, and the critical (hunting) speed refined by bisection.
// Pure numerics: the caller supplies how to solve the system at a velocity.
#pragma once
#include <functional>
#include <string>
#include <vector>

#include "dynalist/core/linalg.hpp"
#include "dynalist/core/progress.hpp"

namespace dynalist::solve {

// The system modes at one velocity (columns of u, right and left share the eigenvalue order).
struct SweepSample {
  double velocity = 0;
  CVec eigenvalues;
  CMat u_vectors;  // NUNCOT x m
  CMat right;      // psi, state x m
  CMat left;       // chi, state x m, chi^T E psi = I
};
using SweepEvaluator = std::function<SweepSample(double velocity)>;

// Modal assurance criterion |a^H b|^2 / (|a|^2 |b|^2); 0 when either vector is zero.
double mac(const CVec& a, const CVec& b);
// Cost of calling mode j of `b` the continuation of mode i of `a`: 1 - MAC, plus 1 when the
// imaginary parts have opposite signs (a conjugate partner has the conjugate u-vector), plus a
// small eigenvalue-distance term that only breaks MAC ties.
double tracking_cost(cplx la, const CVec& ua, cplx lb, const CVec& ub);
// Minimum-cost assignment of a square cost matrix: result[row] = column (Hungarian, O(n^3)).
std::vector<int> hungarian(const Mat& cost);

struct TrackedSweep {
  std::vector<SweepSample> samples;           // one per velocity, in sweep order
  std::vector<std::vector<int>> column;       // column[point][mode]: that mode's column in samples[point]
  int modes() const { return column.empty() ? 0 : static_cast<int>(column.front().size()); }
  cplx eigenvalue(int point, int mode) const;
};

// Evaluates every velocity (in parallel on `threads` threads; 0 = hardware concurrency), then
// tracks. Mode ids are the sort positions at the first velocity. Identical for any thread count.
// Exceptions from the evaluator are rethrown (the one of the lowest velocity index). Each velocity
// solved is reported to progress as "sweep speed" k of N (k counts the points finished).
TrackedSweep run_sweep(const SweepEvaluator& evaluate, const std::vector<double>& velocities, unsigned threads = 0,
                       core::Progress& progress = core::no_progress());

// Evenly spaced grid from v0 to v1 with `steps` intervals (steps + 1 points).
std::vector<double> velocity_grid(double v0, double v1, int steps);

struct CriticalSpeed {
  enum class Kind { stable, critical, unstable_everywhere };
  Kind kind = Kind::stable;
  int mode = -1;             // tracked mode id (critical, or the first mode unstable throughout)
  double velocity = 0;       // refined critical velocity
  double bracket_lo = 0, bracket_hi = 0;  // final bisection bracket (Re < 0 at lo, >= 0 at hi)
  int iterations = 0;
  SweepSample sample;        // the system solved at `velocity`
  int column = -1;           // the critical mode's column in `sample`
  cplx eigenvalue{0, 0};
  double frequency_hz = 0;   // |Im| / 2 pi
  std::vector<int> principal_u;  // 1-based, largest |u| first
};

// Lowest velocity where a tracked mode's real part goes from negative to positive: bracketed
// on the sweep grid, refined by bisection until the bracket is below rel_tolerance * velocity.
// On the grid a real part counts as positive above 1e-10 * |lambda| (so exactly neutral rigid
// modes stay "not unstable"); inside the bracket the plain sign of Re decides. Each bisection
// step is reported to progress as "bisection" k of the steps the tolerance needs, with the bracket.
CriticalSpeed find_critical_speed(const SweepEvaluator& evaluate, const TrackedSweep& sweep,
                                  double rel_tolerance = 1e-6, core::Progress& progress = core::no_progress());
bool is_unstable(cplx lambda);

// Damping ratio -Re/|lambda| (1 for lambda = 0) and frequency |Im| / 2 pi in Hz.
double damping_ratio(cplx lambda);
double frequency_hz(cplx lambda);

}  // namespace dynalist::solve
