// `dynalist sweep`: critical (hunting) speed sweep of a deck's Segment 1-3 cases, run in memory
// (no tapes are read or written), with root locus plots and eigenvalue sensitivities.
#pragma once
#include <ostream>
#include <string>
#include <vector>

#include "dynalist/cli/options.hpp"
#include "dynalist/core/error.hpp"
#include "dynalist/core/progress.hpp"
#include "dynalist/deck/deck.hpp"
#include "dynalist/request/sweep_parameters.hpp"
#include "dynalist/solve/sweep.hpp"
#include "dynalist/solve/synthesis.hpp"

namespace dynalist::cli {

// Segments 1-3 in memory, through the last NTYPE=3 case (Segment 4 and later cases are skipped).
struct DeckSystem {
  std::vector<solve::ComponentData> cdf;  // the C.D.F. the Segment 3 case synthesised
  solve::SynthesisInput syn;
  solve::SystemModel system;
  solve::SystemModes modes;
};
// Throws InputError when the deck has no Segment 3 case. Warnings go to diags.
DeckSystem evaluate_deck(const std::vector<deck::Case>& cases, Diagnostics& diags);
// The same without the system eigenproblem: `modes` stays empty.
DeckSystem synthesize_deck(const std::vector<deck::Case>& cases, Diagnostics& diags);
// The system modes at velocity v as a sweep sample (u-vectors unscaled, chi^T E psi = I).
solve::SweepSample sweep_sample(const std::vector<deck::Case>& cases, double v);

// The sparse system path at velocity v: the `count` rightmost modes of the assembled system
// (solve::least_damped_system_modes; at most 2 DOF, exactly that many at every speed, a pair cut
// by the count losing its second member), u-vectors PHI beta q; `right` and `left` stay empty.
// Throws NumericalError when fewer modes are found.
solve::SweepSample sparse_sweep_sample(const std::vector<deck::Case>& cases, double v, int count);

struct Sensitivity {
  request::DeckParameter parameter;
  cplx derivative{0, 0};  // d lambda / d p
  double relative = 0;    // d Re(lambda)/dp * p
};
// Sensitivities of mode `column` of the system at velocity v, component modes held fixed
// (exact for untruncated components). dE/dp, dF/dp by central differences of the re-assembled
// system matrices (linear in each parameter, so exact). Sorted by |relative|, largest first.
// Each parameter done is reported to progress as "sensitivity" k of N.
std::vector<Sensitivity> sensitivities(const std::vector<deck::Case>& cases, double v, int column,
                                       core::Progress& progress = core::no_progress());

// The same for mode `column` of sparse_sweep_sample(cases, v, count): the exact derivative of the
// quadratic pencil's eigenvalue (every component with all its physical coordinates), dM, dC,
// dK by central differences of the re-assembled reduced system, the left vector by inverse
// iteration (solve::quadratic_left_vector).
std::vector<Sensitivity> sparse_sensitivities(const std::vector<deck::Case>& cases, double v, int column, int count,
                                              core::Progress& progress = core::no_progress());

// --least-damped default of a sparse sweep: the modes tracked at each speed.
inline constexpr int kSweepLeastDamped = 10;

struct SweepOptions {
  std::string deck;
  double from = 0, to = 0;  // 0,0: 0.1x..2x the deck's first wheelset velocity
  int steps = 50;
  double tolerance = 1e-6;
  unsigned threads = 0;
  std::string json, csv, plots;
  std::string length_unit;  // --length-unit: "ft", "m", "in", or "" (unnamed: "length units/s")
  bool sensitivities = true;
  bool quiet = false;  // --quiet: no progress on standard error
  SystemMethod system_method = SystemMethod::dense;  // --system-method
  int least_damped = kSweepLeastDamped;              // --least-damped K (sparse only, K >= 1)
};
struct ParsedSweep {
  SweepOptions options;
  std::string error;
  bool help = false;
};
ParsedSweep parse_sweep_options(const std::vector<std::string>& args);  // args after "sweep"
std::string sweep_usage();

// The whole command; returns the exit status (ExitStatus values).
int run_sweep_command(const std::vector<std::string>& args, std::ostream& out, std::ostream& err);

}  // namespace dynalist::cli
