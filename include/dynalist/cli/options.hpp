// Command-line options of `dynalist`.
#pragma once
#include <optional>
#include <string>
#include <vector>

#include "dynalist/core/limits.hpp"
#include "dynalist/solve/response.hpp"

namespace dynalist::cli {

// How Segment 3 builds the system (docs/theory.md, "The sparse system path").
enum class SystemMethod {
  dense,   // state-space synthesis and the full dense eigen solve (the 1976 method)
  sparse,  // the assembled sparse system only; the few least-damped modes; Segment 4 direct
};
// --least-damped default in sparse mode (each conjugate pair counts as two).
inline constexpr int kDefaultLeastDamped = 0;  // response runs stay fast; a stability study asks

// `-o -` and `--json -` write standard output (a deck of `-` is standard input: deck::kStandardInput).
inline constexpr const char* kStandardOutput = "-";

struct Options {
  std::string deck;              // the deck file; "-" = standard input
  std::string output;            // -o/--output listing file; empty or "-" = stdout
  std::string tapes = ".";       // --tapes folder with TAPE10, TAPE11, TAPE12
  std::string json;              // --json FILE; "-" = stdout
  std::string csv;               // --csv DIR: one CSV file per table (docs/csv.md); empty = none
  std::string plots;             // --plots FILE.pdf | DIR/ ; empty = default beside the listing
  bool no_plots = false;         // --no-plots
  bool check = false;            // --check: read and validate only
  bool strict_limits = false;    // --strict-limits: the 1976 limits of Section 2.6 are errors
  bool no_echo = false;          // --no-echo: do not echo the cards at the top of the listing
  bool quiet = false;            // --quiet: no progress on standard error
  solve::ResponseMethod response_method = solve::ResponseMethod::modal;  // --response-method
  SystemMethod system_method = SystemMethod::dense;  // --system-method
  int least_damped = kDefaultLeastDamped;            // --least-damped K (sparse mode; 0 = none)
  SizeLimits limits;             // --max-size N raises the guards
  int threads = 0;               // --threads N: workers above the BLAS (0 = every core)
  double max_memory = 0;         // --max-memory SIZE in bytes (0: the machine's, core::available_memory)
  bool show_help = false, show_version = false;
};

struct ParsedOptions {
  Options options;
  std::string error;  // non-empty: usage error (exit 1)
};

ParsedOptions parse_options(const std::vector<std::string>& args);
std::string usage_text();
std::string version_text();

// Where plots go when --plots is not given: beside the listing file (<stem>.pdf), or <deck stem>.pdf
// in the current folder when the listing goes to standard output (stdin.pdf for a deck read from
// standard input).
std::string default_plot_path(const Options& options);

}  // namespace dynalist::cli
