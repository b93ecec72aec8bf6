// `dynalist study`: the critical speed over a grid of deck parameters, on every core or as a
// Slurm job array (src/cli/study_command.cpp; the grid, points and files are src/study/).
#pragma once
#include <ostream>
#include <string>
#include <vector>

#include "dynalist/cli/sweep.hpp"

namespace dynalist::cli {

struct StudyOptions {
  std::string deck, out;
  std::vector<std::string> vary;  // NAME=LO:HI:N[:log], one axis each
  double from = 0, to = 0;        // 0,0: the sweep's default range
  int steps = 50;
  double tolerance = 1e-6;
  int threads = 0;  // 0: every core (a --task: SLURM_CPUS_PER_TASK, else 1)
  bool sensitivities = true, quiet = false, list_parameters = false;
  SystemMethod system_method = SystemMethod::dense;  // --system-method, as in `dynalist sweep`
  int least_damped = kSweepLeastDamped;              // --least-damped K (sparse only)
  // The response RMS of these LOOK coordinates (each a number or a comma list) at at_speed.
  std::vector<std::string> look;
  double at_speed = 0;  // 0: not given
  // Slurm.
  bool slurm = false, wait = false;
  long chunk = 0;  // 0: about a minute of points per task
  std::string sbatch_args;
  // One scheduler task of a planned study, or the assembly of its results.
  long task = -1;
  bool assemble = false;
};
struct ParsedStudy {
  StudyOptions options;
  std::string error;
  bool help = false;
};
ParsedStudy parse_study_options(const std::vector<std::string>& args);  // args after "study"
std::string study_usage();

// The whole command; returns the exit status (ExitStatus values).
int run_study_command(const std::vector<std::string>& args, std::ostream& out, std::ostream& err);

}  // namespace dynalist::cli
